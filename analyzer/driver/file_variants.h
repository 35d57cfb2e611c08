// One input file as the variants it declares: keyword axes from its #pragma
// lines (frontend/variants.h), its config's and the command line's, expanded,
// and each distinct variant compiled and analyzed.
#pragma once

#include <string>
#include <vector>

#include "analyses/analyzed_input.h"
#include "driver/config.h"
#include "driver/run.h"

namespace tierlint {

// Every variant of one file: the distinct ones analyzed, the others marked
// identical_to the first variant with the same preprocessed text. A file that
// cannot be read, or whose variants exceed --max-variants, is one failed entry.
std::vector<AnalyzedInput> AnalyzeFileVariants(const std::string& path, const RunOptions& options,
                                               const LintConfig& config);

}  // namespace tierlint
