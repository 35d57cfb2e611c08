#include "frontend/glsl_dialect.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace tierlint {
namespace {

// The rules as they were first written, as regular expressions: the scans
// must say what these say, on every source.
bool LooksLikeVulkanByRegex(const std::string& source) {
  static const std::regex kVulkan(
      R"(\bset\s*=|push_constant|subpassInput|gl_VertexIndex|gl_InstanceIndex|constant_id|GL_KHR_vulkan_glsl|GL_EXT_ray_|GL_EXT_scalar_block_layout|GL_EXT_buffer_reference)");
  return std::regex_search(source, kVulkan);
}

bool PortableByRegex(const std::string& source) {
  static const std::regex kOpenGlOnly(
      R"(\buniform\s+((lowp|mediump|highp|precise)\s+)*(bool|int|uint|float|double|[biud]?vec[234]|d?mat[234](x[234])?)\b|gl_VertexID|gl_InstanceID|atomic_uint|\bsubroutine\b)");
  return !std::regex_search(source, kOpenGlOnly);
}

TEST(GlslDialect, SaysWhatTheRegularExpressionsSayOnEdgeCases) {
  const std::vector<std::string> sources = {
      "",
      "layout(set = 0, binding = 1) uniform sampler2D t;",
      "layout(set=1) buffer B { float x; };",
      "int offset = 3; int asset\t= 2;",
      "set\n=",
      "reset = 1;",
      "layout(push_constant) uniform P { mat4 m; };",
      "layout(input_attachment_index = 0) uniform subpassInputMS s;",
      "gl_Position = vec4(gl_VertexIndex);",
      "gl_VertexID",
      "gl_InstanceID + gl_InstanceIndex",
      "layout(constant_id = 3) const int N = 4;",
      "#extension GL_EXT_ray_tracing : require",
      "uniform vec4 color;",
      "uniform highp vec4 color;",
      "uniform  mediump\n lowp   float x;",
      "uniform precise mat4x3 m;",
      "uniform dmat4 m;",
      "uniform mat4x m;",
      "uniform mat4x5 m;",
      "uniform mat5 m;",
      "uniform bvec4 b;",
      "uniform bvec b;",
      "uniform vec4x c;",
      "uniform vec4;",
      "uniforms vec4 c;",
      "my_uniform vec4 c;",
      "uniform Block { vec4 c; };",
      "uniform sampler2D t;",
      "uniform highp sampler2D t;",
      "uniform highpvec4 c;",
      "uniform highp;",
      "uniform",
      "uniform ",
      "uniform\tint",
      "uniform uint",
      "uniform double d;",
      "uniform integer i;",
      "subroutine void F();",
      "subroutines",
      "my_subroutine",
      "subroutine",
      "layout(binding = 0) uniform atomic_uint counter;",
      "uniform ivec3 a; uniform uvec2 b; uniform dvec4 c; uniform ivec5 d;",
  };
  for (const std::string& source : sources) {
    EXPECT_EQ(LooksLikeVulkanGlsl(source), LooksLikeVulkanByRegex(source)) << source;
    EXPECT_EQ(PortableToVulkan(source), PortableByRegex(source)) << source;
  }
}

TEST(GlslDialect, SaysWhatTheRegularExpressionsSayOnRealShaders) {
  namespace fs = std::filesystem;
  std::vector<fs::path> roots = {fs::path(TIERLINT_SOURCE_DIR) / "shaders"};
  const fs::path corpus = fs::path(TIERLINT_SOURCE_DIR) / ".." / "shared" / "corpus";
  if (fs::is_directory(corpus)) roots.push_back(corpus);
  size_t files = 0, vulkan = 0, portable = 0;
  for (const fs::path& root : roots) {
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      static const std::vector<std::string> kShaders = {".vert", ".frag", ".comp", ".glsl", ".vs",
                                                        ".fs",   ".geom", ".tesc", ".tese"};
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || entry.file_size() > (256u << 10) ||
          std::find(kShaders.begin(), kShaders.end(), ext) == kShaders.end())
        continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      const std::string source = text.str();
      ASSERT_EQ(LooksLikeVulkanGlsl(source), LooksLikeVulkanByRegex(source)) << entry.path();
      ASSERT_EQ(PortableToVulkan(source), PortableByRegex(source)) << entry.path();
      ++files;
      vulkan += LooksLikeVulkanGlsl(source);
      portable += PortableToVulkan(source);
    }
  }
  EXPECT_GT(files, 20u);
  // Both answers occur, or the comparison shows little.
  EXPECT_GT(vulkan, 0u);
  EXPECT_LT(vulkan, files);
  EXPECT_GT(portable, 0u);
  EXPECT_LT(portable, files);
}

}  // namespace
}  // namespace tierlint
