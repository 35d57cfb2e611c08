// Tiny SPIR-V modules from assembly text, for analysis tests with exact numbers
// (SPIRV-Tools' test/opt habit): a test writes only its function, and the
// decorations it needs, over one shared fragment-shader preamble.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <spirv-tools/libspirv.hpp>

#include "ir/spirv_reader.h"

namespace tierlint::testing {

// The declarations every test module shares: a fragment entry point %main with
// inputs %a, %b (vec4), %x (float), %n (int, flat), output %o (vec4), and the
// constants the tests' GLSL uses.
inline constexpr const char* kSpirvEntry = R"(
               OpCapability Shader
               OpMemoryModel Logical GLSL450
               OpEntryPoint Fragment %main "main" %a %b %x %n %o
               OpExecutionMode %main OriginUpperLeft
               OpDecorate %a Location 0
               OpDecorate %b Location 1
               OpDecorate %x Location 2
               OpDecorate %n Location 3
               OpDecorate %n Flat
               OpDecorate %o Location 0
)";
inline constexpr const char* kSpirvTypes = R"(
       %void = OpTypeVoid
     %void_fn = OpTypeFunction %void
       %bool = OpTypeBool
      %float = OpTypeFloat 32
        %int = OpTypeInt 32 1
    %v3float = OpTypeVector %float 3
    %v4float = OpTypeVector %float 4
   %in_float = OpTypePointer Input %float
     %in_int = OpTypePointer Input %int
      %in_v4 = OpTypePointer Input %v4float
     %out_v4 = OpTypePointer Output %v4float
          %a = OpVariable %in_v4 Input
          %b = OpVariable %in_v4 Input
          %x = OpVariable %in_float Input
          %n = OpVariable %in_int Input
          %o = OpVariable %out_v4 Output
    %float_0 = OpConstant %float 0
    %float_2 = OpConstant %float 2
      %int_0 = OpConstant %int 0
      %int_1 = OpConstant %int 1
      %int_2 = OpConstant %int 2
      %int_3 = OpConstant %int 3
      %int_4 = OpConstant %int 4
     %zero_4 = OpConstantComposite %v4float %float_0 %float_0 %float_0 %float_0
)";

// The function of
//   vec4 acc = vec4(0); for (int i = 0; i < LIMIT; ++i) acc += a;
// as glslang emits it, with `before` at the end of the entry block (after
// %la = a) and `after` in the merge block (it may read %acc), then OpReturn.
// Blocks: 0 entry, 1 header (phis %i, %acc), 2 condition (%c = %i < `limit`),
// 3 body (%acc_next = %acc + %la), 4 continue (%i_next = %i + 1), 5 merge.
inline std::string AccumulateLoop(const std::string& limit, const std::string& before,
                                  const std::string& after) {
  return R"(
       %main = OpFunction %void None %void_fn
      %entry = OpLabel
         %la = OpLoad %v4float %a
)" + before +
         R"(
               OpBranch %header
     %header = OpLabel
          %i = OpPhi %int %int_0 %entry %i_next %continue
        %acc = OpPhi %v4float %zero_4 %entry %acc_next %continue
               OpLoopMerge %merge %continue None
               OpBranch %cond
       %cond = OpLabel
          %c = OpSLessThan %bool %i )" +
         limit + R"(
               OpBranchConditional %c %body %merge
       %body = OpLabel
   %acc_next = OpFAdd %v4float %acc %la
               OpBranch %continue
   %continue = OpLabel
     %i_next = OpIAdd %int %i %int_1
               OpBranch %header
      %merge = OpLabel
)" + after +
         R"(
               OpReturn
               OpFunctionEnd
)";
}

// Assembles the preamble, `decorations` and `function` (the text from
// `%main = OpFunction` to `OpFunctionEnd`) and reads it into the IR; fails the
// test (and returns an empty module) when the text does not assemble or read.
inline ir::Module ModuleFromAssembly(const std::string& function,
                                     const std::string& decorations = "") {
  const std::string text = kSpirvEntry + decorations + kSpirvTypes + function;
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_3);
  std::string messages;
  tools.SetMessageConsumer(
      [&](spv_message_level_t, const char*, const spv_position_t& position, const char* message) {
        messages += std::to_string(position.line) + ": " + message + "\n";
      });
  std::vector<uint32_t> binary;
  if (!tools.Assemble(text, &binary)) {
    ADD_FAILURE() << "the module does not assemble:\n" << messages << text;
    return {};
  }
  EXPECT_TRUE(tools.Validate(binary)) << "spirv-val rejects the module:\n" << messages << text;
  Result<ir::Module> module = ir::ReadSpirv(binary);
  if (!module.ok()) {
    ADD_FAILURE() << module.error();
    return {};
  }
  EXPECT_EQ(module->functions.size(), 1u);
  return std::move(*module);
}

}  // namespace tierlint::testing
