// Diagnostics: the one way tierlint tells a user about a problem in their input.
// Modelled on Tint's diagnostics list: errors are values, never exceptions across
// module boundaries, and every message points at a file and (where known) a line.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace tierlint {

enum class Severity { kNote, kWarning, kError, kFatal };

const char* SeverityName(Severity severity);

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

bool HasErrors(const std::vector<Diagnostic>& diagnostics);

// Same severity, place, message and notes: the one a user would see twice.
bool SameDiagnostic(const Diagnostic& a, const Diagnostic& b);

}  // namespace tierlint
