// RegisterPressure on hand-written SPIR-V with exact numbers: live components
// (32- and 16-bit) and vec4 registers at every program point, the peak, and
// values kept live around a loop's back edge. A point is the live set right
// after an instruction (its result counts even when unused).
#include "analyses/register_pressure.h"

#include <algorithm>
#include <vector>

#include "spirv_text.h"

namespace tierlint {
namespace {

using testing::ModuleFromAssembly;

// The live components (FP32 + FP16) of the points of `block`, in the order the
// analysis records them: from the block's last instruction to its first.
std::vector<double> BlockComponents(const RegisterPressure& pressure, uint32_t block) {
  std::vector<double> out;
  for (const LivePoint& point : pressure.points())
    if (point.block == block) out.push_back(point.fp32_components + point.fp16_components);
  return out;
}

// void main() { vec4 s = a + b; vec4 p = a * b; o = s * p; }
TEST(RegisterPressure, StraightLinePeaksWhereBothInputsAndTheSumAreLive) {
  const ir::Module module = ModuleFromAssembly(R"(
       %main = OpFunction %void None %void_fn
      %entry = OpLabel
         %la = OpLoad %v4float %a
         %lb = OpLoad %v4float %b
          %s = OpFAdd %v4float %la %lb
          %p = OpFMul %v4float %la %lb
          %r = OpFMul %v4float %s %p
               OpStore %o %r
               OpReturn
               OpFunctionEnd
)");
  ASSERT_EQ(module.functions.size(), 1u);
  const RegisterPressure pressure(module, module.functions[0]);
  // Return, store; r; p (s, p); s (s, la, lb); lb (la, lb); la.
  EXPECT_EQ(BlockComponents(pressure, 0), (std::vector<double>{0, 0, 4, 8, 12, 8, 4}));
  EXPECT_EQ(pressure.peak_components(), 12);
  EXPECT_EQ(pressure.peak_fp32(), 12);
  EXPECT_EQ(pressure.peak_fp16(), 0);
  EXPECT_EQ(pressure.peak_vec4(), 3);  // three vec4 values
}

// mediump vec3 c = a.xyz * x; (RelaxedPrecision); highp float y = x * 2.0;
// o = vec4(c, y);
TEST(RegisterPressure, WeightsByComponentsAndPrecision) {
  const ir::Module module = ModuleFromAssembly(R"(
       %main = OpFunction %void None %void_fn
      %entry = OpLabel
         %la = OpLoad %v4float %a
         %lx = OpLoad %float %x
        %xyz = OpVectorShuffle %v3float %la %la 0 1 2
          %c = OpVectorTimesScalar %v3float %xyz %lx
          %y = OpFMul %float %lx %float_2
          %r = OpCompositeConstruct %v4float %c %y
               OpStore %o %r
               OpReturn
               OpFunctionEnd
)",
                                               R"(
               OpDecorate %c RelaxedPrecision
)");
  ASSERT_EQ(module.functions.size(), 1u);
  const RegisterPressure pressure(module, module.functions[0]);
  // From %c to %r the FP16 vec3 c is live with one FP32 scalar (x, then y):
  // 3 + 1 components in two registers.
  EXPECT_EQ(pressure.peak_fp16(), 3);
  EXPECT_EQ(pressure.peak_fp32(), 5);  // after %lx: la (4) and x (1)
  EXPECT_EQ(pressure.peak_components(), 5);
  EXPECT_EQ(pressure.peak_vec4(), 2);
  double fp16_peak = 0;
  const LivePoint* at =
      pressure.Peak([](const LivePoint& p) { return p.fp16_components; }, &fp16_peak);
  ASSERT_NE(at, nullptr);
  EXPECT_EQ(fp16_peak, 3);
  EXPECT_EQ(at->fp32_components, 1);  // y: the first such point, walking backward
  EXPECT_EQ(at->vec4_fp16, 1);
  EXPECT_EQ(at->vec4_fp32, 1);
}

// vec4 r; if (x > 0.0) r = a * 2.0; else r = a + a; o = r;
TEST(RegisterPressure, DiamondCountsEachArmAndThePhiOnItsEdge) {
  const ir::Module module = ModuleFromAssembly(R"(
       %main = OpFunction %void None %void_fn
      %entry = OpLabel
         %lx = OpLoad %float %x
         %la = OpLoad %v4float %a
          %c = OpFOrdGreaterThan %bool %lx %float_0
               OpSelectionMerge %merge None
               OpBranchConditional %c %then %else
       %then = OpLabel
          %t = OpVectorTimesScalar %v4float %la %float_2
               OpBranch %merge
       %else = OpLabel
          %e = OpFAdd %v4float %la %la
               OpBranch %merge
      %merge = OpLabel
          %r = OpPhi %v4float %t %then %e %else
               OpStore %o %r
               OpReturn
               OpFunctionEnd
)");
  ASSERT_EQ(module.functions.size(), 1u);
  const RegisterPressure pressure(module, module.functions[0]);
  // Entry: the branch (la; c is read by it), the merge (la, c), c (la, c),
  // la (la, x), x.
  EXPECT_EQ(BlockComponents(pressure, 0), (std::vector<double>{4, 5, 5, 5, 1}));
  // Each arm: its result is live out to the phi, la live in.
  EXPECT_EQ(BlockComponents(pressure, 1), (std::vector<double>{4, 4}));
  EXPECT_EQ(BlockComponents(pressure, 2), (std::vector<double>{4, 4}));
  // Merge: return, store, the phi's result.
  EXPECT_EQ(BlockComponents(pressure, 3), (std::vector<double>{0, 0, 4}));
  EXPECT_EQ(pressure.peak_components(), 5);
  EXPECT_EQ(pressure.peak_vec4(), 2);  // la and one scalar
}

// vec4 acc = vec4(0); for (int i = 0; i < 4; ++i) acc += a; o = acc + b;
// a is read in every iteration and b after the loop: both stay live around the
// back edge, also in the continue block, which reads neither.
TEST(RegisterPressure, ValuesLiveAcrossALoopStayLiveAroundTheBackEdge) {
  const ir::Module module = ModuleFromAssembly(testing::AccumulateLoop(
      "%int_4", "%lb = OpLoad %v4float %b", "%sum = OpFAdd %v4float %acc %lb\nOpStore %o %sum"));
  ASSERT_EQ(module.functions.size(), 1u);
  const RegisterPressure pressure(module, module.functions[0]);
  // Header: branch, loop merge, acc (i, acc, a, b); i (i, a, b).
  EXPECT_EQ(BlockComponents(pressure, 1), (std::vector<double>{13, 13, 13, 9}));
  // Condition: the branch (i, acc, a, b), c (and c).
  EXPECT_EQ(BlockComponents(pressure, 2), (std::vector<double>{13, 14}));
  // Body: branch (i, acc_next, a, b), acc_next.
  EXPECT_EQ(BlockComponents(pressure, 3), (std::vector<double>{13, 13}));
  // Continue: a and b live through it (a for the next iteration, b for after).
  EXPECT_EQ(BlockComponents(pressure, 4), (std::vector<double>{13, 13}));
  // Merge: return, store, sum.
  EXPECT_EQ(BlockComponents(pressure, 5), (std::vector<double>{0, 0, 4}));
  EXPECT_EQ(pressure.peak_components(), 14);
  EXPECT_EQ(pressure.peak_vec4(), 5);  // i, acc, a, b, c
}

}  // namespace
}  // namespace tierlint
