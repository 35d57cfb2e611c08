#include "reports/report_tools.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "core/diagnostic_json.h"
#include "core/file_io.h"
#include "findings/finding_set.h"
#include "findings/variant_notes.h"
#include "reports/profile_json.h"

namespace tierlint {

Result<Json> ReadReport(const std::string& path) {
  // Parsed as it streams in (not core/file_io's ReadFile): a report can be
  // large, and a read error (a folder given as the report) is an exception
  // the message below names.
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": error: cannot read the report"};
  try {
    Json j = Json::parse(in);
    if (!j.is_object() || !j.contains("schema") ||
        j["schema"].value("name", "") != "tierlint-report")
      return Error{path + ": error: not a tierlint JSON report (schema.name != tierlint-report)"};
    return j;
  } catch (const std::exception& e) {
    return Error{path + ": error: malformed JSON report: " + e.what()};
  }
}

namespace {

// A saved report may have been edited by hand: a malformed diagnostic is
// skipped rather than thrown across the library's boundary.
std::vector<Diagnostic> DiagnosticsOf(const Json& list) {
  std::vector<Diagnostic> out;
  if (!list.is_array()) return out;
  for (const Json& d : list) {
    try {
      out.push_back(DiagnosticFromJson(d));
    } catch (const std::exception&) {
    }
  }
  return out;
}

}  // namespace

std::string InputLabel(const Json& input) {
  std::string label = input.at("file").get<std::string>();
  const std::string variant = input.at("variant").value("name", "");
  if (!variant.empty()) label += " [" + variant + "]";
  return label;
}

size_t ReportSizeHint(const Json& report) {
  constexpr size_t kBytesPerPart = 8 << 10;
  size_t parts = 1;
  for (const Json& input : ArrayMember(report, "inputs"))
    parts += 1 + ArrayMember(input, "gpus").size();
  return parts * kBytesPerPart;
}

std::vector<Diagnostic> ReportDiagnostics(const Json& report) {
  std::vector<Diagnostic> out = DiagnosticsOf(report.value("diagnostics", Json::array()));
  for (Diagnostic& diagnostic : InputDiagnostics(report)) out.push_back(std::move(diagnostic));
  return out;
}

std::vector<Diagnostic> InputDiagnostics(const Json& report) {
  std::vector<Diagnostic> out;
  const Json& inputs = ArrayMember(report, "inputs");
  for (size_t begin = 0; begin < inputs.size();) {
    // One file's variants are consecutive entries.
    size_t end = begin + 1;
    while (end < inputs.size() &&
           inputs[end].value("file_index", 0) == inputs[begin].value("file_index", 0) &&
           inputs[end].value("file", "") == inputs[begin].value("file", ""))
      ++end;
    std::vector<std::pair<std::string, std::vector<Diagnostic>>> per_variant;
    for (size_t i = begin; i < end; ++i)
      per_variant.emplace_back(inputs[i].value("variant", Json::object()).value("name", ""),
                               DiagnosticsOf(ArrayMember(inputs[i], "diagnostics")));
    for (Diagnostic& diagnostic : DiagnosticsOnce(per_variant))
      out.push_back(std::move(diagnostic));
    begin = end;
  }
  return out;
}

bool ReportHasFailures(const Json& report) {
  for (const Json& input : ArrayMember(report, "inputs"))
    if (input.value("status", "ok") != "ok") return true;
  return HasErrors(DiagnosticsOf(report.value("diagnostics", Json::array())));
}

