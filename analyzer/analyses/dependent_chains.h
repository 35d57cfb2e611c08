// Dependent chains: the longest run of instructions in a block that each wait
// for the one before, in issue slots, on a pipe that does not interlock.
//
// Why: Adreno 3xx/4xx have no ALU interlocks; ir3's scheduler must put
// `delay` slots between an ALU result and the instruction reading it, and
// fills them with independent work where it has some, else with nops (ir3
// `inst` counts both). A long shader of independent work hides them: the
// synthetic calibration shaders are 18% nops (median). A real shader is a
// chain (interpolate, fetch, a few dependent ops, write): raylib's GLSL ES
// 1.00 shaders are 41% nops, and an issue count of the work alone is low by
// the same share (shared/calibration: tierlint / ir3 non_nops is 1.20-1.25 on
// every set, tierlint / inst 1.02-1.04 on synthetic, 0.64 on raylib).
//
// Chain rules: an arithmetic instruction issues one slot per result
// component (a scalar ISA); an interpolated input load is one bary.f per
// component; complex ops and fetches report through sync flags, so waiting
// for their result costs no slot here; the other lanes of a vector producer
// fill its consumer's delay (lane 0 of the consumer issues after the
// producer's last lane). A load of a variable the block stored before is
// ready when the stored value is. Values from other blocks count as ready.
#pragma once

#include "ir/module.h"

namespace tierlint {

struct ChainDelays {
  // Slots between an ALU result and an ALU instruction reading it.
  double alu_to_alu = 0;
  // Slots between an ALU result and a complex op, fetch or branch reading it.
  double alu_to_sync = 0;
};

// The longest dependent chain of `block`, in issue slots including the
// delays no independent work of the chain fills. `fragment_stage`: input
// loads are interpolations.
double LongestDependentChain(const ir::Module& module, const ir::Block& block,
                             const ChainDelays& delays, bool fragment_stage);

}  // namespace tierlint
