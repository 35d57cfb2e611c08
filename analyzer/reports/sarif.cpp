#include "reports/sarif.h"

#include <cctype>
#include <map>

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
    Json region = {{"startLine", std::max(1, f.at("line").get<int>())}};
    if (f.at("column").get<int>() > 0) region["startColumn"] = f.at("column").get<int>();
    Json result;
    result["ruleId"] = rule;
    if (rule_index.count(rule)) result["ruleIndex"] = rule_index[rule];
    result["level"] = Level(f.at("severity").get<std::string>());
    result["message"] = {{"text", text}};
    result["locations"] =
        Json::array({{{"physicalLocation",
                       {{"artifactLocation", ArtifactLocation(f.at("file").get<std::string>())},
                        {"region", region}}}}});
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
  run["results"] = results;
  run["columnKind"] = "utf16CodeUnits";
  Json sarif;
  sarif["$schema"] = "https://json.schemastore.org/sarif-2.1.0.json";
  sarif["version"] = "2.1.0";
  sarif["runs"] = Json::array({run});
  return sarif;
}

}  // namespace tierlint
