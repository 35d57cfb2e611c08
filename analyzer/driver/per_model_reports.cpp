#include "driver/per_model_reports.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/file_io.h"
#include "driver/output_file.h"
#include "reports/report_tools.h"

namespace tierlint {
namespace {

namespace fs = std::filesystem;

constexpr const char* kModelReportName = "tierlint-model-report";
constexpr const char* kIndexName = "tierlint-report-index";

std::string Dump(const Json& json) { return DumpReadable(json); }

// The finding as it reads on one model: its note and numbers there and the
// variants it fires in there; null when it does not fire on the model. A
// finding with no model (not about the hardware) is on every model.
Json FindingOnModel(const Json& finding, const std::string& id) {
  const Json& models = finding["models"];
  const bool every_model = models.empty();
  if (!every_model && std::find(models.begin(), models.end(), id) == models.end()) return nullptr;
  Json entry;
  for (const char* key : {"rule", "severity", "file", "line", "column", "message"})
    entry[key] = finding[key];
  const Json& model_variants = finding.value("model_variants", Json::object());
  entry["variants"] = model_variants.contains(id) ? model_variants[id] : finding["variants"];
  entry["inputs"] = finding["inputs"];
  const Json& notes = finding.value("model_notes", Json::object());
  const std::string note_key = every_model ? "" : id;
  if (notes.contains(note_key)) entry["note"] = notes[note_key];
  const Json& data = finding.value("data", Json::object());
  entry["data"] = every_model ? data : data.value(id, Json::object());
  entry["fingerprint"] = finding["fingerprint"];
  return entry;
}

// What a dashboard shows per model without reading its file: how many inputs
// failed, missed the budget, cannot run, spill; the findings by severity; the
// input that takes the largest share of the frame.
Json ModelSummary(const Json& report, size_t m, const Json& findings) {
  size_t failed = 0, checked = 0, over_budget = 0, unsupported = 0, spills = 0;
  Json worst = nullptr;
  double worst_share = -1;
  for (const Json& input : report["inputs"]) {
    if (input.value("status", "ok") != "ok") ++failed;
    if (!input.contains("gpus") || m >= input["gpus"].size()) continue;
    const Json& score = input["gpus"][m];
    if (!score.value("unsupported", Json(nullptr)).is_null()) ++unsupported;
    if (score["registers"].value("spills", false)) ++spills;
    const Json& budget = score.value("budget", Json(nullptr));
    if (!budget.is_object()) continue;
    ++checked;
    if (!budget.value("pass", true)) ++over_budget;
    const double share = budget.value("frame_share", 0.0);
    if (share > worst_share) {
      worst_share = share;
      worst = {{"input", InputLabel(input)}, {"frame_share", budget["frame_share"]}};
    }
  }
  Json by_severity = {{"error", 0}, {"warning", 0}, {"note", 0}};
  for (const Json& f : findings) {
    const std::string severity = f["severity"].get<std::string>();
    by_severity[severity] = by_severity.value(severity, 0) + 1;
  }
  return {{"inputs", report["inputs"].size()},
          {"failed_inputs", failed},
          {"budget_checked", checked},
          {"budget_failures", over_budget},
          {"worst_frame_share", worst},
          {"unsupported", unsupported},
          {"spills", spills},
          {"findings", by_severity}};
}

// The schema.name of a file a report --out run wrote, else "".
std::string ReportFolderKind(const fs::path& path) {
  std::optional<std::string> text = ReadFile(path.string());
  if (!text) return "";
  const Json json = Json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (!json.is_object() || !json.contains("schema") || !json["schema"].is_object()) return "";
  const std::string name = json["schema"].value("name", "");
  return name == kModelReportName || name == kIndexName ? name : "";
}

}  // namespace

std::vector<ReportFile> PerModelReports(const Json& report) {
  std::vector<ReportFile> files;
  Json index;
  index["schema"] = {{"name", kIndexName}, {"version", 1}};
  index["tool"] = report["tool"];
  index["models"] = Json::array();
  const Json& all_findings = ArrayMember(report, "findings");
  for (size_t m = 0; m < report["models"].size(); ++m) {
    const Json& model = report["models"][m];
    const std::string id = model["id"].get<std::string>();
    Json findings = Json::array();
    for (const Json& finding : all_findings)
      if (Json on_model = FindingOnModel(finding, id); !on_model.is_null())
        findings.push_back(std::move(on_model));
    const Json summary = ModelSummary(report, m, findings);
    Json per_model;
    per_model["schema"] = {{"name", kModelReportName}, {"version", 1}};
    per_model["tool"] = report["tool"];
    per_model["model"] = model;
    per_model["summary"] = summary;
    if (report.contains("diagnostics")) per_model["diagnostics"] = report["diagnostics"];
    per_model["inputs"] = Json::array();
    for (const Json& input : report["inputs"]) {
      Json entry;
      for (const char* key : {"file", "stage", "variant", "status", "diagnostics"})
        entry[key] = input.value(key, Json(nullptr));
      if (input.contains("identical_to")) entry["identical_to"] = input["identical_to"];
      entry["score"] = input.contains("gpus") ? input["gpus"][m] : Json(nullptr);
      per_model["inputs"].push_back(entry);
    }
    per_model["findings"] = findings;
    files.push_back({id + ".json", Dump(per_model)});
    index["models"].push_back(
        {{"id", id}, {"file", id + ".json"}, {"tier", model["tier"]}, {"summary", summary}});
  }
  if (report.contains("diagnostics")) index["diagnostics"] = report["diagnostics"];
  index["inputs"] = Json::array();
  for (const Json& input : report["inputs"])
    index["inputs"].push_back(
        {{"file", input["file"]}, {"variant", input["variant"]}, {"status", input["status"]}});
  files.push_back({"index.json", Dump(index)});
  return files;
}

Result<ReportFolderWrite> WriteReportFolder(const std::string& dir,
                                            const std::vector<ReportFile>& files) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir + ": error: cannot create the folder: " + ec.message()};
  if (!fs::is_directory(dir, ec))
    return Error{dir + ": error: --out wants a folder; this is a file"};
  // Everything in the way is checked before anything is written: a refused
  // run leaves the folder as it was.
  std::set<std::string> names;
  for (const ReportFile& file : files) {
    names.insert(file.name);
    const fs::path path = fs::path(dir) / file.name;
    if (!fs::exists(fs::symlink_status(path, ec))) continue;
    const std::string wanted = file.name == "index.json" ? kIndexName : kModelReportName;
    if (ReportFolderKind(path) != wanted)
      return Error{path.string() + ": error: tierlint did not write this file (it is no " + wanted +
                   "); refusing to replace it: move it away or choose another --out "
                   "folder"};
  }
  // Stale: a model report of an earlier run for a model this run does not
  // have. Only regular files are looked at, not what a symlink points to.
  ReportFolderWrite done;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (names.count(name) || entry.path().extension() != ".json") continue;
    if (!fs::is_regular_file(entry.symlink_status(ec))) continue;
    if (ReportFolderKind(entry.path()) == kModelReportName) done.removed.push_back(name);
  }
  if (ec) return Error{dir + ": error: cannot list the folder: " + ec.message()};
  std::sort(done.removed.begin(), done.removed.end());
  std::string error;
  for (const ReportFile& file : files)
    if (file.name != "index.json" && !WriteOutputFile(dir + "/" + file.name, file.text, &error))
      return Error{error};
  for (const std::string& name : done.removed) {
    fs::remove(fs::path(dir) / name, ec);
    if (ec)
      return Error{dir + "/" + name + ": error: cannot remove the stale report: " + ec.message()};
  }
  for (const ReportFile& file : files)
    if (file.name == "index.json" && !WriteOutputFile(dir + "/" + file.name, file.text, &error))
      return Error{error};
  return done;
}

}  // namespace tierlint
