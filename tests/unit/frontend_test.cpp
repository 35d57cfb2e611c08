// The front end: lifting ES 1.00 / 3.00, compile errors, includes, HLSL and SPIR-V.
#include <cstring>
#include <filesystem>
#include <fstream>

#include "frontend/lifting.h"
#include "frontend/shader_source.h"
#include "test_util.h"

namespace tierlint {
namespace {

using testing::Analyze;
using testing::AnalyzeOk;
using testing::ComplexCount;

const char* kEs100 = R"(#version 100
#extension GL_EXT_shader_texture_lod : enable
precision mediump float;
varying vec2 vUV;
uniform sampler2D uTex;
uniform samplerCube uCube;
void main() {
  vec4 c = texture2D(uTex, vUV) + textureCubeLodEXT(uCube, vec3(vUV, 1.0), 2.0);
  float p = pow(c.x, 2.2);
  gl_FragColor = vec4(normalize(c.xyz), p) / c.w;
}
)";

const char* kEs300 = R"(#version 300 es
precision mediump float;
in vec2 vUV;
uniform sampler2D uTex;
uniform samplerCube uCube;
out vec4 fragColor;
void main() {
  vec4 c = texture(uTex, vUV) + textureLod(uCube, vec3(vUV, 1.0), 2.0);
  float p = pow(c.x, 2.2);
  fragColor = vec4(normalize(c.xyz), p) / c.w;
}
)";

TEST(Lifting, KeepsEveryLineAndRecordsTheOriginal) {
  LiftedSource lifted = LiftForSpirv(kEs100, Stage::kFragment);
  EXPECT_EQ(lifted.language.version, 100);
  EXPECT_TRUE(lifted.language.es);
  EXPECT_TRUE(lifted.language.lifted);
  EXPECT_EQ(lifted.language.lifted_to, 310);
  ASSERT_EQ(lifted.language.extensions.size(), 1u);
  EXPECT_EQ(lifted.language.extensions[0], "GL_EXT_shader_texture_lod");
  // #version moves to a new first line and "#line 1" restores the numbering.
  EXPECT_EQ(lifted.text.rfind("#version 310 es\n#line 1\n", 0), 0u);
  const std::string body = lifted.text.substr(std::string("#version 310 es\n#line 1\n").size());
  EXPECT_EQ(std::count(body.begin(), body.end(), '\n'),
            std::count(kEs100, kEs100 + std::strlen(kEs100), '\n'));
  EXPECT_NE(body.find("precision mediump float;"), std::string::npos);
  EXPECT_NE(lifted.preamble.find("#define texture2D texture"), std::string::npos);
  EXPECT_NE(lifted.preamble.find("#define varying in"), std::string::npos);
}

TEST(Lifting, Es100AndEs300SpellingsGiveTheSameProfile) {
  auto a = AnalyzeOk(kEs100);
  auto b = AnalyzeOk(kEs300);
  const PathCounts& pa = a.analysis->profile().longest;
  const PathCounts& pb = b.analysis->profile().longest;
  EXPECT_EQ(pa.alu.Sum().simple, pb.alu.Sum().simple);
  EXPECT_EQ(pa.alu.Sum().complex_total(), pb.alu.Sum().complex_total());
  EXPECT_EQ(pa.alu[Precision::kFp16].simple, pb.alu[Precision::kFp16].simple);
  EXPECT_EQ(pa.tex_total, pb.tex_total);
  EXPECT_EQ(pa.tex_cube_lod, pb.tex_cube_lod);
  EXPECT_EQ(a.language.version, 100);
  EXPECT_EQ(b.language.version, 300);
}

TEST(Lifting, CubeLodExtInEs100IsOneCubeLodRead) {
  auto input = AnalyzeOk(kEs100);
  EXPECT_EQ(input.analysis->profile().longest.tex_cube_lod, 1);
  EXPECT_EQ(input.analysis->profile().longest.tex_cube, 1);
}

TEST(Lifting, PrecisionSurvivesIntoTheAnalysis) {
  auto input = AnalyzeOk(kEs100);
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_GT(c.alu[Precision::kFp16].simple, 0);  // mediump math is FP16-eligible
  EXPECT_EQ(c.alu[Precision::kFp32].simple, 0);
}

