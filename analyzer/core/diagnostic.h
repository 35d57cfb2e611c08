// Diagnostics: the one way tierlint tells a user about a problem in their input.
// Modelled on Tint's diagnostics list: errors are values, never exceptions across
// module boundaries, and every message points at a file and (where known) a line.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tierlint {

enum class Severity { kNote, kWarning, kError, kFatal };

const char* SeverityName(Severity severity);
// The inverse of SeverityName for what users write ("note", "warning",
// "error"); "fatal" is tierlint's own and no user setting.
std::optional<Severity> ParseSeverity(const std::string& name);

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 = the whole file
  int column = 0;  // 1-based; 0 = unknown
};

struct Diagnostic {
  Diagnostic() = default;
  // (A constructor rather than aggregate initialization: most diagnostics have
  // no notes, and {severity, location, message} then says so without warnings.)
  Diagnostic(Severity severity, SourceLocation location, std::string message,
             std::vector<std::string> notes = {})
      : severity(severity),
        location(std::move(location)),
        message(std::move(message)),
        notes(std::move(notes)) {}

  Severity severity = Severity::kError;
  SourceLocation location;
  std::string message;             // lower-case, one sentence
  std::vector<std::string> notes;  // follow-up lines with the numbers
};

// "file:line:col: error: message" (parts that are unknown are left out).
std::string FormatDiagnostic(const Diagnostic& diagnostic);

// A diagnostic from a loader's "file[:line:col]: error: message" text (config
// and model loaders return such text); the location is kept when it names `file`.
Diagnostic DiagnosticFromError(const std::string& file, const std::string& error);

bool HasErrors(const std::vector<Diagnostic>& diagnostics);

// Same severity, place, message and notes: the one a user would see twice.
bool SameDiagnostic(const Diagnostic& a, const Diagnostic& b);

}  // namespace tierlint