namespace {

std::string ShardName(const Json& shard) {
  return std::to_string(shard.value("index", 0)) + "/" + std::to_string(shard.value("count", 0));
}

// Whether `reports` are the shards of one run; an error naming the files if not.
Result<bool> CheckShardSet(const std::vector<Json>& reports, const std::vector<std::string>& names,
                           const MergeOptions& options, std::vector<std::string>* warnings) {
  auto name = [&](size_t i) {
    return i < names.size() ? names[i] : "report " + std::to_string(i + 1);
  };
  const Json& first = reports.front();
  for (size_t i = 1; i < reports.size(); ++i) {
    const Json& r = reports[i];
    if (r.value("tool", Json()) != first.value("tool", Json()))
      return Error{name(i) + " and " + name(0) + " were made by different tool versions"};
    if (r.value("models", Json()) != first.value("models", Json()))
      return Error{name(i) + " and " + name(0) + " were made with different GPU models"};
    if (r.value("baseline", Json()) != first.value("baseline", Json()))
      return Error{name(i) + " and " + name(0) + " were made with different --baseline shaders"};
  }
  // Reports made without --shard (or with --shard 1/1) are whole runs: one
  // merges to itself, two would count their shared inputs twice.
  std::vector<size_t> sharded, whole;
  for (size_t i = 0; i < reports.size(); ++i)
    (reports[i].contains("shard") ? sharded : whole).push_back(i);
  if (!whole.empty() && !sharded.empty())
    return Error{name(whole.front()) + " was made without --shard but " + name(sharded.front()) +
                 " is shard " + ShardName(reports[sharded.front()]["shard"]) +
                 ": merge combines the --shard K/N reports of one run"};
  if (whole.size() > 1)
    return Error{name(whole[0]) + " and " + name(whole[1]) +
                 " were made without --shard: merge combines the --shard K/N reports of one run"};
  if (sharded.empty()) return true;
  const Json& shard0 = first["shard"];
  const int count = shard0.value("count", 0);
  std::map<int, size_t> by_index;
  for (size_t i = 0; i < reports.size(); ++i) {
    const Json& shard = reports[i]["shard"];
    if (shard.value("count", 0) != count)
      return Error{name(i) + " is shard " + ShardName(shard) + " but " + name(0) + " is shard " +
                   ShardName(shard0) + ": the shards of one run have the same N"};
    if (shard.value("run", "") != shard0.value("run", ""))
      return Error{name(i) + " and " + name(0) +
                   " were made with different options or inputs (paths, -D, -I, --variant, "
                   "--config, lint or analyze...): they are not shards of one run"};
    auto [it, inserted] = by_index.emplace(shard.value("index", 0), i);
    if (!inserted)
      return Error{name(it->second) + " and " + name(i) + " are both shard " + ShardName(shard) +
                   (name(it->second) == name(i) ? " (the same file given twice)" : "")};
  }
  std::string missing;
  int missing_count = 0;
  for (int k = 1; k <= count; ++k)
    if (!by_index.count(k)) {
      missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(count);
      ++missing_count;
    }
  if (missing_count > 0) {
    const std::string what = (missing_count == 1 ? "shard " : "shards ") + missing + " missing";
    if (!options.allow_missing_shards)
      return Error{what + " (" + std::to_string(by_index.size()) + " of " + std::to_string(count) +
                   " given); pass --allow-missing-shards to merge the others"};
    if (warnings) warnings->push_back(what + ": the merged report lacks their inputs");
  }
  return true;
}

}  // namespace

Result<Json> MergeReports(const std::vector<Json>& shards, const std::vector<std::string>& names,
                          const MergeOptions& options, std::vector<std::string>* warnings) {
  if (shards.empty()) return Error{"merge needs at least one report"};
  auto checked = CheckShardSet(shards, names, options, warnings);
  if (!checked) return Error{checked.error()};
  const Json& first = shards.front();
  Json merged;
  merged["schema"] = first["schema"];
  merged["tool"] = first["tool"];
  merged["models"] = first["models"];
  if (first.contains("baseline")) merged["baseline"] = first["baseline"];
  std::vector<Json> inputs;
  // Every shard gives the run's own diagnostics (a missing input, a bad config):
  // once each, in the order an unsharded run gives them.
  Json diagnostics = Json::array();
  for (const Json& shard : shards)
    for (const Json& d : shard.value("diagnostics", Json::array()))
      if (std::find(diagnostics.begin(), diagnostics.end(), d) == diagnostics.end())
        diagnostics.push_back(d);
  if (!diagnostics.empty()) merged["diagnostics"] = diagnostics;
  bool any_findings = false;
  FindingSet findings;
  std::vector<std::string> model_order;
  for (const Json& m : first["models"]) model_order.push_back(m["id"].get<std::string>());
  for (const Json& shard : shards) {
    for (const Json& input : shard["inputs"]) inputs.push_back(input);
    if (shard.contains("findings")) {
      any_findings = true;
      for (const Json& f : shard["findings"]) findings.AddRendered(f);
    }
  }
  std::stable_sort(inputs.begin(), inputs.end(), [](const Json& a, const Json& b) {
    return std::make_tuple(a.value("file_index", 0), a["variant"].value("index", 0)) <
           std::make_tuple(b.value("file_index", 0), b["variant"].value("index", 0));
  });
  merged["inputs"] = inputs;
  if (any_findings) merged["findings"] = findings.ToJson(model_order);
  return merged;
}

