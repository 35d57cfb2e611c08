// Findings as a compiler prints them: `path:line:col: warning: message [rule]`,
// the source line with a caret, notes with the numbers per model, then a
// summary of files, variants, findings by severity and the worst variant per tier.
#pragma once

#include <string>

#include "core/json.h"

namespace tierlint {

class SourceRoot;  // reports/source_root.h

// `sources`: where the source lines shown under each finding are read from, a
// saved report's source root (`render`); null for the report of the run just
// made, whose paths are the files it read.
std::string RenderFindings(const Json& report, bool color, SourceRoot* sources = nullptr);

}  // namespace tierlint
