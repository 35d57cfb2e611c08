// Findings as a compiler prints them: `path:line:col: warning: message [rule]`,
// the source line with a caret, notes with the numbers per model, then a
// summary of files, variants, findings by severity and the worst variant per tier.
#pragma once

#include <string>

#include "core/json.h"

namespace tierlint {

std::string RenderFindings(const Json& report, bool color);

}  // namespace tierlint
