// Naming the variants a diagnostic came from, so a user knows which keywords to
// set to reproduce it: one file's variants often give the same message, which
// is printed once ("in variant FAST (1 of 4)" when only some gave it).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/diagnostic.h"

namespace tierlint {

// "in variant FAST (1 of 4)", "in variants the one without keywords, FAST (2 of 4)".
std::string VariantsNote(const std::vector<std::string>& names, size_t variant_count);

// One file's diagnostics, per variant (its name, and what it gave), as the
// user reads them: each distinct diagnostic once, in first-seen order, with a
// VariantsNote when not every variant gave it.
std::vector<Diagnostic> DiagnosticsOnce(
    const std::vector<std::pair<std::string, std::vector<Diagnostic>>>& per_variant);

}  // namespace tierlint
