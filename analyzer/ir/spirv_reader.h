// Reads a SPIR-V binary into the compact IR. Never reads out of bounds, whatever
// the bytes: every word count is checked against the buffer before use. Expects
// (but does not require) a module that spirv-val has accepted.
#pragma once

#include <cstdint>
#include <vector>

#include "core/result.h"
#include "ir/module.h"

namespace tierlint::ir {

Result<Module> ReadSpirv(const std::vector<uint32_t>& words);
Result<Module> ReadSpirv(const uint32_t* words, size_t word_count);

// Whether any instruction of `words` has `opcode`: a scan of the instruction
// headers only, so that a pass can skip the many modules it has nothing to do
// in without reading them. Stops at a malformed length.
bool ContainsOpcode(const std::vector<uint32_t>& words, uint32_t opcode);

}  // namespace tierlint::ir
