// The value ranges a user gives in the shader's comments, for the value-range
// analysis (analyses/value_ranges.h): `// tierlint: range(uRoughness, 0.03, 1.0)`.
#pragma once

#include <map>
#include <string>
#include <utility>

namespace tierlint {

// User-supplied ranges: variable (or uniform block member) name -> [lo, hi].
using UserRanges = std::map<std::string, std::pair<double, double>>;

// Extracts `tierlint: range(NAME, LO, HI)` annotations from source comments
// (`// tierlint: range(uRoughness, 0.03, 1.0)`; several range(...) may follow
// one `tierlint:`, and a block comment's may span lines). NAME is an
// identifier, dots allowed after its first character (`Params.uTint`); LO and
// HI are numbers strtod reads whole. LO > HI, NaN and unparsable numbers are
// ignored; a later annotation of a name replaces an earlier one.
UserRanges ParseRangeComments(const std::string& source);

}  // namespace tierlint
