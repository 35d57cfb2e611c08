#include "cost/gpu_support.h"

#include <cstdio>
#include <cstdlib>

namespace tierlint {

double GlesNeeded(const LanguageInfo& language) {
  if (language.kind != SourceKind::kGlsl || !language.es || language.vulkan ||
      language.version < 300)
    return 0;
  // The major version is an integer division on purpose: 310 -> 3 + 0.10.
  return language.version / 100 +  // NOLINT(bugprone-integer-division)
         (language.version % 100) / 100.0;
}

bool HasCubeLod(const GpuModel& model) {
  switch (model.fragment.texture.cube_lod) {
    case CubeLodSupport::kCore:
      return true;
    case CubeLodSupport::kExtension:
      return model.HasExtension("GL_EXT_shader_texture_lod");
    case CubeLodSupport::kUnavailable:
      return false;
  }
  return false;
}

std::string UnsupportedReason(const GpuModel& model, const LanguageInfo& language,
                              ShaderAnalysis& analysis) {
  const double needed = GlesNeeded(language);
  if (needed > 0 && std::atof(model.gles.c_str()) + 1e-9 < needed) {
    char text[96];
    std::snprintf(text, sizeof text, "needs OpenGL ES %.1f; the GPU has %s", needed,
                  model.gles.c_str());
    return text;
  }
  if (analysis.stage() == Stage::kFragment && !HasCubeLod(model))
    for (const TextureFetch& fetch : analysis.op_counts().fetches())
      if (fetch.cube_lod)
        return "reads a cube map at an explicit LOD; the GPU has no GL_EXT_shader_texture_lod";
  return "";
}

}  // namespace tierlint