TEST(Lifting, LinesSurviveLifting) {
  auto input = AnalyzeOk(kEs100);
  bool pow_line = false;
  for (const auto& [key, counts] : input.analysis->op_counts().lines())
    if (key.line == 9 && ComplexCount(PathCounts{counts.alu}, ComplexOp::kLog) == 1)
      pow_line = true;
  EXPECT_TRUE(pow_line) << "pow(c.x, 2.2) is on line 9 of the ES 1.00 source";
}

TEST(Lifting, VertexAttributesAndVaryings) {
  auto input = AnalyzeOk(
      "attribute vec4 aPos;\nvarying vec4 vColor;\nuniform mat4 uMvp;\n"
      "void main() { vColor = aPos; gl_Position = uMvp * aPos; }\n",
      Stage::kVertex);
  EXPECT_EQ(input.language.version, 100);  // no #version: GLSL ES 1.00
  EXPECT_EQ(input.analysis->profile().longest.alu.Sum().simple, 16);
}

// Columns of findings come from the source text (glslang gives none): the call,
// never an identifier that contains the name, never a comment.
TEST(SourceText, BlankCommentsKeepsLinesAndColumns) {
  EXPECT_EQ(BlankComments("a /* b\nc */ d // e\nf"), "a     \n     d     \nf");
}

TEST(SourceText, FindCallColumnFindsTheCall) {
  EXPECT_EQ(FindCallColumn("  vec3 power = pow(c, vec3(2.2));", "pow"), 15u);
  EXPECT_EQ(FindCallColumn("  float x = pow (a, b);", "pow"), 12u);
  EXPECT_EQ(FindCallColumn("  vec3 power = c;", "pow"), std::string::npos);
  // A name that is part of the called function: its start.
  EXPECT_EQ(FindCallColumn("  c = textureCubeLodEXT(e, r, 2.0);", "Lod"), 6u);
  const std::string blanked =
      BlankComments("/* tierlint: disable-line pow-gamma-conversion */ vec3 d = pow(c, e);");
  EXPECT_EQ(FindCallColumn(blanked, "pow"), 59u);
}

TEST(CompileErrors, AreDiagnosticsWithFileAndLine) {
  auto input = Analyze("#version 310 es\nprecision mediump float;\nvoid main() {\n  x = 1.0;\n}\n",
                       Stage::kFragment, SourceKind::kGlsl, "broken.frag");
  EXPECT_EQ(input.status, InputStatus::kError);
  ASSERT_FALSE(input.diagnostics.empty());
  EXPECT_EQ(input.diagnostics[0].location.file, "broken.frag");
  EXPECT_EQ(input.diagnostics[0].location.line, 4);
  EXPECT_EQ(input.diagnostics[0].location.column, 3);
  EXPECT_NE(input.diagnostics[0].message.find("undeclared identifier"), std::string::npos);
  EXPECT_EQ(FormatDiagnostic(input.diagnostics[0]).rfind("broken.frag:4:3: error: ", 0), 0u);
}

TEST(CompileErrors, LiftedShadersReportOriginalLines) {
  auto input =
      Analyze("#version 100\nprecision mediump float;\nvoid main() {\n  gl_FragColor = y;\n}\n");
  ASSERT_FALSE(input.diagnostics.empty());
  EXPECT_EQ(input.diagnostics[0].location.line, 4);
}

TEST(Hlsl, PixelShaderCompiles) {
  auto input = AnalyzeOk(R"(
Texture2D tex : register(t0);
SamplerState smp : register(s0);
float4 main(float2 uv : TEXCOORD0) : SV_Target {
  float4 c = tex.Sample(smp, uv);
  return float4(normalize(c.xyz), pow(c.w, 2.2));
}
)",
                         Stage::kFragment, SourceKind::kHlsl);
  const PathCounts& c = input.analysis->profile().longest;
  EXPECT_EQ(input.language.name, "hlsl");
  EXPECT_EQ(c.tex_total, 1);
  EXPECT_EQ(ComplexCount(c, ComplexOp::kRsq), 1);
  EXPECT_EQ(ComplexCount(c, ComplexOp::kLog), 1);
}

