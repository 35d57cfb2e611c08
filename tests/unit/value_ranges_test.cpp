// Value ranges on tiny shaders whose intervals can be worked out by hand. Each
// shader writes the expression under test to `o`; the tests read the range of
// the stored value, component by component.
#include <cmath>
#include <limits>

#include "test_util.h"

namespace tierlint {
namespace {

using testing::AnalyzeOk;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A GLSL ES 3.10 fragment shader with a UNORM texture value `t` in [0, 1].
std::string Frag(const std::string& declarations, const std::string& body,
                 const std::string& precision = "highp") {
  return "#version 310 es\nprecision " + precision +
         " float;\nlayout(location=0) in vec4 v;\nuniform sampler2D s;\n" + declarations +
         "\nlayout(location=0) out vec4 o;\nvoid main() {\n  float t = texture(s, v.xy).x;\n" +
         body + "\n}\n";
}

// The range of the value last stored to the output `o`.
const ValueRange* Stored(ShaderAnalysis& analysis, const ValueRanges& ranges) {
  const ir::Module& m = analysis.module();
  const ValueRange* found = nullptr;
  for (const ir::Block& b : analysis.entry().blocks)
    for (const ir::Instruction& i : b.instructions)
      if (i.opcode == spv::OpStore && i.operands.size() >= 2) {
        auto name = m.names.find(i.operands[0]);
        if (name != m.names.end() && name->second == "o") found = ranges.Find(i.operands[1]);
      }
  return found;
}

Interval StoredComponent(ShaderAnalysis& analysis, uint32_t component = 0, bool fp16 = false) {
  const ValueRange* r =
      Stored(analysis, fp16 ? analysis.value_ranges_fp16() : analysis.value_ranges());
  EXPECT_NE(r, nullptr);
  if (!r || component >= r->components.size()) return Interval::Empty();
  return r->components[component];
}

#define EXPECT_INTERVAL(actual, lo_, hi_)  \
  do {                                     \
    const Interval got = (actual);         \
    EXPECT_DOUBLE_EQ(got.lo, lo_) << "lo"; \
    EXPECT_DOUBLE_EQ(got.hi, hi_) << "hi"; \
  } while (0)

TEST(Ranges, IntervalArithmetic) {
  EXPECT_INTERVAL(Mul({-2, 3}, {4, 5}), -10, 15);
  EXPECT_INTERVAL(Square({-2, 3}), 0, 9);
  EXPECT_INTERVAL(Div({1, 1}, {2, 4}), 0.25, 0.5);
  EXPECT_INTERVAL(Div({1, 2}, {0, 4}), 0.25, kInf);  // a divisor reaching 0 is unbounded
  EXPECT_INTERVAL(Div({1, 2}, {-1, 4}), -kInf, kInf);
  EXPECT_INTERVAL(Mul({0, 0}, {-kInf, kInf}), 0, 0);  // 0 * inf counts as 0
  EXPECT_INTERVAL(AsFp16({1e-5, 1e5}), 0, kInf);
  EXPECT_INTERVAL(AsFp16({1e-4, 100}), 1e-4, 100);
  EXPECT_TRUE(Add(Interval::Empty(), {0, 1}).empty());
}

TEST(Ranges, BoundsKnowWhetherTheyAreEvidence) {
  const Interval unknown = Interval::Everything();
  EXPECT_FALSE(unknown.LoKnown());
  EXPECT_FALSE(unknown.HiKnown());
  // x * x >= 0 of an unknown x: the 0 is no evidence; of x in [-2, 3] it is.
  EXPECT_FALSE(Square(unknown).LoKnown());
  EXPECT_TRUE(Square({-2, 3}).LoKnown());
  EXPECT_TRUE(Square({-2, 3}).HiKnown());
  // A known bound combined with an unknown one is unknown; a known 0 factor is
  // a known 0 product.
  EXPECT_FALSE(Add({0, 1}, Square(unknown)).LoKnown());
  EXPECT_FALSE(Mul(Square(unknown), {2, 2}).LoKnown());
  EXPECT_TRUE(Mul({0, 0}, unknown).LoKnown());
  // 1 / x for x in [1, +inf): its 0 comes from the unknown upper bound.
  EXPECT_FALSE(Reciprocal({1, kInf}).LoKnown());
  // A hull or intersection keeps the winning bound's knowledge.
  EXPECT_TRUE(Intersect(Square(unknown), {1e-5, 1}).LoKnown());
  EXPECT_FALSE(Hull(Square(unknown), {1, 2}).LoKnown());
}

TEST(Ranges, ConstantsAreExact) {
  auto input = AnalyzeOk(Frag("", "o = vec4(0.25, -3.0, 1e-5, 7.0);"));
  ShaderAnalysis& a = *input.analysis;
  EXPECT_INTERVAL(StoredComponent(a, 0), 0.25, 0.25);
  EXPECT_INTERVAL(StoredComponent(a, 1), -3, -3);
  EXPECT_INTERVAL(StoredComponent(a, 2), static_cast<double>(1e-5f), static_cast<double>(1e-5f));
  // As FP16, the subnormal constant may be flushed to 0.
  EXPECT_INTERVAL(StoredComponent(a, 2, /*fp16=*/true), 0, static_cast<double>(1e-5f));
}

TEST(Ranges, TextureSamplesAreUnormUnlessSwitchedOff) {
  auto input = AnalyzeOk(Frag("", "o = vec4(t * 2.0 + 0.5);"));
  ShaderAnalysis& a = *input.analysis;
  EXPECT_INTERVAL(StoredComponent(a), 0.5, 2.5);
  ValueRangesOptions float_textures;
  float_textures.assume_unorm_textures = false;
  const ValueRanges ranges(a.module(), a.entry(), float_textures, &a.spirv());
  const ValueRange* stored = Stored(a, ranges);
  ASSERT_NE(stored, nullptr);
  EXPECT_TRUE(stored->components[0].unknown());
}

TEST(Ranges, VaryingsAndUniformsAreUnknown) {
  auto input = AnalyzeOk(Frag("uniform float u;", "o = vec4(v.x + u);"));
  EXPECT_TRUE(StoredComponent(*input.analysis).unknown());
}

TEST(Ranges, PerComponentVectors) {
  auto input = AnalyzeOk(Frag("", "vec3 c = vec3(t, t * 2.0, -t) + 1.0;\no = vec4(c, 0.0);"));
  ShaderAnalysis& a = *input.analysis;
  EXPECT_INTERVAL(StoredComponent(a, 0), 1, 2);
  EXPECT_INTERVAL(StoredComponent(a, 1), 1, 3);
  EXPECT_INTERVAL(StoredComponent(a, 2), 0, 1);
}

TEST(Ranges, NormalizeIsWithinMinusOneOne) {
  auto input = AnalyzeOk(Frag("", "o = vec4(normalize(v.xyz), 0.0);"));
  for (uint32_t c = 0; c < 3; ++c) EXPECT_INTERVAL(StoredComponent(*input.analysis, c), -1, 1);
}

TEST(Ranges, NormalizeKeepsKnownSigns) {
  auto input = AnalyzeOk(Frag("", "o = vec4(normalize(vec3(t, -t, v.z)), 0.0);"));
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 0), 0, 1);
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 1), -1, 0);
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 2), -1, 1);
}

