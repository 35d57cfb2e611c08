#include <algorithm>
#include <set>
#include <tuple>

#include "lsp/features.h"
#include "reports/sarif.h"

namespace tierlint {
namespace {

// LSP's DiagnosticSeverity.
int SeverityNumber(const std::string& severity) {
  if (severity == "error" || severity == "fatal") return 1;
  if (severity == "warning") return 2;
  return 3;  // note: Information
}

// From the 1-based byte column to the end of the line's text (the whole text
// of the line when the column is 0 or past it).
Json LineRange(const DocumentText& text, int line, int column) {
  const size_t l = line > 0 ? static_cast<size_t>(line - 1) : 0;
  const std::string& s = text.Line(l);
  const size_t first_text = std::min(s.find_first_not_of(" \t"), s.size());
  size_t start = column > 0 ? static_cast<size_t>(column - 1) : first_text;
  if (start >= s.size()) start = first_text;
  size_t end = s.find_last_not_of(" \t\r");
  end = end == std::string::npos ? s.size() : end + 1;
  if (end < start) end = start;
  return {{"start", {{"line", l}, {"character", text.Utf16Column(l, start)}}},
          {"end", {{"line", l}, {"character", text.Utf16Column(l, end)}}}};
}

}  // namespace

Json PublishDiagnosticsParams(const DocumentAnalysis& analysis, const DocumentText& text,
                              const std::string& uri, int version) {
  Json diagnostics = Json::array();
  // Where a message is and what it says: a front-end error that a finding
  // (compile-error) already reports is not shown twice.
  std::set<std::tuple<int, std::string>> shown;
  const auto place = [&](const std::string& file, int line, int column, std::string* message) {
    if (file.empty() || file == analysis.path) return LineRange(text, line, column);
    *message = "in " + file + ":" + std::to_string(line) + ": " + *message;
    return LineRange(text, 1, 0);
  };
  for (const Json& f : analysis.report.value("findings", Json::array())) {
    std::string message = f.value("message", "");
    const int line = f.value("line", 0);
    shown.emplace(line, message);
    const std::string rule = f.value("rule", "");
    Json d;
    d["range"] = place(f.value("file", ""), line, f.value("column", 0), &message);
    d["severity"] = SeverityNumber(f.value("severity", "note"));
    d["code"] = rule;
    d["codeDescription"] = {{"href", RuleHelpUri(rule)}};
    d["source"] = "tierlint";
    // Which GPUs, in the message itself: most clients (Neovim, Helix, eglot)
    // show no related information.
    std::string gpus;
    for (const Json& model : f.value("models", Json::array()))
      if (model.is_string()) gpus += (gpus.empty() ? "" : ", ") + model.get<std::string>();
    d["message"] = gpus.empty() ? message : message + " (on " + gpus + ")";
    // The per-GPU notes ("on mali-400-mp: 14.1 cycles needed, ...") point at
    // the finding itself: the place the numbers are about.
    Json related = Json::array();
    for (const Json& note : f.value("notes", Json::array()))
      if (note.is_string())
        related.push_back({{"location", {{"uri", uri}, {"range", d["range"]}}}, {"message", note}});
    if (!related.empty()) d["relatedInformation"] = related;
    d["data"] = {{"rule", rule}};
    diagnostics.push_back(d);
  }
  // The front end's messages, once per place and text over the variants.
  for (const Json& input : analysis.report.value("inputs", Json::array())) {
    for (const Json& fd : input.value("diagnostics", Json::array())) {
      std::string message = fd.value("message", "");
      const int line = fd.value("line", 0);
      if (!shown.emplace(line, message).second) continue;
      const std::string variant = input.at("variant").value("name", "");
      Json d;
      d["range"] = place(fd.value("file", ""), line, fd.value("column", 0), &message);
      d["severity"] = SeverityNumber(fd.value("severity", "error"));
      d["source"] = "tierlint";
      d["message"] = message + (variant.empty() ? "" : " (variant " + variant + ")");
      diagnostics.push_back(d);
    }
  }
  for (const std::string& problem : analysis.problems) {
    if (!shown.emplace(0, problem).second) continue;
    diagnostics.push_back({{"range", LineRange(text, 1, 0)},
                           {"severity", 1},
                           {"source", "tierlint"},
                           {"message", problem}});
  }
  return {{"uri", uri}, {"version", version}, {"diagnostics", diagnostics}};
}

}  // namespace tierlint
