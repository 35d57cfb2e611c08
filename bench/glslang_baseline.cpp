// The yardstick of bench/speed.py: glslang alone compiling shaders to SPIR-V
// in one process, as the cheapest tool that reads a shader can do it — no
// optimizer, no validation, no analysis. tierlint's whole analysis is judged
// by its ratio to this program's CPU time on the same files.
//
// Usage: glslang_baseline FILE...  (stage from the extension: .vert .frag
// .comp .geom .tesc .tese; Vulkan GLSL, as `glslangValidator -V` compiles it)
// Prints: "<files> files, <ok> compiled, <seconds> s CPU".
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

namespace {

bool StageOf(const std::string& path, EShLanguage* stage) {
  const std::string ext = path.substr(path.find_last_of('.') + 1);
  static const std::pair<const char*, EShLanguage> kStages[] = {
      {"vert", EShLangVertex},   {"frag", EShLangFragment},    {"comp", EShLangCompute},
      {"geom", EShLangGeometry}, {"tesc", EShLangTessControl}, {"tese", EShLangTessEvaluation}};
  for (const auto& [name, value] : kStages)
    if (ext == name) {
      *stage = value;
      return true;
    }
  return false;
}

bool CompileToSpirv(const std::string& text, EShLanguage stage) {
  glslang::TShader shader(stage);
  const char* strings[] = {text.c_str()};
  shader.setStrings(strings, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 100, false, messages)) return false;
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) return false;
  std::vector<unsigned int> spirv;
  glslang::SpvOptions options;
  options.disableOptimizer = true;
  glslang::GlslangToSpv(*program.getIntermediate(stage), spirv, &options);
  return !spirv.empty();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::pair<std::string, EShLanguage>> files;
  for (int i = 1; i < argc; ++i) {
    EShLanguage stage{};
    if (!StageOf(argv[i], &stage)) {
      std::cerr << argv[i] << ": no stage for this extension\n";
      return 2;
    }
    std::ifstream in(argv[i], std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) {
      std::cerr << argv[i] << ": cannot read\n";
      return 2;
    }
    files.emplace_back(text.str(), stage);
  }
  // CPU time of the process, from before glslang builds its built-in symbol
  // tables (tierlint pays for them too) to the last module.
  const std::clock_t start = std::clock();
  glslang::InitializeProcess();
  size_t compiled = 0;
  for (const auto& [text, stage] : files) compiled += CompileToSpirv(text, stage) ? 1 : 0;
  glslang::FinalizeProcess();
  const double seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  std::cout << files.size() << " files, " << compiled << " compiled, " << seconds << " s CPU\n";
  return 0;
}
