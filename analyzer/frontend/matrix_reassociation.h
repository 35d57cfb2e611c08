// Matrix products applied to a vector reassociated, as Mesa's GLSL compiler
// does: `(A * B) * v` becomes `A * (B * v)` and `v * (A * B)` becomes
// `(v * A) * B`.
//
// Vertex shaders chain transforms (`projection * view * model * position`).
// GLSL multiplies left to right, so glslang's SPIR-V computes each 4x4 matrix
// product in full, 64 multiply-adds each, before the one matrix-vector product
// (16) the shader needs. Mesa 22.3's compilers do not pay that: on the
// oracle's corpus (bench/reference-compilers/results/corpus_stats.csv),
// sascha-vulkan/shadowmapping/scene.vert, with two chains of three matrices,
// takes 91 ir3-a330 slots (52 cat3 multiply-adds, 37 cat2) where the products
// alone would be 256 multiply-adds; hdr/gbuffer.vert 44 slots (22 cat3).
// Those counts fit one matrix-vector product per matrix in the chain, the
// code GLSL IR's algebraic pass leaves when it rewrites a product of a matrix
// product and a vector (inferred from the counts: the oracle was not re-run
// for this). The rewrite is exact algebra, one rounding order for another,
// which GLSL's precision rules allow.
//
// Only a matrix product used once is rewritten: one that is also used
// elsewhere is computed anyway (GLSL IR grafts single-use expressions into
// their use before its algebraic pass sees them, and keeps a variable used
// twice as a variable).
#pragma once

#include <cstdint>
#include <vector>

#include <spirv-tools/libspirv.h>

namespace tierlint {

// Rewrites `words` (an optimized module, its functions in SSA form) and
// returns the number of matrix products it took out; the products whose only
// use was rewritten are removed, with their names and decorations, and the
// post-rewrite passes (PostReassociationPassFlags) run. A new intermediate
// vector keeps RelaxedPrecision when the matrix product it replaces had it.
// Leaves `words` as it was when nothing is rewritten.
int ReassociateMatrixVectorProducts(std::vector<uint32_t>* words, spv_target_env env);

}  // namespace tierlint
