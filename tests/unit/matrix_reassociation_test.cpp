// Matrix products applied to a vector, reassociated as Mesa's GLSL compiler
// does (frontend/matrix_reassociation.h), on vertex shaders whose ops can be
// counted by hand: a mat4 times a vec4 is 16 multiply-adds, a mat4 product 64.
#include "frontend/matrix_reassociation.h"

#include "test_util.h"

namespace tierlint {
namespace {

using testing::AnalyzeOk;

std::string Vert(const std::string& declarations, const std::string& body) {
  return "#version 310 es\nlayout(location=0) in vec4 p;\nlayout(location=1) in vec4 q;\n" +
         declarations + "\nvoid main() {\n" + body + "\n}\n";
}

double SimpleOps(const std::string& source) {
  auto input = AnalyzeOk(source, Stage::kVertex);
  return input.analysis->profile().longest.alu.Sum().simple;
}

// sascha-vulkan's scene.vert: `ubo.projection * ubo.view * ubo.model * pos`.
// Left to right that is two mat4 products and one mat4 x vec4 (64 + 64 + 16);
// reassociated, three mat4 x vec4 (48), what Mesa's ir3 issues (52 cat3
// multiply-adds for two such chains and a mat3 x vec3 on that shader).
TEST(MatrixReassociation, ChainOfTransformsIsOneMatrixVectorProductPerMatrix) {
  EXPECT_EQ(
      SimpleOps(Vert("uniform U { mat4 P; mat4 V; mat4 M; };", "gl_Position = P * V * M * p;")),
      48);
}

// Row vectors associate the other way: `v * (A * B)` is `(v * A) * B`.
TEST(MatrixReassociation, RowVectorTimesProductIsTwoVectorMatrixProducts) {
  EXPECT_EQ(SimpleOps(Vert("uniform U { mat4 A; mat4 B; };", "gl_Position = p * (A * B);")), 32);
}

// Non-square matrices: a mat2x4 times a mat3x2 times a vec3 is a mat3x2 x vec3
// (6) and then a mat2x4 x vec2 (8).
TEST(MatrixReassociation, NonSquareChainKeepsEachStepsShape) {
  EXPECT_EQ(SimpleOps(Vert("uniform U { mat2x4 A; mat3x2 B; };", "gl_Position = A * B * p.xyz;")),
            14);
}

// A matrix product used twice is computed anyway; its vector products are left
// as written (64 for the product, 16 for each use).
TEST(MatrixReassociation, SharedMatrixProductIsKept) {
  EXPECT_EQ(SimpleOps(Vert("uniform U { mat4 V; mat4 M; };\nlayout(location=0) out vec4 n;",
                           "mat4 vm = V * M;\ngl_Position = vm * p;\nn = vm * q;")),
            96);
}

// raylib's lighting_instancing.vs: `mat4 mvpi = mvp * instanceTransform;`,
// then `mvpi * vec4(vertexPosition, 1.0)` twice. Mesa 22.3's ir3 computes the
// product (64 cat3 multiply-adds, 34 cat2): the variable is used twice in the
// source, though the two uses are one expression once CSE merges them.
TEST(MatrixReassociation, ProductInAVariableUsedTwiceIsKeptThoughItsUsesAreEqual) {
  EXPECT_EQ(SimpleOps(Vert("uniform U { mat4 P; };\nlayout(location=2) in mat4 T;\n"
                           "layout(location=0) out vec4 world;",
                           "mat4 pt = P * T;\nworld = pt * p;\ngl_Position = pt * p;")),
            80);
}

// The inner product it makes can be one the shader computes beside it
// (`model * pos` for a varying): it is computed once (16 + 16 + 16).
TEST(MatrixReassociation, InnerProductIsSharedWithTheSameProductElsewhere) {
  EXPECT_EQ(SimpleOps(Vert("uniform U { mat4 P; mat4 V; mat4 M; };\n"
                           "layout(location=0) out vec4 world;",
                           "world = M * p;\ngl_Position = P * V * M * p;")),
            48);
}

// The rewrite leaves a module without matrix products untouched.
TEST(MatrixReassociation, ModuleWithoutMatrixProductIsUnchanged) {
  std::vector<uint32_t> words = {0x07230203, 0x00010000, 0, 1, 0};
  const std::vector<uint32_t> before = words;
  EXPECT_EQ(ReassociateMatrixVectorProducts(&words), 0);
  EXPECT_EQ(words, before);
}

}  // namespace
}  // namespace tierlint
