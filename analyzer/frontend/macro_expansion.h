// Macro expansion limit: an upper bound on the tokens each macro use expands
// to, computed from the #define lines alone, before glslang runs. Thirty lines
// of `#define M1 M0 M0` make 2^30 tokens, and glslang's preprocessor spends
// minutes and gigabytes expanding them before a timeout or a memory limit can
// stop it, with nothing to say about why. The bound finds the use and the
// chain of macros in milliseconds and names them.
//
// The bound is conservative where the preprocessor is dynamic: every
// definition of a name counts (whichever #if branch or #undef would pick), the
// arguments of a function-like macro count as the largest one, and a macro
// inside its own expansion counts as one token (it is not expanded again).
// Token pasting that makes new macro names is not followed; such an expansion
// is still stopped by --timeout.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"

namespace tierlint {

struct MacroSourceText {
  std::string path;  // for diagnostics; "" = not reported (a preamble)
  std::string text;
};

// The first macro use (in the order of `texts`, then of lines) whose expansion
// may exceed `max_tokens` tokens, as an error at that use; nothing when every
// use stays within it or when `max_tokens` is 0 (no limit).
std::optional<Diagnostic> FindOversizedMacroUse(const std::vector<MacroSourceText>& texts,
                                                uint64_t max_tokens);

}  // namespace tierlint
