#include "core/diagnostic.h"

#include <algorithm>

namespace tierlint {

const char* SeverityName(Severity severity) {
  switch (severity) {
    case Severity::kNote:
      return "note";
    case Severity::kWarning:
      return "warning";
    case Severity::kError:
      return "error";
    case Severity::kFatal:
      return "fatal";
  }
  return "error";
}

std::string FormatDiagnostic(const Diagnostic& diagnostic) {
  std::string out = diagnostic.location.file.empty() ? "tierlint" : diagnostic.location.file;
  if (diagnostic.location.line > 0) {
    out += ":" + std::to_string(diagnostic.location.line);
    if (diagnostic.location.column > 0) out += ":" + std::to_string(diagnostic.location.column);
  }
  out += ": ";
  out += SeverityName(diagnostic.severity);
  out += ": ";
  out += diagnostic.message;
  for (const std::string& note : diagnostic.notes) out += "\n  note: " + note;
  return out;
}

bool HasErrors(const std::vector<Diagnostic>& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& d) {
    return d.severity == Severity::kError || d.severity == Severity::kFatal;
  });
}

bool SameDiagnostic(const Diagnostic& a, const Diagnostic& b) {
  return a.severity == b.severity && a.location.file == b.location.file &&
         a.location.line == b.location.line && a.location.column == b.location.column &&
         a.message == b.message && a.notes == b.notes;
}

}  // namespace tierlint