TEST(Ranges, DotOfNormalizedVectors) {
  // Per component the dot of two [-1, 1]^3 vectors is [-3, 3]; |N.H| <= |N||H| = 1.
  auto input = AnalyzeOk(Frag("layout(location=1) in vec3 n;",
                              "float d = dot(normalize(n), normalize(v.xyz));\n"
                              "o = vec4(d, max(d, 0.0), 0.0, 0.0);"));
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 0), -1, 1);
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 1), 0, 1);
}

TEST(Ranges, HandWrittenSafeNormalizeIsAUnitVector) {
  // x * inversesqrt(max(dot(x, x), eps)) has length <= 1 for any eps >= 0.
  auto input = AnalyzeOk(Frag("layout(location=1) in vec3 n;",
                              "vec3 x = n + v.xyz;\n"
                              "vec3 h = x * inversesqrt(max(dot(x, x), 1e-4));\n"
                              "o = vec4(dot(normalize(n), h), h);"));
  for (uint32_t c = 0; c < 4; ++c) EXPECT_INTERVAL(StoredComponent(*input.analysis, c), -1, 1);
}

TEST(Ranges, CrossOfUnitVectorsAndItsSquaredLength) {
  auto input = AnalyzeOk(Frag("layout(location=1) in vec3 n;",
                              "vec3 c = cross(normalize(n), normalize(v.xyz));\n"
                              "o = vec4(c.x, dot(c, c), length(c), 0.0);"));
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 0), -1, 1);
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 1), 0, 1);
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 2), 0, 1);
}

