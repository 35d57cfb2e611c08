#include "cost/cost_engine.h"

#include <algorithm>
#include <cmath>

namespace tierlint {
namespace {

// Issue rate of simple work at one precision. FP16-only pipes run everything
// at their one (FP16) rate; FP16* and FP32-FP16 pipes run relaxed values at the
// FP16 rate; FP32-only and FP20 pipes ignore precision.
double SimpleRate(Precision precision, const StageModel& stage) {
  const double fp32 = stage.alu.simple_per_cycle.value;
  const double fp16 = stage.alu.fp16_simple_per_cycle.value;
  switch (stage.precision.mode) {
    case PrecisionMode::kFp16Only:
      return precision == Precision::kInt ? fp32 : fp16;
    case PrecisionMode::kFp16Star:
    case PrecisionMode::kFp32Fp16:
      return precision == Precision::kFp16 ? fp16 : fp32;
    case PrecisionMode::kFp32:
    case PrecisionMode::kFp20:
      return fp32;
  }
  return fp32;
}

double Positive(double v) { return v > 0 ? v : 1.0; }

}  // namespace

double PipeCycles::bound_cycles() const { return std::max({alu, tex, varying}); }

double PipeCycles::estimated() const {
  const double slowest = bound_cycles();
  return slowest + (1.0 - overlap) * (alu + tex + varying - slowest);
}

const char* PipeCycles::bound() const {
  if (tex > alu && tex >= varying) return "tex";
  if (varying > alu && varying > tex) return "varying";
  return "alu";
}

double SimpleCycles(const AluByPrecision& alu, const StageModel& stage) {
  const double lanes = Positive(stage.alu.lanes_per_core.value);
  double cycles = 0;
  for (size_t p = 0; p < kPrecisionCount; ++p) {
    const AluWork& work = alu.by_precision[p];
    // Vector pipes issue vector instructions; scalar pipes issue components,
    // without the dead ones where the compiler drops them.
    const bool drop = stage.alu.removes_dead_lanes && !stage.alu.is_vector();
    double issued =
        stage.alu.is_vector() ? work.vector : work.simple - (drop ? work.dead_simple : 0);
    if (!stage.alu.fused_mad)
      issued += stage.alu.is_vector() ? work.fused_vector
                                      : work.fused_simple - (drop ? work.dead_fused_simple : 0);
    cycles += issued / Positive(SimpleRate(static_cast<Precision>(p), stage));
  }
  return cycles / lanes;
}

double ComplexCycles(const AluByPrecision& alu, const StageModel& stage) {
  const double lanes = Positive(stage.alu.lanes_per_core.value);
  const AluWork sum = alu.Sum();
  double cycles = 0;
  // Complex ops are scalar on every pipe: a dead component's is never issued
  // where the compiler drops dead components.
  const bool drop = stage.alu.removes_dead_lanes;
  for (size_t k = 0; k < kComplexOpCount; ++k)
    cycles +=
        (sum.complex[k] - (drop ? sum.dead_complex[k] : 0)) * stage.alu.complex_cycles[k].value;
  return cycles / Positive(stage.alu.complex_per_cycle.value) / lanes;
}

double FetchCycles(const TextureFetch& fetch, const StageModel& stage) {
  const auto& t = stage.texture;
  double weight = 1.0;  // one bilinear fetch (filtering assumed bilinear, as malioc does)
  if (fetch.dim == TextureDim::kCube) weight *= t.cube_multiplier.value;
  if (fetch.dim == TextureDim::k3D) weight *= t.trilinear_multiplier.value;
  if (fetch.cube_lod) weight *= t.cube_lod_multiplier.value;
  if (fetch.lod == LodMode::kNonConstantLod || fetch.lod == LodMode::kGrad)
    weight *= t.nonconstant_lod_multiplier.value;
  if (fetch.dependent) weight *= t.dependent_multiplier.value;
  return weight / Positive(t.bilinear_per_cycle.value);
}

double IssueSlotCycles(ShaderAnalysis& analysis, uint32_t block, const StageModel& stage) {
  const BlockWork& work = analysis.op_counts().blocks()[block];
  // The first block of a SPIR-V function is its entry: every run passes it
  // once, so the per-shader slots are charged there (and so to every path),
  // and so is the spill code of the registers above the file (it stores and
  // reloads around the peak, on whichever path reaches it).
  double fixed = 0;
  if (block == 0) {
    fixed = stage.alu.per_shader_slots.value;
    const double per_spill = stage.registers.spill_slots_per_register.value;
    if (per_spill > 0)
      fixed += per_spill *
               std::max(0.0, RegisterPeak(analysis, stage) - stage.registers.file_per_thread.value);
  }
  const double slots =
      fixed + static_cast<double>(work.fetches.size()) * stage.texture.alu_slots_per_fetch.value;
  return slots / Positive(stage.alu.lanes_per_core.value);
}

double RegisterPeak(ShaderAnalysis& analysis, const StageModel& stage, const LivePoint** at) {
  // vec4-granular files count live values (FP16 packed per the model); scalar
  // files count live 32-bit components.
  const RegisterPressure& pressure = analysis.register_pressure();
  const double fp16_pack = Positive(stage.registers.fp16_per_register.value);
  double peak = 0;
  const LivePoint* point = pressure.Peak(
      [&](const LivePoint& p) {
        return stage.registers.vec4_granularity
                   ? p.vec4_fp32 + std::ceil(p.vec4_fp16 / fp16_pack)
                   : p.fp32_components + std::ceil(p.fp16_components / fp16_pack);
      },
      &peak);
  if (at) *at = point;
  return peak;
}

PipeCycles BlockCycles(ShaderAnalysis& analysis, uint32_t block, const StageModel& stage) {
  const BlockWork& work = analysis.op_counts().blocks()[block];
  PipeCycles c;
  c.alu_simple = SimpleCycles(work.alu, stage) + IssueSlotCycles(analysis, block, stage);
  c.alu_complex = ComplexCycles(work.alu, stage);
  c.alu = stage.alu.complex_issue == ComplexIssue::kShared ? c.alu_simple + c.alu_complex
                                                           : std::max(c.alu_simple, c.alu_complex);
  for (uint32_t f : work.fetches) c.tex += FetchCycles(analysis.op_counts().fetches()[f], stage);
  c.varying = work.varying_components / Positive(stage.varyings.components_per_cycle.value);
  return c;
}

GpuScore ScoreOnModel(ShaderAnalysis& analysis, const GpuModel& model, const TierBudget& budget) {
  GpuScore score;
  score.model = &model;
  score.stage = analysis.stage();
  const StageModel& stage = model.stage(analysis.stage());
  const ControlFlow& cfg = analysis.control_flow();
  const size_t n = cfg.block_count();
  std::vector<PipeCycles> blocks(n);
  std::vector<double> weights(n);
  for (uint32_t b = 0; b < n; ++b) {
    blocks[b] = BlockCycles(analysis, b, stage);
    weights[b] = blocks[b].alu + blocks[b].tex + blocks[b].varying;
  }
  auto sum = [&](const std::vector<double>& multiplicity) {
    PipeCycles out;
    out.overlap = stage.pipe_overlap.value;
    for (uint32_t b = 0; b < n; ++b) {
      const double m = multiplicity[b];
      out.alu += blocks[b].alu * m;
      out.alu_simple += blocks[b].alu_simple * m;
      out.alu_complex += blocks[b].alu_complex * m;
      out.tex += blocks[b].tex * m;
      out.varying += blocks[b].varying * m;
    }
    return out;
  };
  score.longest = sum(cfg.Longest(weights).multiplicity);
  score.shortest = sum(cfg.Shortest(weights).multiplicity);
  score.total = sum(std::vector<double>(n, 1.0));
  score.longest_exact = cfg.unknown_trip_loops() == 0;

  // ALU:TEX in the seed's terms: simple ALU ops per bilinear fetch, against the
  // model's own balance of simple-op and bilinear-fetch throughput.
  const double tex_fetches = score.longest.tex * Positive(stage.texture.bilinear_per_cycle.value);
  const PathCounts& path = analysis.profile().longest;
  const double simple_ops = path.alu.Sum().simple;
  score.alu_tex_ratio = tex_fetches > 0 ? simple_ops / tex_fetches : 0;
  const double simple_issue = stage.alu.simple_per_cycle.value * stage.alu.lanes_per_core.value *
                              (stage.alu.is_vector() ? stage.alu.vector_width.value : 1.0);
  score.balance_point = simple_issue / Positive(stage.texture.bilinear_per_cycle.value);

  const LivePoint* at = nullptr;
  const double peak = RegisterPeak(analysis, stage, &at);
  score.registers = peak;
  if (at) score.register_peak_line = at->line;
  score.register_file = stage.registers.file_per_thread.value;
  score.full_occupancy_registers = stage.registers.full_occupancy.value;
  score.spills = peak > score.register_file;
  for (const OccupancyStep& step : stage.registers.occupancy_steps) {
    score.max_threads = std::max(score.max_threads, step.threads);
    if (!score.occupancy_threads && peak <= step.max_registers)
      score.occupancy_threads = step.threads;
  }
  if (!score.occupancy_threads && !stage.registers.occupancy_steps.empty())
    score.occupancy_threads = stage.registers.occupancy_steps.back().threads;

  // Tier budget: fragment cycles available per fragment at the tier's target.
  if (analysis.stage() == Stage::kFragment) {
    BudgetCheck& b = score.budget;
    b.applies = true;
    b.width = budget.width.value;
    b.height = budget.height.value;
    b.fps = budget.fps.value;
    b.overdraw = budget.overdraw.value;
    b.coverage = budget.coverage;
    b.coverage_source = budget.coverage_source;
    const double fragments_per_second = b.width * b.height * b.coverage * b.fps * b.overdraw;
    b.available = model.cores.value * model.clock_mhz.value * 1e6 / Positive(fragments_per_second);
    b.needed = score.longest.estimated();
    b.pass = b.needed <= b.available;
    b.frame_share = b.available > 0 ? b.needed / b.available : 0;
  }
  return score;
}

double PercentOfBaseline(const GpuScore& variant, const GpuScore& baseline) {
  const double base = baseline.longest.estimated();
  return base > 0 ? 100.0 * variant.longest.estimated() / base : 0;
}

}  // namespace tierlint
