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
// Only a matrix product used once in the source is rewritten: one that is
// also used elsewhere is computed anyway. GLSL IR grafts an expression used
// once into its use before its algebraic pass sees it, and keeps a variable
// used twice as a variable: raylib's lighting_instancing.vs stores
// `mvp * instanceTransform` in a variable and multiplies it by the same vector
// twice, and ir3 issues the whole product (64 cat3, 34 cat2). So the rewrite
// runs before CSE would merge the two uses into one.
#pragma once

#include <cstdint>
#include <vector>

namespace tierlint {

// Rewrites `words` (a module whose functions are SSA values, before common
// subexpressions are merged: SsaPassFlags() in frontend/optimizer_passes.h)
// in place and returns the number of matrix products it took out; the
// products whose only use was rewritten are removed, with their names and
// decorations. A new intermediate vector keeps RelaxedPrecision when the
// matrix product it replaces had it. The inner products it adds can repeat a
// product the shader computes beside them (`model * position` for a varying):
// the CSE that follows shares them, as the compiler's does.
int ReassociateMatrixVectorProducts(std::vector<uint32_t>* words);

}  // namespace tierlint
