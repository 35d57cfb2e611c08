#include "core/diagnostic_json.h"

namespace tierlint {

Json DiagnosticToJson(const Diagnostic& d) {
  Json j;
  j["severity"] = SeverityName(d.severity);
  j["file"] = d.location.file;
  j["line"] = d.location.line;
  j["column"] = d.location.column;
  j["message"] = d.message;
  if (!d.notes.empty()) j["notes"] = d.notes;
  return j;
}

Diagnostic DiagnosticFromJson(const Json& d) {
  Diagnostic diagnostic;
  const std::string severity = d.at("severity").get<std::string>();
  diagnostic.severity = severity == "warning" ? Severity::kWarning
                        : severity == "note"  ? Severity::kNote
                        : severity == "fatal" ? Severity::kFatal
                                              : Severity::kError;
  diagnostic.location = {d.at("file").get<std::string>(), d.at("line").get<int>(),
                         d.at("column").get<int>()};
  diagnostic.message = d.at("message").get<std::string>();
  if (d.contains("notes")) diagnostic.notes = d.at("notes").get<std::vector<std::string>>();
  return diagnostic;
}

Json DiagnosticsJson(const std::vector<Diagnostic>& diagnostics) {
  Json out = Json::array();
  for (const Diagnostic& d : diagnostics) out.push_back(DiagnosticToJson(d));
  return out;
}

}  // namespace tierlint
