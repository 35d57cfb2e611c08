// cube-lod-unsupported: an explicit-LOD cube map read (texCUBElod) on a GPU that
// has none: ES 2.0 without GL_EXT_shader_texture_lod.
#include "cost/gpu_support.h"
#include "rules/rules.h"

namespace tierlint {

Rule CubeLodUnsupportedRule() {
  Rule rule;
  rule.info.id = "cube-lod-unsupported";
  rule.info.summary = "explicit-LOD cube map read on a GPU without texture LOD support";
  rule.info.default_severity = Severity::kError;
  rule.info.what_it_flags =
      "textureCubeLodEXT / textureLod / textureGrad on a samplerCube in a fragment shader, on a "
      "model whose API has no explicit cube LOD: ES 2.0 GPUs without GL_EXT_shader_texture_lod "
      "(`cube_lod` is `unavailable` in the model, or `extension` and the model does not list it).";
  rule.info.why =
      "The seed's \"Environment reflections\" slide: texCUBElod is \"an optional extension on "
      "ES2.0\" and on low-end GPUs \"it can be missing altogether\" (the Arm Mali-400 driver "
      "lists no EXT_shader_texture_lod). The shader fails to compile on those devices.";
  rule.info.example =
      "#extension GL_EXT_shader_texture_lod : enable\n"
      "vec3 env = textureCubeLodEXT(uEnvCube, R, roughness * 7.0).rgb;";
  rule.info.instead =
      "On ES 2.0 tiers: lerp two fixed mips (two cube maps), or the seed's 3-way lerp with the "
      "most blurred level as 2nd-order SH constants (the cube_lod alternatives in shaders/).";
  rule.info.models_affected = "ES 2.0 models without GL_EXT_shader_texture_lod (Mali-400 MP, ...).";
  rule.info.sees_unsupported_models = true;
  rule.check = [](RuleContext& ctx) {
    if (ctx.analysis().stage() != Stage::kFragment) return;
    for (const TextureFetch& fetch : ctx.analysis().op_counts().fetches()) {
      if (!fetch.cube_lod) continue;
      for (const GpuModel* m : ctx.models()) {
        if (HasCubeLod(*m)) continue;
        ctx.Report(ctx.Locate(fetch.line, "Lod"),
                   "explicit-LOD cube map read is not available on this GPU", m,
                   "OpenGL ES " + m->gles + " without GL_EXT_shader_texture_lod",
                   Json{{"sampler", fetch.sampler}});
      }
    }
  };
  return rule;
}

}  // namespace tierlint
