// Diagnostics in the JSON report and in cache entries: what a saved report
// must give back to `render`, `html` and SARIF exactly as the run printed it.
#pragma once

#include "core/diagnostic.h"
#include "core/json.h"

namespace tierlint {

Json DiagnosticToJson(const Diagnostic& diagnostic);
// The inverse of DiagnosticToJson (throws on a malformed object).
Diagnostic DiagnosticFromJson(const Json& d);

}  // namespace tierlint
