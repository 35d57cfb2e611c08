// Dependent chains (analyses/dependent_chains.h) on tiny shaders worked out
// by hand, and what they add to ir3's instruction slots (cost/instructions.h).
#include "analyses/dependent_chains.h"

#include "cost/cost_engine.h"
#include "models/gpu_model.h"
#include "test_util.h"

namespace tierlint {
namespace {

using testing::AnalyzeOk;
using testing::InstructionsPerThread;

double EntryChain(const std::string& source, const ChainDelays& delays) {
  auto input = AnalyzeOk(source);
  const ShaderAnalysis& a = *input.analysis;
  return LongestDependentChain(a.module(), a.entry().blocks[0], delays, true);
}

// bary.f (1 slot, done at 1), v * 2.0 waits 3 slots (issues at 4, done 5),
// its product with v waits 3 more (issues at 8, done 9); the output write
// waits for nothing (ir3: outputs need no delay).
TEST(DependentChains, ScalarChainIsItsSlotsPlusTheDelays) {
  const std::string shader =
      "#version 310 es\nprecision highp float;\nlayout(location=0) in float v;\n"
      "layout(location=0) out float o;\nvoid main() { o = (v * 2.0) * v; }\n";
  EXPECT_EQ(EntryChain(shader, {3, 6}), 9);
  EXPECT_EQ(EntryChain(shader, {0, 0}), 3);  // an interlocked pipe: the issues alone
}

// A fetch reports through a sync flag: its coordinate waits the ALU-to-sync
// delay, its result none. bary.f x, y (2 slots), the sample after 6 - 1
// (the y lane filled one), then one multiply: 2 + 5 + 1 + 4.
TEST(DependentChains, FetchWaitsForItsCoordinateNotItsConsumer) {
  const std::string shader =
      "#version 310 es\nprecision highp float;\nuniform sampler2D t;\n"
      "layout(location=0) in vec2 uv;\nlayout(location=0) out vec4 o;\n"
      "void main() { o = texture(t, uv) * 2.0; }\n";
  EXPECT_EQ(EntryChain(shader, {3, 6}), 12);
}

// Eight multiplies as one dependent chain, and twelve independent ops:
// ir3 (no interlocks) issues the shorter chain in more slots.
TEST(DependentChains, ADependentChainCostsIr3MoreThanIndependentWork) {
  const std::string head =
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\n"
      "layout(location=0) out vec4 o;\nvoid main() {\n";
  const std::string chain = head + "  float x = v.x;\n" +
                            "  x = x * x * x * x * x * x * x * x * x;\n" + "  o = vec4(x);\n}\n";
  const std::string independent =
      head + "  float a = v.x * v.y, b = v.z * v.w, c = v.x * v.z, d = v.y * v.w;\n" +
      "  float e = v.x * v.w, f = v.y * v.z, g = v.x * v.x, h = v.y * v.y;\n" +
      "  o = vec4(a, b, c, d) + vec4(e, f, g, h);\n}\n";
  EXPECT_GT(InstructionsPerThread(chain, "adreno-3x0"),
            InstructionsPerThread(independent, "adreno-3x0"));
  EXPECT_GT(InstructionsPerThread(chain, "adreno-3x0"),
            8 * 4);  // eight multiplies, 3 delay slots each
}

// An output written and read back in the block is a register to the
// compiler: the second multiply waits for the first (bary.f 1, v * 2.0 done
// at 5, o * 3.0 issues at 8, done 9), not for nothing.
TEST(DependentChains, StoredOutputReadBackWaitsForItsValue) {
  const std::string shader =
      "#version 310 es\nprecision highp float;\nlayout(location=0) in float v;\n"
      "layout(location=0) out float o;\nlayout(location=1) out float p;\n"
      "void main() { o = v * 2.0; p = o * 3.0; }\n";
  EXPECT_EQ(EntryChain(shader, {3, 6}), 9);
}

// sascha-vulkan ssao/fullscreen.vert: ir3-a330 issues it in 18 slots (7 of
// them nops: oracle corpus_stats.csv); its work is 7 scalar ops, and the
// chain through the stored outUV read back (shift, and, convert, multiply-add
// with the delays between) is what the compiler's count is.
TEST(DependentChains, FullscreenTriangleVertexShaderIsItsChainOnIr3) {
  const std::string shader =
      "#version 450\nlayout(location = 0) out vec2 outUV;\n"
      "out gl_PerVertex { vec4 gl_Position; };\nvoid main() {\n"
      "  outUV = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);\n"
      "  gl_Position = vec4(outUV * 2.0f - 1.0f, 0.0f, 1.0f);\n}\n";
  EXPECT_NEAR(InstructionsPerThread(shader, "adreno-3x0", Stage::kVertex), 18, 0.5);
}

// A built-in that expands into dependent steps is that many links of the
// chain, not one: ir3 has no dot instruction, dot(n, n) of a vec3 is mul,
// mad, mad, each waiting for the one before. bary.f n (3 slots, done 3), the
// mul after 3 - 2 (the y, z lanes filled two), then 1 + 3 + 1 + 3 + 1: 13.
TEST(DependentChains, DotIsItsMultiplyAddStepsInTheChain) {
  const std::string shader =
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec3 n;\n"
      "layout(location=0) out vec4 o;\nvoid main() { o = vec4(dot(n, n)); }\n";
  EXPECT_EQ(EntryChain(shader, {3, 6}), 13);
  EXPECT_EQ(EntryChain(shader, {0, 0}), 6);  // bary.f x3, mul, mad, mad
}

// normalize = the dot's 3 steps (done 13, as above), the rsq after the
// ALU-to-sync delay (6 slots, issues at 19, done 20), then the multiply of
// the 3 components, which waits for the sync flag only: done 23.
TEST(DependentChains, NormalizeIsDotThenRsqThenMultiply) {
  const std::string shader =
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec3 n;\n"
      "layout(location=0) out vec4 o;\nvoid main() { o = vec4(normalize(n), 1.0); }\n";
  EXPECT_EQ(EntryChain(shader, {3, 6}), 23);
}

// smoothstep with constant edges (raylib text/sdf.fs): the rcp is of the
// edges, folded or off the path; the value goes through sub, mul (sat), mad
// (3 - 2t), mul, with t * t beside the mad. bary.f (done 1), the sub at 4,
// then 1 + 3 + 1 + 3 + 1 + 3 + 1: done 17.
TEST(DependentChains, SmoothstepIsFourStepsAndNotItsEdgesReciprocal) {
  const std::string shader =
      "#version 310 es\nprecision highp float;\nlayout(location=0) in float v;\n"
      "layout(location=0) out vec4 o;\n"
      "void main() { o = vec4(smoothstep(0.4375, 0.5625, v)); }\n";
  EXPECT_EQ(EntryChain(shader, {3, 6}), 17);
}

}  // namespace
}  // namespace tierlint