TEST(Hlsl, AMissingEntryPointIsAnErrorNotAnEmptyShader) {
  const std::string source = "float4 PSMain(float4 c : COLOR0) : SV_Target { return c * 2.0; }\n";
  CompiledShader missing =
      Compile({"p.hlsl", source, Stage::kFragment, SourceKind::kHlsl}, CompileOptions{});
  EXPECT_FALSE(missing.ok);
  ASSERT_FALSE(missing.diagnostics.empty());
  EXPECT_EQ(missing.diagnostics[0].message, "no entry point function 'main' in this shader");
  CompileOptions named;
  named.entry_point = "PSMain";
  EXPECT_TRUE(Compile({"p.hlsl", source, Stage::kFragment, SourceKind::kHlsl}, named).ok);
}

TEST(Spirv, BinaryInputGivesTheSameProfileAsItsSource) {
  CompileOptions unoptimized;
  unoptimized.optimize = false;
  CompiledShader compiled =
      Compile({"x.frag", kEs300, Stage::kFragment, SourceKind::kGlsl}, unoptimized);
  ASSERT_TRUE(compiled.ok);
  std::string bytes(reinterpret_cast<const char*>(compiled.spirv.data()),
                    compiled.spirv.size() * 4);
  auto from_binary = AnalyzeOk(bytes, Stage::kFragment, SourceKind::kSpirv);
  auto from_source = AnalyzeOk(kEs300);
  EXPECT_EQ(from_binary.language.name, "spirv");
  EXPECT_EQ(from_binary.analysis->profile().longest.alu.Sum().simple,
            from_source.analysis->profile().longest.alu.Sum().simple);
  EXPECT_EQ(from_binary.analysis->profile().longest.tex_total,
            from_source.analysis->profile().longest.tex_total);
}

TEST(Spirv, InvalidBinaryIsRejectedBySpirvVal) {
  std::string bytes(40, '\0');
  uint32_t magic = 0x07230203;
  std::memcpy(bytes.data(), &magic, 4);
  auto input = Analyze(bytes, Stage::kFragment, SourceKind::kSpirv, "bad.spv");
  EXPECT_EQ(input.status, InputStatus::kError);
  ASSERT_FALSE(input.diagnostics.empty());
  EXPECT_NE(input.diagnostics[0].message.find("spirv-val"), std::string::npos);
}

TEST(Includes, ResolveRelativeAndIncludeDirs) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "tierlint_include_test";
  fs::create_directories(dir / "inc");
  std::ofstream(dir / "inc" / "lib.glsl") << "float twice(float x) { return x * 2.0; }\n";
  const std::string source =
      "#version 310 es\nprecision highp float;\n#include \"lib.glsl\"\n"
      "layout(location=0) in vec4 v;\nlayout(location=0) out vec4 o;\n"
      "void main() { o = vec4(twice(v.x)); }\n";
  CompileOptions options;
  auto missing = testing::Analyze(source, Stage::kFragment, SourceKind::kGlsl,
                                  (dir / "main.frag").string(), options);
  EXPECT_EQ(missing.status, InputStatus::kError);
  options.include_dirs.push_back((dir / "inc").string());
  auto found = testing::Analyze(source, Stage::kFragment, SourceKind::kGlsl,
                                (dir / "main.frag").string(), options);
  EXPECT_EQ(found.status, InputStatus::kOk);
  ASSERT_EQ(found.included_files.size(), 1u);
}

TEST(Defines, AreVisibleToThePreprocessor) {
  const std::string source =
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\n"
      "layout(location=0) out vec4 o;\n"
      "void main() {\n#ifdef HEAVY\n o = vec4(pow(v.x, v.y));\n#else\n o = v;\n#endif\n}\n";
  CompileOptions options;
  options.defines.push_back({"HEAVY", ""});
  auto heavy = testing::Analyze(source, Stage::kFragment, SourceKind::kGlsl, "d.frag", options);
  auto light = testing::Analyze(source);
  ASSERT_EQ(heavy.status, InputStatus::kOk);
  EXPECT_EQ(heavy.analysis->profile().longest.alu.Sum().complex_total(), 2);
  EXPECT_EQ(light.analysis->profile().longest.alu.Sum().complex_total(), 0);
}

}  // namespace
}  // namespace tierlint
