// The spirv-opt passes tierlint runs on glslang's SPIR-V before it measures
// it: what a driver's compiler does to any shader (inlining, SSA, constant
// propagation, dead code, CSE), so that the counts are of the code a GPU
// runs, not of glslang's literal translation.
//
// The list is spirv-opt's performance list (-O) less the repeats that change
// no count. Chosen on evidence (issue #18): each of -O's 44 passes was taken
// out in turn, keeping the removal when the profile of every input stayed
// byte-identical — 415 variants: 65 Vulkan GLSL shaders of other projects,
// the 253 calibration shaders, raylib's 73, the bundled shaders. 14 repeats
// went (4 of the 8 aggressive DCEs, 3 of 4 dead-branch eliminations, 2 of 3
// local single-block/single-store eliminations, a scalar replacement, a
// merge-blocks, a simplification); every kind of pass stays at least once.
//
// Added since (issue #16): specialization constants frozen at their defaults
// first, and a dead-branch elimination right after the first --ccp, so a
// switch or an if on a spec constant keeps only the code its value selects
// before unrolling and if-conversion see the rest (the 4 models' calibrate
// rows on the Vulkan corpus: ir3-a330 fragment rho 0.941 -> 0.977).
#pragma once

#include <string>
#include <vector>

namespace tierlint {

// The passes, as spirv-opt flags (spvtools::Optimizer::RegisterPassesFromFlags),
// in two runs: SsaPassFlags() makes one function of SSA values with its
// constants folded, CostPassFlags() does the rest (unrolling, common
// subexpressions, vector DCE, if-conversion). Between the two the front end
// reassociates matrix products (frontend/matrix_reassociation.h): there, as in
// the GLSL IR Mesa rewrites, a product used once in the source is used once,
// before CSE merges equal expressions into one value used many times.
const std::vector<std::string>& SsaPassFlags();
const std::vector<std::string>& CostPassFlags();

// The passes that follow the unrolling of constant-trip loops
// (frontend/loop_unrolling.h) on a module SsaPassFlags() and CostPassFlags() already optimized:
// what the copies of a loop body expose (constants, common subexpressions,
// dead code, selects, blocks to merge). Chosen the same way, taking passes out
// of the two lists in turn while the 415 variants' profiles stayed
// byte-identical: the inlining, SSA and access-chain passes before the first
// --ccp, the single-block/store eliminations, dead-insert and dead-branch
// elimination, array copy propagation and load-size reduction changed nothing
// on an optimized module (18 of 30 passes).
const std::vector<std::string>& PostUnrollPassFlags();

}  // namespace tierlint
