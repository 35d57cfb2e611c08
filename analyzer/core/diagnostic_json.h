// Diagnostics in the JSON report and in cache entries: what a saved report
// must give back to `render`, `html` and SARIF exactly as the run printed it.
#pragma once

#include <vector>

#include "core/diagnostic.h"
#include "core/json.h"

namespace tierlint {

Json DiagnosticToJson(const Diagnostic& diagnostic);
// The inverse of DiagnosticToJson (throws on a malformed object).
Diagnostic DiagnosticFromJson(const Json& d);

// A list of diagnostics as a JSON array (a report's and each input's "diagnostics").
Json DiagnosticsJson(const std::vector<Diagnostic>& diagnostics);

}  // namespace tierlint
