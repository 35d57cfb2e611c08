// Constant-trip loops unrolled as the GPU vendors' compilers unroll them.
//
// Driver compilers (Mesa's NIR for lima, Midgard and ir3; Arm's, Qualcomm's and
// Imagination's offline compilers) fully unroll short loops with a constant
// trip count, then fold what unrolling made constant: the induction variable
// in `float(i)`, indices into uniform arrays, `i * k`. Counting the rolled SPIR-V
// body times its trip count charges every iteration for the counter, the
// compare, the branch and the index math the real code no longer has (over the
// calibration set, shaders with such loops were 1.35x high against Midgard and
// 1.18x against ir3). So the front end unrolls them with spirv-opt's loop
// unroller and folds again before any analysis counts an op.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <spirv-tools/libspirv.h>

namespace tierlint {

struct UnrollLimits {
  // Mesa's drivers unroll loops of up to 32 iterations (nir_shader_compiler_options
  // max_unroll_iterations on lima, panfrost and freedreno).
  uint64_t max_trip_count = 32;
  // And only while the unrolled body stays small: iterations x instructions.
  uint64_t max_unrolled_instructions = 4096;
};

// Unrolls the loops of `words` (an optimized module) whose trip count the loop
// analysis knows and whose unrolled size is within `limits`, and re-runs the
// performance passes. Records the count in an OpModuleProcessed
// "tierlint: unrolled N constant-trip loops". Leaves `words` as it was when
// nothing qualifies or the result would not be valid SPIR-V. Returns the number
// of loops unrolled.
int UnrollConstantTripLoops(std::vector<uint32_t>* words, spv_target_env env,
                            const UnrollLimits& limits = {});

// The count an unrolled module records (0 when none).
int UnrolledLoopCount(const std::vector<std::string>& processed);

}  // namespace tierlint