namespace {

std::vector<std::string> ModelIds(const Json& report) {
  std::vector<std::string> ids;
  for (const Json& m : report.value("models", Json::array())) ids.push_back(m.value("id", ""));
  return ids;
}

}  // namespace

namespace {

// The finding with only the models in `keep`: its notes, numbers and variants
// rebuilt as a run on those models alone would have given them. The
// fingerprint stays (it does not depend on the models).
Json FindingOnlyOn(const Json& finding, const std::set<std::string>& keep,
                   const std::vector<std::string>& model_order) {
  Json trimmed = finding;
  trimmed["models"] = Json::array();
  for (const Json& m : finding["models"])
    if (keep.count(m.get<std::string>())) trimmed["models"].push_back(m);
  for (const char* key : {"model_notes", "note_sources", "model_variants", "other_notes", "data"}) {
    if (!trimmed.contains(key)) continue;
    Json kept = Json::object();
    for (const auto& [model, value] : trimmed[key].items())
      if (keep.count(model)) kept[model] = value;
    trimmed[key] = kept;
  }
  if (finding.contains("model_variants")) {
    std::set<std::string> variants;
    for (const auto& [model, list] : trimmed["model_variants"].items())
      for (const Json& v : list) variants.insert(v.get<std::string>());
    trimmed["variants"] = Json(std::vector<std::string>(variants.begin(), variants.end()));
  }
  FindingSet set;
  set.AddRendered(trimmed);
  Json rebuilt = set.ToJson(model_order).at(0);
  rebuilt["fingerprint"] = finding["fingerprint"];
  return rebuilt;
}

}  // namespace

size_t FilterBaselineFindings(Json* report, const Json& baseline) {
  if (!report->contains("findings")) return 0;
  // Per known finding, the models it fired on then.
  std::map<std::tuple<std::string, std::string, std::string>, std::set<std::string>> known;
  for (const Json& f : ArrayMember(baseline, "findings")) {
    auto& models = known[{f.value("rule", ""), f.value("file", ""), f.value("fingerprint", "")}];
    for (const Json& m : f.value("models", Json::array()))
      if (m.is_string()) models.insert(m.get<std::string>());
  }
  const std::vector<std::string> model_order = ModelIds(*report);
  Json kept = Json::array();
  size_t dropped = 0;
  for (const Json& f : (*report)["findings"]) {
    auto it = known.find({f["rule"].get<std::string>(), f["file"].get<std::string>(),
                          f["fingerprint"].get<std::string>()});
    if (it == known.end()) {
      kept.push_back(f);
      continue;
    }
    // A known finding that fires on more GPUs now is news on those only.
    std::set<std::string> new_models;
    for (const Json& m : f["models"])
      if (!it->second.count(m.get<std::string>())) new_models.insert(m.get<std::string>());
    if (new_models.empty())
      ++dropped;
    else
      kept.push_back(FindingOnlyOn(f, new_models, model_order));
  }
  (*report)["findings"] = kept;
  return dropped;
}

}  // namespace tierlint
