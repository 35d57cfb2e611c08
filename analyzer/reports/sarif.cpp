#include "reports/sarif.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <utility>

#include "core/paths.h"
#include "findings/fingerprint.h"
#include "reports/report_tools.h"
#include "rules/rule.h"

#ifndef TIERLINT_HOMEPAGE_URL  // set by analyzer/CMakeLists.txt from the CMake cache
#error "TIERLINT_HOMEPAGE_URL is not defined"
#endif

namespace tierlint {
namespace {

constexpr const char* kSourceRoot = "%SRCROOT%";

// Report paths are relative to the working folder; with a source root they are
// made relative to it. Either way a file outside %SRCROOT% gets an absolute
// file URI, since a %SRCROOT%-relative "../x" or "/abs" is not a valid
// location for code scanning.
Json ArtifactLocation(const std::string& file, const SarifOptions& options) {
  const std::string path =
      options.source_root.empty() ? file : PathRelativeTo(file, options.source_root);
  if (!path.empty() && path[0] == '/') return {{"uri", "file://" + PercentEncodePath(path)}};
  return {{"uri", PercentEncodePath(path)}, {"uriBaseId", kSourceRoot}};
}

std::string Level(const std::string& severity) {
  if (severity == "error") return "error";
  if (severity == "warning") return "warning";
  return "note";
}

std::string Level(Severity severity) {
  return severity == Severity::kFatal ? "error" : Level(SeverityName(severity));
}

// Results and notifications point at files the same way.
Json PhysicalLocation(const SourceLocation& where, const SarifOptions& options) {
  Json location = {{"artifactLocation", ArtifactLocation(where.file, options)}};
  if (where.line > 0) {
    Json region = {{"startLine", where.line}};
    if (where.column > 0) region["startColumn"] = where.column;
    location["region"] = region;
  }
  return location;
}

std::string DiagnosticText(const Diagnostic& d) {
  std::string text = d.message;
  for (const std::string& note : d.notes) text += "\n" + note;
  return text;
}

// invocations[0]: whether every input was analyzed, and what the run printed on
// stderr (compile errors, missing files), for the tool's status page; the
// compile errors are results too (CompileErrorResults).
Json Invocation(const Json& report, const SarifOptions& options) {
  Json notifications = Json::array();
  for (const Diagnostic& d : ReportDiagnostics(report)) {
    Json notification;
    notification["level"] = Level(d.severity);
    notification["message"] = {{"text", DiagnosticText(d)}};
    if (!d.location.file.empty())
      notification["locations"] =
          Json::array({{{"physicalLocation", PhysicalLocation(d.location, options)}}});
    notifications.push_back(notification);
  }
  Json invocation;
  invocation["executionSuccessful"] = !ReportHasFailures(report);
  if (!notifications.empty()) invocation["toolExecutionNotifications"] = notifications;
  return invocation;
}

// "dependent-texture-read" -> "DependentTextureRead": SARIF's rule `name` is a
// readable identifier distinct from the opaque `id` (multitool SARIF1001).
std::string PascalCaseName(const std::string& id) {
  std::string name;
  bool upper = true;
  for (char c : id) {
    if (c == '-') {
      upper = true;
      continue;
    }
    name += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return name;
}

Json RuleDescriptor(const RuleInfo& info, const std::vector<std::string>& tags) {
  return {{"id", info.id},
          {"name", PascalCaseName(info.id)},
          {"shortDescription", {{"text", info.summary}}},
          {"fullDescription", {{"text", info.what_it_flags}}},
          {"help",
           {{"text", info.why + "\n\nInstead: " + info.instead}, {"markdown", RuleMarkdown(info)}}},
          {"helpUri", RuleHelpUri(info.id)},
          {"defaultConfiguration", {{"level", Level(info.default_severity)}}},
          {"properties", {{"tags", tags}}}};
}

// An input's error at a line (glslang's, the preprocessor's: a missing
// #include) is an alert there, as a finding is: code scanning shows no alert
// for notifications. Errors without a line (invalid SPIR-V, a missing file, a
// time-out) stay notifications only: they point at no code. The fingerprint is the rule, file
// and message (a report has no source text to hash), with the occurrence
// number when one file has the same error twice.
Json CompileErrorResults(const Json& report, const SarifOptions& options, size_t rule_index) {
  const RuleInfo& rule = *FindInputErrorRule("compile-error");
  Json results = Json::array();
  std::map<std::pair<std::string, std::string>, int> occurrences;
  for (const Diagnostic& d : InputDiagnostics(report)) {
    if (d.severity < Severity::kError || d.location.file.empty() || d.location.line <= 0) continue;
    const int occurrence = occurrences[{d.location.file, d.message}]++;
    const std::string identity =
        occurrence == 0 ? d.message : d.message + "\n#" + std::to_string(occurrence);
    Json result;
    result["ruleId"] = rule.id;
    result["ruleIndex"] = rule_index;
    result["level"] = "error";
    result["message"] = {{"text", DiagnosticText(d)}};
    result["locations"] =
        Json::array({{{"physicalLocation", PhysicalLocation(d.location, options)}}});
    result["partialFingerprints"] = {
        {"tierlintFingerprint/v1", FindingFingerprint(rule.id, d.location.file, {}, 0, identity)}};
    results.push_back(result);
  }
  return results;
}

Json OriginalUriBaseIds(const SarifOptions& options) {
  std::string root = std::filesystem::path(options.source_root).lexically_normal().string();
  if (root.empty() || root.back() != '/') root += '/';  // a base URI ends with '/'
  return {{kSourceRoot, {{"uri", "file://" + PercentEncodePath(root)}}}};
}

}  // namespace

std::string RuleHelpUri(const std::string& rule_id) {
  return std::string(TIERLINT_HOMEPAGE_URL) + "/blob/main/docs/rules/" + rule_id + ".md";
}

Json ToSarif(const Json& report, const SarifOptions& options) {
  Json rules = Json::array();
  std::map<std::string, size_t> rule_index;
  for (const Rule& rule : AllRules()) {
    rule_index[rule.info.id] = rules.size();
    rules.push_back(RuleDescriptor(rule.info, {"performance", "mobile-gpu"}));
  }
  for (const RuleInfo& info : InputErrorRules()) {
    rule_index[info.id] = rules.size();
    rules.push_back(RuleDescriptor(info, {"correctness"}));
  }
  Json results = Json::array();
  for (const Json& f : ArrayMember(report, "findings")) {
    const std::string rule = f.at("rule").get<std::string>();
    std::string text = f.at("message").get<std::string>();
    for (const Json& note : f.at("notes")) text += "\n" + note.get<std::string>();
    Json result;
    result["ruleId"] = rule;
    if (rule_index.count(rule)) result["ruleIndex"] = rule_index[rule];
    result["level"] = Level(f.at("severity").get<std::string>());
    result["message"] = {{"text", text}};
    // A finding always has a line (1 for the whole file): code scanning wants a region.
    const SourceLocation where{f.at("file").get<std::string>(),
                               std::max(1, f.at("line").get<int>()), f.at("column").get<int>()};
    result["locations"] = Json::array({{{"physicalLocation", PhysicalLocation(where, options)}}});
    result["partialFingerprints"] = {{"tierlintFingerprint/v1", f.at("fingerprint")}};
    result["properties"] = {{"models", f.at("models")}, {"variants", f.at("variants")}};
    results.push_back(result);
  }
  for (Json& result : CompileErrorResults(report, options, rule_index.at("compile-error")))
    results.push_back(std::move(result));
  Json run;
  run["tool"] = {{"driver",
                  {{"name", "tierlint"},
                   {"version", report.at("tool").at("version")},
                   {"semanticVersion", report.at("tool").at("version")},
                   {"informationUri", TIERLINT_HOMEPAGE_URL},
                   {"rules", rules}}}};
  if (!options.source_root.empty()) run["originalUriBaseIds"] = OriginalUriBaseIds(options);
  run["invocations"] = Json::array({Invocation(report, options)});
  run["results"] = results;
  run["columnKind"] = "utf16CodeUnits";
  Json sarif;
  sarif["$schema"] = "https://json.schemastore.org/sarif-2.1.0.json";
  sarif["version"] = "2.1.0";
  sarif["runs"] = Json::array({run});
  return sarif;
}

}  // namespace tierlint
