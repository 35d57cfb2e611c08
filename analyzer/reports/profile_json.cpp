#include "reports/profile_json.h"

#include <utility>

#include "frontend/loop_unrolling.h"

namespace tierlint {
namespace {

Json AluToJson(const AluWork& work) {
  Json j;
  j["simple"] = Number(work.simple);
  j["complex"] = Number(work.complex_total());
  j["vector_instructions"] = Number(work.vector);
  return j;
}

}  // namespace

Json PathCountsToJson(const PathCounts& c) {
  const AluWork all = c.alu.Sum();
  Json alu = AluToJson(all);
  Json by_op;
  for (size_t k = 0; k < kComplexOpCount; ++k)
    by_op[ComplexOpName(static_cast<ComplexOp>(k))] = Number(all.complex[k]);
  alu["by_op"] = std::move(by_op);
  Json by_precision;
  for (size_t p = 0; p < kPrecisionCount; ++p)
    by_precision[PrecisionName(static_cast<Precision>(p))] = AluToJson(c.alu.by_precision[p]);
  alu["by_precision"] = std::move(by_precision);
  Json j = ObjectWithRoom(8);
  j["alu"] = std::move(alu);
  j["tex"] = {{"total", Number(c.tex_total)},
              {"cube", Number(c.tex_cube)},
              {"cube_lod", Number(c.tex_cube_lod)},
              {"dependent", Number(c.tex_dependent)},
              {"nonconstant_lod", Number(c.tex_nonconstant_lod)},
              {"explicit_lod", Number(c.tex_explicit_lod)},
              {"bias", Number(c.tex_bias)},
              {"grad", Number(c.tex_grad)},
              {"proj", Number(c.tex_proj)},
              {"shadow", Number(c.tex_shadow)},
              {"3d", Number(c.tex_3d)},
              {"array", Number(c.tex_array)},
              {"fetch", Number(c.tex_fetch)},
              {"gather", Number(c.tex_gather)}};
  j["varying_components"] = Number(c.varying_components);
  j["uniform_loads"] = Number(c.uniform_loads);
  j["branches"] = Number(c.branches);
  j["discards"] = Number(c.discards);
  return j;
}

Json ProfileToJson(ShaderAnalysis& analysis) {
  const Profile& profile = analysis.profile();
  const OpCounts& counts = analysis.op_counts();
  Json j = ObjectWithRoom(16);
  j["longest"] = PathCountsToJson(profile.longest);
  j["shortest"] = PathCountsToJson(profile.shortest);
  j["total"] = PathCountsToJson(profile.total);
  j["longest_exact"] = profile.longest_exact();
  // `count` is the loops left after the front end unrolled the short
  // constant-trip ones (frontend/loop_unrolling.h), `unrolled` those.
  j["loops"] = {{"count", profile.loops},
                {"unknown_trip_count", profile.unknown_trip_loops},
                {"unrolled", UnrolledLoopCount(analysis.module().processed)}};
  Json textures = Json::array();
  for (const TextureFetch& f : counts.fetches()) {
    Json t;
    t["line"] = f.line.line;
    t["sampler"] = f.sampler;
    t["dim"] = TextureDimName(f.dim);
    t["lod"] = LodModeName(f.lod);
    t["dependent"] = f.dependent;
    t["cube_lod"] = f.cube_lod;
    t["shadow"] = f.shadow;
    t["projective"] = f.projective;
    t["channels_used"] = __builtin_popcount(f.channels_used);
    t["precision"] = f.relaxed ? "fp16" : "fp32";
    textures.push_back(std::move(t));
  }
  j["textures"] = std::move(textures);
  const RegisterPressure& pressure = analysis.register_pressure();
  j["registers"] = {{"peak_fp32", Number(pressure.peak_fp32())},
                    {"peak_fp16", Number(pressure.peak_fp16())},
                    {"peak_vec4", Number(pressure.peak_vec4())},
                    {"peak_line", pressure.peak_line().line}};
  const LaneTotals& lanes = analysis.lane_usage().totals();
  const Vec4Lanes& vec4 = analysis.lane_usage().vec4();
  j["lanes"] = {{"computed", Number(lanes.computed)},
                {"used", Number(lanes.used)},
                {"wasted", Number(lanes.wasted)},
                {"vec4_utilisation", Number(vec4.utilisation)},
                {"packable_pairs", vec4.packable_pairs}};
  Json lines = Json::array();
  for (const auto& [key, line] : counts.lines()) {
    if (key.line == 0 && line.alu.Sum().empty() && line.tex == 0) continue;
    const AluWork alu = line.alu.Sum();
    Json l;
    l["file"] = key.file;
    l["line"] = key.line;
    l["alu"] = {{"simple", Number(alu.simple)},
                {"complex", Number(alu.complex_total())},
                {"vector_instructions", Number(alu.vector)},
                {"fp16_simple", Number(line.alu[Precision::kFp16].simple)}};
    l["tex"] = Number(line.tex);
    lines.push_back(std::move(l));
  }
  j["lines"] = std::move(lines);
  return j;
}

Json HazardsToJson(ShaderAnalysis& analysis, const std::vector<const GpuModel*>& models) {
  Json out = Json::array();
  for (const Fp16Hazard& h : analysis.fp16_hazards().hazards()) {
    // Which GPUs evaluate this value at FP16: every float on an FP16-only pipe,
    // relaxed (mediump/lowp) values on FP16* and FP32-FP16 pipes, none on FP32
    // or FP20 pipes.
    Json ids = Json::array();
    for (const GpuModel* m : models) {
      const PrecisionMode mode = m->stage(analysis.stage()).precision.mode;
      const bool at_fp16 =
          mode == PrecisionMode::kFp16Only ||
          (h.relaxed && (mode == PrecisionMode::kFp16Star || mode == PrecisionMode::kFp32Fp16));
      if (at_fp16) ids.push_back(m->id);
    }
    out.push_back({{"kind", HazardKindName(h.kind)},
                   {"file", h.file},
                   {"line", h.line},
                   {"column", h.column},
                   {"range", {Number(h.range.lo), Number(h.range.hi)}},
                   {"relaxed", h.relaxed},
                   {"op", h.op},
                   {"occurrences", h.occurrences},
                   {"models", ids}});
  }
  return out;
}

Json LanguageToJson(const LanguageInfo& language) {
  Json j;
  j["name"] = language.name;
  j["version"] = language.version;
  j["es"] = language.es;
  j["vulkan"] = language.vulkan;
  j["lifted_to"] = language.lifted ? Json(language.lifted_to) : Json(nullptr);
  j["extensions"] = language.extensions;
  return j;
}

}  // namespace tierlint
