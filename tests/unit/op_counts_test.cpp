// Op counting on tiny shaders whose counts can be worked out by hand.
#include "analyses/op_table.h"
#include "frontend/loop_unrolling.h"
#include "test_util.h"

namespace tierlint {
namespace {

using testing::AnalyzeOk;
using testing::ComplexCount;

// A GLSL ES 3.10 fragment shader around one expression of a varying.
std::string Frag(const std::string& declarations, const std::string& body) {
  return "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\n" + declarations +
         "\nlayout(location=0) out vec4 o;\nvoid main() {\n" + body + "\n}\n";
}

// A vector instruction does at most four components' work, so no row of the op
// table may give fewer vector instructions than its scalar work needs: lane
// usage and vec4-pipe cycles read both.
TEST(OpTable, NoRowDoesMoreThanFourLanesPerVectorInstruction) {
  std::vector<const OpCostEntry*> rows;
  for (uint32_t op = 0; op < 7000; ++op) rows.push_back(&LookupOp(static_cast<spv::Op>(op)));
  for (uint32_t op = 0; op < 82; ++op) rows.push_back(&LookupGlslStd450(op));
  for (const OpCostEntry* row : rows) {
    for (uint32_t n : {1u, 2u, 3u, 4u, 9u, 16u}) {
      const AluWork work = ExpandWork(*row, n);
      EXPECT_LE(work.simple, 4 * work.vector + 1e-9) << row->name << " on " << n << " components";
    }
  }
}

TEST(OpCounts, PowIsOneLogAndOneExp) {
  auto input = AnalyzeOk(Frag("", "o = vec4(pow(v.x, v.y));"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(ComplexCount(c, ComplexOp::kLog), 1);
  EXPECT_EQ(ComplexCount(c, ComplexOp::kExp), 1);
  EXPECT_EQ(c.alu.Sum().complex_total(), 2);
  EXPECT_EQ(c.alu.Sum().simple, 1);  // the y * log2(x) multiply
}

// Constant exponents and bases as Mesa's NIR algebraic rules fold them
// (op_table.h, ConstantPowFold); ir3 in shared/calibration keeps 2 cat4 per
// component for the others (raylib lighting.fs' pow(x, 16.0)).
TEST(OpCounts, PowOfOneIsTheBaseItself) {
  auto input = AnalyzeOk(Frag("", "o = vec4(pow(v.xyz, vec3(1.0)), 1.0);"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(c.alu.Sum().complex_total(), 0);
  EXPECT_EQ(c.alu.Sum().simple, 0);
}

TEST(OpCounts, PowOfTwoIsOneMultiplyPerComponent) {
  auto input = AnalyzeOk(Frag("", "o = vec4(pow(v.xyz, vec3(2.0)), 1.0);"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(c.alu.Sum().complex_total(), 0);
  EXPECT_EQ(c.alu.Sum().simple, 3);
  EXPECT_EQ(c.alu.Sum().vector, 1);
}

TEST(OpCounts, PowOfFourIsTwoMultipliesPerComponent) {
  auto input = AnalyzeOk(Frag("", "o = vec4(pow(v.x, 4.0));"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(c.alu.Sum().complex_total(), 0);
  EXPECT_EQ(c.alu.Sum().simple, 2);
}

TEST(OpCounts, PowOfBaseTwoIsOneExp2) {
  auto input = AnalyzeOk(Frag("", "o = vec4(pow(vec2(2.0), v.xy), 0.0, 1.0);"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(ComplexCount(c, ComplexOp::kExp), 2);
  EXPECT_EQ(ComplexCount(c, ComplexOp::kLog), 0);
  EXPECT_EQ(c.alu.Sum().simple, 0);
}

TEST(OpCounts, PowOfSixteenStaysLogMulExp) {
  auto input = AnalyzeOk(Frag("", "o = vec4(pow(v.x, 16.0));"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(ComplexCount(c, ComplexOp::kLog), 1);
  EXPECT_EQ(ComplexCount(c, ComplexOp::kExp), 1);
  EXPECT_EQ(c.alu.Sum().simple, 1);
}

TEST(OpCounts, GammaPowStaysLogMulExp) {
  auto input = AnalyzeOk(Frag("", "o = vec4(pow(v.xyz, vec3(2.2)), 1.0);"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(ComplexCount(c, ComplexOp::kLog), 3);
  EXPECT_EQ(ComplexCount(c, ComplexOp::kExp), 3);
  EXPECT_EQ(c.alu.Sum().simple, 3);
}

TEST(OpCounts, PowWithMixedConstantExponentIsNotFolded) {
  auto input = AnalyzeOk(Frag("", "o = vec4(pow(v.xy, vec2(2.0, 4.0)), 0.0, 1.0);"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(c.alu.Sum().complex_total(), 4);
}

TEST(OpCounts, NormalizeVec3IsOneRsq) {
  auto input = AnalyzeOk(Frag("", "o = vec4(normalize(v.xyz), 1.0);"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(ComplexCount(c, ComplexOp::kRsq), 1);
  EXPECT_EQ(c.alu.Sum().complex_total(), 1);
  EXPECT_EQ(c.alu.Sum().simple, 6);  // dot (3) + scale (3)
}

TEST(OpCounts, DivisionIsOneRcp) {
  auto input = AnalyzeOk(Frag("", "o = vec4(v.x / v.y);"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(ComplexCount(c, ComplexOp::kRcp), 1);
  EXPECT_EQ(c.alu.Sum().complex_total(), 1);
}

TEST(OpCounts, VectorBySplatDivisionSharesOneRcp) {
  auto input = AnalyzeOk(Frag("", "o = vec4(v.xyz / v.w, 1.0);"));
  EXPECT_EQ(ComplexCount(input.analysis->profile().longest, ComplexOp::kRcp), 1);
}

// Complex ops on vectors built from one scalar: after scalarization and CSE
// (lane_values.h) the compiler issues one per distinct lane value. Mesa 22.3.6's
// ir3 prints 2 cat4 for pow(vec3(x), vec3(y)) (bench/reference-compilers).
TEST(OpCounts, PowOfSplatsIsOneLogAndOneExp) {
  auto input = AnalyzeOk(Frag("", "o = vec4(pow(vec3(v.x), vec3(v.y)), 1.0);"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(ComplexCount(c, ComplexOp::kLog), 1);
  EXPECT_EQ(ComplexCount(c, ComplexOp::kExp), 1);
}

TEST(OpCounts, ComplexOpsCountOncePerDistinctLaneValue) {
  // vec4(s) * k has four equal lanes, so its sin is one; vec2(s, t) has two;
  // v.xyz three; (x, x, y, x) two.
  auto splat =
      AnalyzeOk(Frag("", "o = sin(vec4(v.x) * 1.5) + vec4(exp2(vec2(v.x, v.y)), 0.0, 0.0);"));
  EXPECT_EQ(ComplexCount(splat.analysis->profile().longest, ComplexOp::kSinCos), 1);
  EXPECT_EQ(ComplexCount(splat.analysis->profile().longest, ComplexOp::kExp), 2);
  auto distinct =
      AnalyzeOk(Frag("", "o = vec4(exp2(v.xyz), 1.0) + sin(vec4(v.x, v.x, v.y, v.x));"));
  EXPECT_EQ(ComplexCount(distinct.analysis->profile().longest, ComplexOp::kExp), 3);
  EXPECT_EQ(ComplexCount(distinct.analysis->profile().longest, ComplexOp::kSinCos), 2);
}

TEST(OpCounts, DivisionBySplatOfAComputedScalarSharesOneRcp) {
  auto input = AnalyzeOk(Frag("", "o = vec4(v.xyz / (vec3(v.w) + 2.0), 1.0);"));
  EXPECT_EQ(ComplexCount(input.analysis->profile().longest, ComplexOp::kRcp), 1);
}

// Inverse trigonometry as Mesa's lowering emits it (op_table.cpp cites the
// source); ir3 prints these counts over a one-MAD shader.
TEST(OpCounts, AtanIsAPolynomialAndOneRcp) {
  auto one = AnalyzeOk(Frag("", "o = vec4(atan(v.x));"));
  EXPECT_EQ(one.analysis->profile().longest.alu.Sum().simple, 20);
  EXPECT_EQ(ComplexCount(one.analysis->profile().longest, ComplexOp::kRcp), 1);
  auto two = AnalyzeOk(Frag("", "o = vec4(atan(v.x, v.y));"));
  EXPECT_EQ(two.analysis->profile().longest.alu.Sum().simple, 38);
  EXPECT_EQ(ComplexCount(two.analysis->profile().longest, ComplexOp::kRcp), 2);
  auto asin_of = AnalyzeOk(Frag("", "o = vec4(asin(v.x));"));
  EXPECT_EQ(asin_of.analysis->profile().longest.alu.Sum().simple, 8);
  EXPECT_EQ(ComplexCount(asin_of.analysis->profile().longest, ComplexOp::kSqrt), 1);
}

TEST(OpCounts, DivisionByConstantIsAMultiply) {
  auto input = AnalyzeOk(Frag("", "o = v / 3.0;"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(c.alu.Sum().complex_total(), 0);
  EXPECT_EQ(c.alu.Sum().simple, 4);
}

TEST(OpCounts, MultiplyFeedingOneAddIsOneMad) {
  auto input = AnalyzeOk(Frag("uniform vec4 a;", "o = v * a + v.wzyx;"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(c.alu.Sum().simple, 4);
  EXPECT_EQ(c.alu.Sum().vector, 1);
  EXPECT_EQ(c.alu.Sum().fused_simple, 4);
}

TEST(OpCounts, ExpSqrtSinCountTheirUnits) {
  auto input = AnalyzeOk(Frag("", "o = vec4(exp2(v.x), sqrt(v.y), sin(v.z), inversesqrt(v.w));"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(ComplexCount(c, ComplexOp::kExp), 1);
  EXPECT_EQ(ComplexCount(c, ComplexOp::kSqrt), 1);
  EXPECT_EQ(ComplexCount(c, ComplexOp::kSinCos), 1);
  EXPECT_EQ(ComplexCount(c, ComplexOp::kRsq), 1);
}

TEST(OpCounts, MatrixTimesVectorIsSixteenMads) {
  auto input = AnalyzeOk(Frag("uniform mat4 m;", "o = m * v;"));
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(c.alu.Sum().simple, 16);
  EXPECT_EQ(c.alu.Sum().vector, 4);
}

// Work on result components nothing reads is marked dead: a compiler that drops
// dead components (removes_dead_lanes) issues only the live ones.
TEST(OpCounts, DeadComponentsAreMarked) {
  auto input = AnalyzeOk(Frag("", "vec4 p = pow(v, v.yxwz);\no = vec4(p.xy, 0.0, 1.0);"));
  const AluWork sum = input.analysis->profile().longest.alu.Sum();
  EXPECT_EQ(ComplexCount(input.analysis->profile().longest, ComplexOp::kLog), 4);
  EXPECT_EQ(sum.dead_complex[static_cast<size_t>(ComplexOp::kLog)], 2);
  EXPECT_EQ(sum.dead_complex[static_cast<size_t>(ComplexOp::kExp)], 2);
  EXPECT_EQ(sum.dead_simple, 2);  // the y * log2(x) multiplies of .z and .w
}

// An instruction with one live component is a one-lane vector instruction
// (AluWork::single_lane_vector): a scalar op, and a vec4 op of which only .x is
// read. A dot product works on its vec3 operands, and a vec4 op read in two
// components is vector-wide.
TEST(OpCounts, OneLaneInstructionsAreMarked) {
  auto input = AnalyzeOk(Frag("uniform vec4 a;",
                              "float s = v.x * a.y;\nvec4 w = v * a;\nvec4 q = v + a;\n"
                              "o = vec4(s * dot(v.xyz, a.xyz), w.x, q.xy);"));
  const AluWork sum = input.analysis->profile().longest.alu.Sum();
  EXPECT_EQ(sum.vector, 5);              // s, dot, s * dot, w, q
  EXPECT_EQ(sum.single_lane_vector, 3);  // s, s * dot, w (read as w.x)
}

// Short constant-trip loops are unrolled and folded as driver compilers do: the
// loop costs what the same code written out by hand costs (no counter, compare,
// branch or int-to-float conversion per iteration).
TEST(OpCounts, ShortConstantTripLoopIsUnrolledAndFolded) {
  auto looped = AnalyzeOk(Frag("uniform sampler2D t;",
                               "vec4 s = vec4(0.0);\n"
                               "for (int i = 0; i < 4; ++i) s += texture(t, v.xy + float(i));\n"
                               "o = s;"));
  auto by_hand = AnalyzeOk(Frag("uniform sampler2D t;",
                                "o = texture(t, v.xy) + texture(t, v.xy + 1.0) +\n"
                                "    texture(t, v.xy + 2.0) + texture(t, v.xy + 3.0);"));
  const Profile& p = looped.analysis->profile();
  EXPECT_EQ(p.loops, 0u);
  EXPECT_EQ(UnrolledLoopCount(looped.analysis->module().processed), 1);
  EXPECT_EQ(p.longest.tex_total, 4);
  EXPECT_EQ(p.total.tex_total, 4);  // emitted code: the fetch is written four times now
  EXPECT_TRUE(p.longest_exact());
  EXPECT_EQ(p.longest.alu.Sum().simple, by_hand.analysis->profile().longest.alu.Sum().simple);
  EXPECT_EQ(p.longest.alu.Sum().vector, by_hand.analysis->profile().longest.alu.Sum().vector);
}

// Past the unroll limits (32 iterations) the loop stays, and its body counts
// once per iteration on the paths.
TEST(OpCounts, LongConstantTripLoopIsMultipliedOut) {
  auto input = AnalyzeOk(Frag("uniform sampler2D t;",
                              "vec4 s = vec4(0.0);\n"
                              "for (int i = 0; i < 64; ++i) s += texture(t, v.xy + float(i));\n"
                              "o = s;"));
  const Profile& p = input.analysis->profile();
  EXPECT_EQ(p.loops, 1u);
  EXPECT_EQ(UnrolledLoopCount(input.analysis->module().processed), 0);
  EXPECT_EQ(p.unknown_trip_loops, 0u);
  EXPECT_EQ(p.longest.tex_total, 64);
  EXPECT_EQ(p.shortest.tex_total, 64);  // a loop that surely runs cannot be skipped
  EXPECT_EQ(p.total.tex_total, 1);      // emitted code: the fetch is written once
  EXPECT_TRUE(p.longest_exact());
}

TEST(OpCounts, UnknownTripLoopIsFlagged) {
  auto input = AnalyzeOk(Frag("uniform int n; uniform sampler2D t;",
                              "vec4 s = vec4(0.0);\n"
                              "for (int i = 0; i < n; ++i) s += texture(t, v.xy);\n"
                              "o = s;"));
  const Profile& p = input.analysis->profile();
  EXPECT_EQ(p.unknown_trip_loops, 1u);
  EXPECT_FALSE(p.longest_exact());
  EXPECT_EQ(p.longest.tex_total, 1);
  EXPECT_EQ(p.shortest.tex_total, 0);
}

TEST(OpCounts, BranchesGiveShortAndLongPaths) {
  auto input = AnalyzeOk(Frag("uniform sampler2D t;",
                              "o = v;\n"
                              "if (v.x > 0.5) { o = texture(t, v.xy) * texture(t, v.zw); }"));
  const Profile& p = input.analysis->profile();
  EXPECT_EQ(p.longest.tex_total, 2);
  EXPECT_EQ(p.shortest.tex_total, 0);
  EXPECT_EQ(p.total.tex_total, 2);
}

TEST(Textures, DependentAndDirectReads) {
  auto input = AnalyzeOk(Frag("uniform sampler2D t;",
                              "vec4 a = texture(t, v.xy);\n"
                              "vec4 b = texture(t, a.xy);\n"
                              "vec4 c = texture(t, v.zw);\n"
                              "o = a + b + c;"));
  const auto& fetches = input.analysis->op_counts().fetches();
  ASSERT_EQ(fetches.size(), 3u);
  EXPECT_FALSE(fetches[0].dependent);  // an unmodified varying
  EXPECT_TRUE(fetches[1].dependent);   // coordinates from a fetch
  EXPECT_TRUE(fetches[2].dependent);   // .zw swizzle: PowerVR treats it as dependent
}

TEST(Textures, TheVaryingRebuiltOrTexelFetchesAreNoDependentReads) {
  // raylib's normalmap.fs: texture2D(t, vec2(uv.x, uv.y)) reads the varying itself.
  auto es100 = AnalyzeOk(
      "#version 100\nprecision mediump float;\nvarying vec2 uv;\nuniform sampler2D t;\n"
      "void main() { gl_FragColor = texture2D(t, vec2(uv.x, uv.y)) + texture2D(t, vec2(uv.y, "
      "uv.x)); }\n");
  const auto& fetches = es100.analysis->op_counts().fetches();
  ASSERT_EQ(fetches.size(), 2u);
  EXPECT_FALSE(fetches[0].dependent);
  EXPECT_TRUE(fetches[1].dependent);  // reordered: PowerVR cannot pre-fetch it
  // texelFetch addresses a texel: nothing to pre-fetch from a varying.
  auto fetch = AnalyzeOk(Frag("uniform sampler2D t;", "o = texelFetch(t, ivec2(v.xy * 8.0), 0);"));
  ASSERT_EQ(fetch.analysis->op_counts().fetches().size(), 1u);
  EXPECT_FALSE(fetch.analysis->op_counts().fetches()[0].dependent);
}

TEST(Textures, LodModes) {
  auto input = AnalyzeOk(Frag("uniform samplerCube c; uniform float lod;",
                              "o = textureLod(c, v.xyz, 2.0) + textureLod(c, v.xyz, lod)"
                              " + textureLod(c, v.xyz, v.w) + texture(c, v.xyz);"));
  const auto& f = input.analysis->op_counts().fetches();
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].lod, LodMode::kConstantLod);
  EXPECT_EQ(f[1].lod, LodMode::kUniformLod);
  EXPECT_EQ(f[2].lod, LodMode::kNonConstantLod);
  EXPECT_EQ(f[3].lod, LodMode::kImplicit);
  EXPECT_TRUE(f[0].cube_lod && f[1].cube_lod && f[2].cube_lod);
  EXPECT_FALSE(f[3].cube_lod);
  EXPECT_EQ(input.analysis->profile().longest.tex_cube_lod, 3);
  EXPECT_EQ(input.analysis->profile().longest.tex_nonconstant_lod, 1);
}

TEST(Textures, ChannelsUsed) {
  auto input = AnalyzeOk(Frag("uniform sampler2D t;", "o = vec4(texture(t, v.xy).x);"));
  ASSERT_EQ(input.analysis->op_counts().fetches().size(), 1u);
  EXPECT_EQ(input.analysis->op_counts().fetches()[0].channels_used, 1u);
}

TEST(Precision, MediumpIsFp16AndHighpIsFp32) {
  auto input = AnalyzeOk(
      "#version 310 es\nprecision mediump float;\nlayout(location=0) in vec4 v;\n"
      "layout(location=1) in highp vec4 w;\nlayout(location=0) out vec4 o;\n"
      "void main() { highp vec4 h = w * w.yzwx; o = v * v.yzwx + vec4(h.x); }\n");
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_GT(c.alu[Precision::kFp16].simple, 0);
  EXPECT_GT(c.alu[Precision::kFp32].simple, 0);
}

TEST(Lines, OperationsAreAttributedToTheirSourceLines) {
  auto input = AnalyzeOk(
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\n"
      "layout(location=0) out vec4 o;\nuniform sampler2D t;\n"
      "void main() {\n"
      "  float a = pow(v.x, v.y);\n"    // line 7
      "  vec4 b = texture(t, v.zw);\n"  // line 8
      "  o = b * a;\n"                  // line 9
      "}\n");
  const auto& lines = input.analysis->op_counts().lines();
  auto at = [&](uint32_t line) {
    for (const auto& [key, counts] : lines)
      if (key.line == line) return counts;
    return LineCounts{};
  };
  EXPECT_EQ(at(7).alu.Sum().complex_total(), 2);
  EXPECT_EQ(at(8).tex, 1);
  EXPECT_EQ(at(9).alu.Sum().simple, 4);
  // The per-line counts add up to the emitted-code totals.
  double simple = 0, tex = 0;
  for (const auto& [key, counts] : lines) {
    simple += counts.alu.Sum().simple;
    tex += counts.tex;
  }
  EXPECT_EQ(simple, input.analysis->profile().total.alu.Sum().simple);
  EXPECT_EQ(tex, input.analysis->profile().total.tex_total);
}

// raylib's audio/fft.fs: spirv-opt flattens `if (y < amplitude) color = BLACK;`
// into a select it emits without an OpLine. Its four components count on the
// if's line (the code of its condition precedes it), and no work is on line 0.
TEST(Lines, OpsWithoutAnOpLineCountOnTheNearestLine) {
  auto input = AnalyzeOk(
      "#version 100\nprecision mediump float;\nvarying vec2 uv;\nuniform sampler2D t;\n"
      "const vec4 BLACK = vec4(0.0, 0.0, 0.0, 1.0);\n"
      "void main() {\n"                              // line 6
      "  vec4 color = vec4(1.0);\n"                  // line 7
      "  if (uv.x < 0.5) {\n"                        // line 8
      "    float amplitude = texture2D(t, uv).r;\n"  // line 9
      "    if (uv.y < amplitude) color = BLACK;\n"   // line 10
      "  }\n"
      "  gl_FragColor = color;\n"  // line 12
      "}\n");
  const auto& lines = input.analysis->op_counts().lines();
  double simple = 0, tex = 0;
  for (const auto& [key, counts] : lines) {
    EXPECT_NE(key.line, 0u) << counts.alu.Sum().simple << " simple ops on line 0";
    EXPECT_FALSE(key.file.empty());
    simple += counts.alu.Sum().simple;
    tex += counts.tex;
  }
  auto at = [&](uint32_t line) {
    for (const auto& [key, counts] : lines)
      if (key.line == line) return counts;
    return LineCounts{};
  };
  // The comparison (1) and the vec4 select of BLACK (4) are line 10's.
  EXPECT_EQ(at(10).alu.Sum().simple, 5);
  EXPECT_EQ(at(9).tex, 1);
  EXPECT_EQ(simple, input.analysis->profile().total.alu.Sum().simple);
  EXPECT_EQ(tex, input.analysis->profile().total.tex_total);
}

// sascha-vulkan's hdr/gbuffer.vert switches on `layout(constant_id = 0) const
// int type = 0`: a pipeline that gives no value runs the default's case only
// (the oracle's ESSL, from spirv-cross, has the default as a constant: Mesa
// 22.3's ir3 issues 44 slots, one case's code). Counted with both cases, the
// shader came out 96 slots on ir3-a330, with the default's alone 58.
TEST(OpCounts, SpecializationConstantSelectsAtItsDefault) {
  auto input = AnalyzeOk(
      "#version 450\nlayout(constant_id = 0) const int type = 0;\n"
      "layout(location = 0) in vec4 v;\nlayout(location = 0) out vec4 o;\n"
      "void main() {\n  switch (type) {\n    case 0: o = v * 2.0; break;\n"
      "    default: o = sin(v) * v + v; break;\n  }\n}\n");
  const PathCounts& total = input.analysis->profile().total;
  EXPECT_EQ(total.alu.Sum().simple, 4);
  EXPECT_EQ(total.alu.Sum().complex_total(), 0);
}

// A switch on a specialization constant, as vulkan-samples' hdr/gbuffer.frag
// picks its material: the pipeline is compiled with the constant's value
// known, so only its case remains (Mesa 22.3.6 ir3-a330 on gbuffer.frag, the
// Vulkan GLSL through spirv-cross to ESSL: cat5 = 1 of the 3 cube fetches,
// 62 slots where the three cases counted 206). Default 0: the first case's
// one fetch; the other cases' fetches and their complex ops are gone.
TEST(OpCounts, SwitchOnASpecializationConstantKeepsOnlyItsDefaultCase) {
  const std::string shader =
      "#version 450\nlayout(binding=0) uniform samplerCube env;\n"
      "layout(location=0) in vec3 uvw;\nlayout(location=1) in vec3 n;\n"
      "layout(location=0) out vec4 o;\nlayout(constant_id=0) const int kind = 0;\n"
      "void main() {\n  vec4 c = vec4(0.0);\n  switch (kind) {\n"
      "    case 0: c = texture(env, uvw); break;\n"
      "    case 1: c = texture(env, reflect(-normalize(uvw), normalize(n))); break;\n"
      "    case 2: c = texture(env, refract(-normalize(uvw), n, 0.6)); break;\n  }\n"
      "  o = c;\n}\n";
  auto input = AnalyzeOk(shader);
  const PathCounts& all = input.analysis->profile().total;
  EXPECT_EQ(all.tex_total, 1);
  EXPECT_EQ(all.tex_cube, 1);
  EXPECT_EQ(all.alu.Sum().complex_total(), 0);
  EXPECT_EQ(all.branches, 0);
}

}  // namespace
}  // namespace tierlint
