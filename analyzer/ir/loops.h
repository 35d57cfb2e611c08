// The structured loops of one function and their trip counts, from the IR
// alone. The front end's loop unroller chooses the loops to unroll with it,
// and the control-flow analysis multiplies loop bodies by it; it lives in ir/
// because both need it and the front end must not depend on the analyses.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "ir/module.h"

namespace tierlint {

struct LoopInfo {
  uint32_t header = 0;  // block index
  uint32_t merge = 0;   // block index (may equal the block count when missing)
  uint32_t continue_target = 0;
  std::vector<uint32_t> blocks;        // blocks in the loop, header included
  std::optional<uint64_t> trip_count;  // known iteration count
  uint32_t exit_test_block = 0;        // block whose branch leaves the loop (when known)
  ir::SourceLine line;                 // where the loop starts
};

// Every loop whose header is marked (OpLoopMerge), in block order. A trip count
// is known for the counted loop glslang and spirv-opt emit (an induction phi
// compared with a constant, stepped by a constant).
std::vector<LoopInfo> FindLoops(const ir::Module& module, const ir::Function& function);

}  // namespace tierlint