TEST(Ranges, ClampMinMaxAndSaturate) {
  auto input = AnalyzeOk(Frag("",
                              "o = vec4(clamp(v.x, -2.0, 3.0), min(max(v.y, 0.0), 1.0),\n"
                              "         max(t, 0.25), min(t - 0.5, 0.0));"));
  ShaderAnalysis& a = *input.analysis;
  EXPECT_INTERVAL(StoredComponent(a, 0), -2, 3);
  EXPECT_INTERVAL(StoredComponent(a, 1), 0, 1);
  EXPECT_INTERVAL(StoredComponent(a, 2), 0.25, 1);
  EXPECT_INTERVAL(StoredComponent(a, 3), -0.5, 0);
}

TEST(Ranges, StepSmoothstepFractSinCos) {
  auto input = AnalyzeOk(Frag("",
                              "o = vec4(step(0.5, v.x), smoothstep(0.0, 2.0, v.y),\n"
                              "         fract(v.z), sin(v.w) + cos(v.x));"));
  ShaderAnalysis& a = *input.analysis;
  EXPECT_INTERVAL(StoredComponent(a, 0), 0, 1);
  EXPECT_INTERVAL(StoredComponent(a, 1), 0, 1);
  EXPECT_INTERVAL(StoredComponent(a, 2), 0, 1);
  EXPECT_INTERVAL(StoredComponent(a, 3), -2, 2);
}

TEST(Ranges, AbsSqrtInverseSqrtExpLogPow) {
  auto input = AnalyzeOk(Frag("",
                              "o = vec4(abs(t - 0.5) + sqrt(t), inversesqrt(t + 1.0),\n"
                              "         exp2(t) + log2(t + 1.0), pow(t + 1.0, 3.0));"));
  ShaderAnalysis& a = *input.analysis;
  EXPECT_INTERVAL(StoredComponent(a, 0), 0, 1.5);
  EXPECT_INTERVAL(StoredComponent(a, 1), 1 / std::sqrt(2.0), 1);
  EXPECT_INTERVAL(StoredComponent(a, 2), 1, 3);
  EXPECT_INTERVAL(StoredComponent(a, 3), 1, 8);
}

TEST(Ranges, SquaresOfOneValueAreNonNegative) {
  auto input =
      AnalyzeOk(Frag("", "float d = t - 0.5;\no = vec4(d * d, d * (t - 0.25), 0.0, 0.0);"));
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 0), 0, 0.25);
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 1), -0.375, 0.375);
}

TEST(Ranges, DivisionByIntervalsThatReachZero) {
  auto input = AnalyzeOk(Frag("", "o = vec4(1.0 / (t + 1.0), 1.0 / t, 1.0 / (t - 0.5), t / 4.0);"));
  ShaderAnalysis& a = *input.analysis;
  EXPECT_INTERVAL(StoredComponent(a, 0), 0.5, 1);
  EXPECT_INTERVAL(StoredComponent(a, 1), 1, kInf);
  EXPECT_TRUE(StoredComponent(a, 2).unknown());
  EXPECT_INTERVAL(StoredComponent(a, 3), 0, 0.25);
}

TEST(Ranges, MixWithAWeightInZeroOneIsTheHull) {
  auto input = AnalyzeOk(Frag("", "o = vec4(mix(2.0, 4.0 + t, t), t * 2.0 - 1.0, 0.0, 0.0);"));
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 0), 2, 5);
  EXPECT_INTERVAL(StoredComponent(*input.analysis, 1), -1, 1);
}

