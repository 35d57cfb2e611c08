// ControlFlow on hand-written SPIR-V with exact numbers: the loops found, their
// trip counts and blocks, the loop multiplier of every block, and the longest
// and shortest paths with their per-block multiplicities. Blocks are numbered
// in module order (0 = entry).
#include "analyses/control_flow.h"

#include <vector>

#include "spirv_text.h"

namespace tierlint {
namespace {

using testing::ModuleFromAssembly;

std::vector<double> Multipliers(const ControlFlow& flow) {
  std::vector<double> out;
  for (uint32_t b = 0; b < flow.block_count(); ++b) out.push_back(flow.LoopMultiplier(b));
  return out;
}

// void main() { o = a * b; }
TEST(ControlFlow, StraightLineIsOneBlockOnBothPaths) {
  const ir::Module module = ModuleFromAssembly(R"(
       %main = OpFunction %void None %void_fn
      %entry = OpLabel
         %la = OpLoad %v4float %a
         %lb = OpLoad %v4float %b
          %p = OpFMul %v4float %la %lb
               OpStore %o %p
               OpReturn
               OpFunctionEnd
)");
  ASSERT_EQ(module.functions.size(), 1u);
  const ControlFlow flow(module, module.functions[0]);
  EXPECT_EQ(flow.block_count(), 1u);
  EXPECT_TRUE(flow.loops().empty());
  EXPECT_EQ(flow.unknown_trip_loops(), 0u);
  const PathResult longest = flow.Longest({7});
  EXPECT_EQ(longest.value, 7);
  EXPECT_EQ(longest.multiplicity, (std::vector<double>{1}));
  EXPECT_EQ(flow.Shortest({7}).value, 7);
}

// if (x > 0.0) o = a * 2.0; else o = a + a;   (then costs 10, else 3)
TEST(ControlFlow, DiamondTakesTheDearerArmOnTheLongestPathAndTheCheaperOnTheShortest) {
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
               OpStore %o %t
               OpBranch %merge
       %else = OpLabel
          %e = OpFAdd %v4float %la %la
               OpStore %o %e
               OpBranch %merge
      %merge = OpLabel
               OpReturn
               OpFunctionEnd
)");
  ASSERT_EQ(module.functions.size(), 1u);
  const ControlFlow flow(module, module.functions[0]);
  EXPECT_EQ(flow.block_count(), 4u);
  EXPECT_TRUE(flow.loops().empty());
  EXPECT_EQ(Multipliers(flow), (std::vector<double>{1, 1, 1, 1}));
  const std::vector<double> weights{1, 10, 3, 1};
  const PathResult longest = flow.Longest(weights);
  EXPECT_EQ(longest.value, 12);
  EXPECT_EQ(longest.multiplicity, (std::vector<double>{1, 1, 0, 1}));
  const PathResult shortest = flow.Shortest(weights);
  EXPECT_EQ(shortest.value, 5);
  EXPECT_EQ(shortest.multiplicity, (std::vector<double>{1, 0, 1, 1}));
}

// vec4 acc = vec4(0); for (int i = 0; i < 4; ++i) acc += a; o = acc;
TEST(ControlFlow, ConstantTripLoopIsMultipliedOutOnBothPaths) {
  const ir::Module module =
      ModuleFromAssembly(testing::AccumulateLoop("%int_4", "", "OpStore %o %acc"));
  ASSERT_EQ(module.functions.size(), 1u);
  const ControlFlow flow(module, module.functions[0]);
  ASSERT_EQ(flow.loops().size(), 1u);
  const LoopInfo& loop = flow.loops()[0];
  EXPECT_EQ(loop.header, 1u);
  EXPECT_EQ(loop.merge, 5u);
  EXPECT_EQ(loop.continue_target, 4u);
  EXPECT_EQ(loop.exit_test_block, 2u);
  EXPECT_EQ(loop.blocks, (std::vector<uint32_t>{1, 2, 3, 4}));
  ASSERT_TRUE(loop.trip_count.has_value());
  EXPECT_EQ(*loop.trip_count, 4u);
  EXPECT_EQ(flow.unknown_trip_loops(), 0u);
  EXPECT_EQ(Multipliers(flow), (std::vector<double>{1, 4, 4, 4, 4, 1}));
  const std::vector<double> weights(6, 1.0);
  const PathResult longest = flow.Longest(weights);
  EXPECT_EQ(longest.value, 18);
  EXPECT_EQ(longest.multiplicity, (std::vector<double>{1, 4, 4, 4, 4, 1}));
  // A loop that surely runs cannot be skipped: the shortest path is the same.
  const PathResult shortest = flow.Shortest(weights);
  EXPECT_EQ(shortest.value, 18);
  EXPECT_EQ(shortest.multiplicity, longest.multiplicity);
}

// vec4 acc = vec4(0); for (int i = 0; i < n; ++i) acc += a; o = acc;  (body costs 10)
TEST(ControlFlow, UnknownTripLoopCountsOnceOnTheLongestPathAndNoneOnTheShortest) {
  const ir::Module module =
      ModuleFromAssembly(testing::AccumulateLoop("%ln", "%ln = OpLoad %int %n", "OpStore %o %acc"));
  ASSERT_EQ(module.functions.size(), 1u);
  const ControlFlow flow(module, module.functions[0]);
  ASSERT_EQ(flow.loops().size(), 1u);
  EXPECT_FALSE(flow.loops()[0].trip_count.has_value());
  EXPECT_EQ(flow.loops()[0].exit_test_block, 1u);  // the header: no counted test found
  EXPECT_EQ(flow.unknown_trip_loops(), 1u);
  EXPECT_EQ(Multipliers(flow), (std::vector<double>{1, 1, 1, 1, 1, 1}));
  const std::vector<double> weights{1, 1, 1, 10, 1, 1};
  const PathResult longest = flow.Longest(weights);
  EXPECT_EQ(longest.value, 15);
  EXPECT_EQ(longest.multiplicity, (std::vector<double>{1, 1, 1, 1, 1, 1}));
  const PathResult shortest = flow.Shortest(weights);
  EXPECT_EQ(shortest.value, 4);
  EXPECT_EQ(shortest.multiplicity, (std::vector<double>{1, 1, 1, 0, 0, 1}));
}

// for (int i = 0; i < 3; ++i)
//   for (int j = 2; j > 0; --j)
//     o = a;
// The inner loop counts down; its blocks run 3 * 2 times.
TEST(ControlFlow, NestedLoopsMultiplyTheirTripCounts) {
  const ir::Module module = ModuleFromAssembly(R"(
       %main = OpFunction %void None %void_fn
      %entry = OpLabel
         %la = OpLoad %v4float %a
               OpBranch %outer_header
%outer_header = OpLabel
          %i = OpPhi %int %int_0 %entry %i_next %outer_continue
               OpLoopMerge %outer_merge %outer_continue None
               OpBranch %outer_cond
 %outer_cond = OpLabel
         %ci = OpSLessThan %bool %i %int_3
               OpBranchConditional %ci %outer_body %outer_merge
 %outer_body = OpLabel
               OpBranch %inner_header
%inner_header = OpLabel
          %j = OpPhi %int %int_2 %outer_body %j_next %inner_continue
               OpLoopMerge %inner_merge %inner_continue None
               OpBranch %inner_cond
 %inner_cond = OpLabel
         %cj = OpSGreaterThan %bool %j %int_0
               OpBranchConditional %cj %inner_body %inner_merge
 %inner_body = OpLabel
               OpStore %o %la
               OpBranch %inner_continue
%inner_continue = OpLabel
     %j_next = OpISub %int %j %int_1
               OpBranch %inner_header
%inner_merge = OpLabel
               OpBranch %outer_continue
%outer_continue = OpLabel
     %i_next = OpIAdd %int %i %int_1
               OpBranch %outer_header
%outer_merge = OpLabel
               OpReturn
               OpFunctionEnd
)");
  ASSERT_EQ(module.functions.size(), 1u);
  const ControlFlow flow(module, module.functions[0]);
  ASSERT_EQ(flow.loops().size(), 2u);
  const LoopInfo& outer = flow.loops()[0];
  const LoopInfo& inner = flow.loops()[1];
  EXPECT_EQ(outer.header, 1u);
  EXPECT_EQ(outer.merge, 10u);
  EXPECT_EQ(outer.blocks, (std::vector<uint32_t>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
  ASSERT_TRUE(outer.trip_count.has_value());
  EXPECT_EQ(*outer.trip_count, 3u);
  EXPECT_EQ(inner.header, 4u);
  EXPECT_EQ(inner.merge, 8u);
  EXPECT_EQ(inner.continue_target, 7u);
  EXPECT_EQ(inner.exit_test_block, 5u);
  EXPECT_EQ(inner.blocks, (std::vector<uint32_t>{4, 5, 6, 7}));
  ASSERT_TRUE(inner.trip_count.has_value());
  EXPECT_EQ(*inner.trip_count, 2u);
  EXPECT_EQ(Multipliers(flow), (std::vector<double>{1, 3, 3, 3, 6, 6, 6, 6, 3, 3, 1}));
  const std::vector<double> weights(11, 1.0);
  const PathResult longest = flow.Longest(weights);
  EXPECT_EQ(longest.value, 1 + 3 * 5 + 6 * 4 + 1);
  EXPECT_EQ(longest.multiplicity, Multipliers(flow));
  EXPECT_EQ(flow.Shortest(weights).value, longest.value);
}

}  // namespace
}  // namespace tierlint
