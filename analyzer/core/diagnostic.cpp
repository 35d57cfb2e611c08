#include "core/diagnostic.h"

#include <algorithm>
#include <regex>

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

std::optional<Severity> ParseSeverity(const std::string& name) {
  if (name == "note") return Severity::kNote;
  if (name == "warning") return Severity::kWarning;
  if (name == "error") return Severity::kError;
  return std::nullopt;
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

Diagnostic DiagnosticFromError(const std::string& file, const std::string& error) {
  Diagnostic d;
  d.severity = Severity::kError;
  d.location.file = file;
  d.message = error;
  static const std::regex kPrefixed(R"(^(.*?)(?::(\d+):(\d+))?: error: (.*)$)");
  std::smatch m;
  if (std::regex_match(error, m, kPrefixed) && m[1] == file) {
    if (m[2].matched) {
      d.location.line = std::stoi(m[2]);
      d.location.column = std::stoi(m[3]);
    }
    d.message = m[4];
  }
  return d;
}

}  // namespace tierlint