TEST(Ranges, LoopPhiWideningTerminates) {
  // s = 2s + 1 grows without bound: widened to the FP16 limit, then infinity.
  auto input = AnalyzeOk(Frag("uniform int n;",
                              "float s = 0.0;\n"
                              "for (int i = 0; i < n; ++i) s = s * 2.0 + 1.0;\n"
                              "o = vec4(s);"));
  const ValueRanges& r = input.analysis->value_ranges();
  EXPECT_TRUE(r.converged());
  EXPECT_LT(r.passes(), 20u);
  EXPECT_INTERVAL(StoredComponent(*input.analysis), 0, kInf);
}

TEST(Ranges, DecayingLoopValueStaysBounded) {
  // s = s / 2 from [0, 1]: the widening threshold at 0 keeps it in [0, 1].
  auto input = AnalyzeOk(Frag("uniform int n;",
                              "float s = t;\n"
                              "for (int i = 0; i < n; ++i) s = s * 0.5;\n"
                              "o = vec4(s);"));
  EXPECT_TRUE(input.analysis->value_ranges().converged());
  EXPECT_INTERVAL(StoredComponent(*input.analysis), 0, 1);
}

TEST(Ranges, UserRangesApplyToLoadsOfTheVariable) {
  auto input = AnalyzeOk(Frag("uniform float uRoughness; uniform vec3 uColor;",
                              "o = vec4(uRoughness * 2.0, uColor);"));
  ShaderAnalysis& a = *input.analysis;
  EXPECT_TRUE(StoredComponent(a, 0).unknown());
  a.set_user_ranges({{"uRoughness", {0.03, 1.0}}, {"uColor", {0.0, 1.0}}});
  EXPECT_INTERVAL(StoredComponent(a, 0), 0.06, 2);
  EXPECT_INTERVAL(StoredComponent(a, 2), 0, 1);  // a component of the vector
}

TEST(Ranges, RangeCommentsInTheSource) {
  auto input =
      AnalyzeOk(Frag("uniform float uRoughness;  // tierlint: range(uRoughness, 0.03, 1.0)",
                     "o = vec4(uRoughness);"));
  EXPECT_INTERVAL(StoredComponent(*input.analysis), 0.03, 1);
}

TEST(Ranges, UserRangesForUniformBlockMembers) {
  auto input = AnalyzeOk(Frag("layout(std140) uniform Params { float uMetal; vec4 uTint; };",
                              "o = vec4(uMetal, uTint.y, 0.0, 0.0);"));
  ShaderAnalysis& a = *input.analysis;
  a.set_user_ranges({{"uMetal", {0.0, 1.0}}, {"uTint", {-2.0, 2.0}}});
  EXPECT_INTERVAL(StoredComponent(a, 0), 0, 1);
  EXPECT_INTERVAL(StoredComponent(a, 1), -2, 2);
}

TEST(Ranges, ParseRangeComments) {
  const UserRanges r = ParseRangeComments(
      "uniform float a; // tierlint: range(a, 0.5, 2) range(b.c, -1e-3, 1e3)\n"
      "/* tierlint: range(d, 0, 1) */\n"
      "// tierlint: range(bad, 2.0, 1.0)\n"
      "// tierlint: range(junk, x, 1.0)\n"
      "tierlint: range(code, 0, 1)\n");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.at("a"), std::make_pair(0.5, 2.0));
  EXPECT_EQ(r.at("b.c"), std::make_pair(-1e-3, 1e3));
  EXPECT_EQ(r.at("d"), std::make_pair(0.0, 1.0));
}

TEST(Ranges, Fp16FlushesSmallConstantsInGuards) {
  // max(t, 1e-5) is [1e-5, 1] exactly, but [0, 1] at FP16: the guard is gone.
  auto input = AnalyzeOk(Frag("", "o = vec4(max(t, 1e-5), max(t, 1e-4), 0.0, 0.0);", "mediump"));
  ShaderAnalysis& a = *input.analysis;
  EXPECT_INTERVAL(StoredComponent(a, 0), static_cast<double>(1e-5f), 1);
  EXPECT_INTERVAL(StoredComponent(a, 0, /*fp16=*/true), 0, 1);
  EXPECT_INTERVAL(StoredComponent(a, 1, /*fp16=*/true), static_cast<double>(1e-4f), 1);
}

}  // namespace
}  // namespace tierlint
