#include "reports/sarif.h"

#include <cctype>
#include <map>

#include "reports/report_tools.h"
#include "rules/rule.h"

namespace tierlint {
namespace {

// Report paths are relative to the working folder (%SRCROOT% in CI, the
// checkout) unless the file is outside it: then an absolute file URI, since a
// %SRCROOT%-relative "../x" or "/abs" is not a valid location for code scanning.
// (Percent-encoded: a URI has no spaces, '#' or '%' of its own.)
Json ArtifactLocation(const std::string& file) {
  std::string uri;
  static const char kHex[] = "0123456789ABCDEF";
  for (unsigned char c : file) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      uri += '%';
      uri += kHex[c >> 4];
      uri += kHex[c & 0xf];
    }
  }
  if (!file.empty() && file[0] == '/') return {{"uri", "file://" + uri}};
  return {{"uri", uri}, {"uriBaseId", "%SRCROOT%"}};
}

std::string Level(const std::string& severity) {
  if (severity == "error") return "error";
  if (severity == "warning") return "warning";
  return "note";
}

// Results and notifications point at files the same way: the path as the
// report has it, relative to the checkout (%SRCROOT%) where it is relative.
Json PhysicalLocation(const std::string& file, int line, int column) {
  Json location = {{"artifactLocation", ArtifactLocation(file)}};
  if (line > 0) {
    Json region = {{"startLine", line}};
    if (column > 0) region["startColumn"] = column;
    location["region"] = region;
  }
  return location;
}

// invocations[0]: whether every input was analyzed, and what the run printed on
// stderr (compile errors, missing files). Without it a run whose shaders do not
// compile has no results and code scanning shows it green.
Json Invocation(const Json& report) {
  Json notifications = Json::array();
  for (const Diagnostic& d : ReportDiagnostics(report)) {
    std::string text = d.message;
    for (const std::string& note : d.notes) text += "\n" + note;
    Json notification;
    notification["level"] =
        d.severity == Severity::kFatal ? "error" : Level(SeverityName(d.severity));
    notification["message"] = {{"text", text}};
    if (!d.location.file.empty())
      notification["locations"] =
          Json::array({{{"physicalLocation",
                         PhysicalLocation(d.location.file, d.location.line, d.location.column)}}});
    notifications.push_back(notification);
  }
  Json invocation;
  invocation["executionSuccessful"] = !ReportHasFailures(report);
  if (!notifications.empty()) invocation["toolExecutionNotifications"] = notifications;
  return invocation;
}

}  // namespace

Json ToSarif(const Json& report) {
  Json rules = Json::array();
  std::map<std::string, size_t> rule_index;
  for (const Rule& rule : AllRules()) {
    const RuleInfo& info = rule.info;
    rule_index[info.id] = rules.size();
    rules.push_back(
        {{"id", info.id},
         {"name", info.id},
         {"shortDescription", {{"text", info.summary}}},
         {"fullDescription", {{"text", info.what_it_flags}}},
         {"help",
          {{"text", info.why + "\n\nInstead: " + info.instead}, {"markdown", RuleMarkdown(info)}}},
         {"defaultConfiguration", {{"level", Level(SeverityName(info.default_severity))}}},
         {"properties", {{"tags", {"performance", "mobile-gpu"}}}}});
  }
  Json results = Json::array();
  for (const Json& f : report.value("findings", Json::array())) {
    const std::string rule = f.at("rule").get<std::string>();
    std::string text = f.at("message").get<std::string>();
    for (const Json& note : f.at("notes")) text += "\n" + note.get<std::string>();
    Json result;
    result["ruleId"] = rule;
    if (rule_index.count(rule)) result["ruleIndex"] = rule_index[rule];
    result["level"] = Level(f.at("severity").get<std::string>());
    result["message"] = {{"text", text}};
    // A finding always has a line (1 for the whole file): code scanning wants a region.
    result["locations"] =
        Json::array({{{"physicalLocation", PhysicalLocation(f.at("file").get<std::string>(),
                                                            std::max(1, f.at("line").get<int>()),
                                                            f.at("column").get<int>())}}});
    result["partialFingerprints"] = {{"tierlintFingerprint/v1", f.at("fingerprint")}};
    result["properties"] = {{"models", f.at("models")}, {"variants", f.at("variants")}};
    results.push_back(result);
  }
  Json run;
  run["tool"] = {{"driver",
                  {{"name", "tierlint"},
                   {"version", report.at("tool").at("version")},
                   {"semanticVersion", report.at("tool").at("version")},
                   {"rules", rules}}}};
  run["invocations"] = Json::array({Invocation(report)});
  run["results"] = results;
  run["columnKind"] = "utf16CodeUnits";
  Json sarif;
  sarif["$schema"] = "https://json.schemastore.org/sarif-2.1.0.json";
  sarif["version"] = "2.1.0";
  sarif["runs"] = Json::array({run});
  return sarif;
}

}  // namespace tierlint
