// Shader variants: the keyword axes a shader declares (Unity's convention:
// `#pragma multi_compile A B C` / `#pragma shader_feature _ X`, one pragma = one
// axis, `_` = no keyword) or the user adds (--variant 'A,B', the config's
// variant sets). The variants are the cartesian product of the axes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/result.h"

namespace tierlint {

struct VariantAxis {
  std::vector<std::string> keywords;  // "_" = none of them
  std::string origin;                 // "pragma", "command line", "config"
  int line = 0;                       // the pragma's line
};

struct Variant {
  std::string name;                  // active keywords joined by "+"; "" = none
  std::vector<std::string> defines;  // the keywords to #define
};

std::vector<VariantAxis> FindPragmaAxes(const std::string& source);

// An axis from "A,B,_"; empty when the text has no keyword.
VariantAxis ParseVariantAxis(const std::string& text, const std::string& origin);

// Adds a user axis (--variant, the config's "variants"). An axis whose keywords
// all belong to one axis already there narrows that axis to them (`--variant A1`
// on `#pragma multi_compile _ A1 A2` builds only A1; `_,A2` builds none and A2):
// keywords of one axis exclude each other, so adding them as a second axis would
// make variants like A1+A2 that never exist. Any other axis is a new one.
void AddUserAxis(VariantAxis axis, std::vector<VariantAxis>* axes);

// The product of the axes in declaration order; an error saying how many there
// would be and how to narrow them when they exceed `max_variants`.
Result<std::vector<Variant>> ExpandVariants(const std::vector<VariantAxis>& axes,
                                            size_t max_variants);

constexpr size_t kDefaultMaxVariants = 256;

}  // namespace tierlint
