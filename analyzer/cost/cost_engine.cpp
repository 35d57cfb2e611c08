#include "cost/cost_engine.h"

#include <algorithm>
#include <cmath>

#include "cost/instructions.h"

namespace tierlint {
namespace {

double Positive(double v) { return v > 0 ? v : 1.0; }

// A block's arithmetic issue per thread and its cycles per core, from one
// BlockAluIssue (the cycles' ALU part is the issue over the threads per clock).
struct BlockCost {
  AluIssue issue;
  PipeCycles cycles;
};

BlockCost CostOfBlock(ShaderAnalysis& analysis, uint32_t block, const StageModel& stage) {
  const BlockWork& work = analysis.op_counts().blocks()[block];
  BlockCost out;
  out.issue = BlockAluIssue(analysis, block, stage);
  // The arithmetic pipe's cycles are the thread's instructions over the threads
  // the core issues per clock; the texture and varying units have throughputs
  // of their own.
  const double threads = ThreadsPerClock(stage);
  PipeCycles& c = out.cycles;
  c.alu_simple = out.issue.simple / threads;
  c.alu_complex = out.issue.complex / threads;
  c.alu_latency = out.issue.latency / threads;
  c.alu = out.issue.alu / threads;
  for (uint32_t f : work.fetches) c.tex += FetchCycles(analysis.op_counts().fetches()[f], stage);
  c.varying = work.varying_components / Positive(stage.varyings.components_per_cycle.value);
  return out;
}

}  // namespace

double SimpleCycles(const AluByPrecision& alu, const StageModel& stage) {
  return SimpleInstructions(alu, stage) / ThreadsPerClock(stage);
}

double ComplexCycles(const AluByPrecision& alu, const StageModel& stage) {
  return ComplexInstructions(alu, stage) / ThreadsPerClock(stage);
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

PipeCycles BlockCycles(ShaderAnalysis& analysis, uint32_t block, const StageModel& stage) {
  return CostOfBlock(analysis, block, stage).cycles;
}

double StaticInstructions(ShaderAnalysis& analysis, const StageModel& stage) {
  const double threads = ThreadsPerClock(stage);
  PipeCycles per_thread;
  per_thread.overlap = stage.pipe_overlap.value;
  for (uint32_t b = 0; b < analysis.control_flow().block_count(); ++b) {
    const BlockCost cost = CostOfBlock(analysis, b, stage);
    const PipeCycles& c = cost.cycles;
    per_thread.alu += cost.issue.alu;
    per_thread.tex += c.tex * threads;
    per_thread.varying += c.varying * threads;
  }
  return PathInstructions(per_thread, stage);
}

GpuScore ScoreOnModel(ShaderAnalysis& analysis, const GpuModel& model, const TierBudget& budget) {
  GpuScore score;
  score.model = &model;
  score.stage = analysis.stage();
  const StageModel& stage = model.stage(analysis.stage());
  const ControlFlow& cfg = analysis.control_flow();
  const size_t n = cfg.block_count();
  std::vector<PipeCycles> blocks(n);
  std::vector<double> weights(n), alu_issue(n);
  for (uint32_t b = 0; b < n; ++b) {
    const BlockCost cost = CostOfBlock(analysis, b, stage);
    alu_issue[b] = cost.issue.alu;
    blocks[b] = cost.cycles;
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
      out.alu_latency += blocks[b].alu_latency * m;
      out.tex += blocks[b].tex * m;
      out.varying += blocks[b].varying * m;
    }
    return out;
  };
  const std::vector<double> all_code(n, 1.0);
  const std::vector<double> longest = cfg.Longest(weights).multiplicity;
  const std::vector<double> shortest = cfg.Shortest(weights).multiplicity;
  score.longest = sum(longest);
  score.shortest = sum(shortest);
  score.total = sum(all_code);
  // The same paths in the compiler's unit: the per-core cycles times the
  // threads a core issues per clock, translated by the family's packing.
  const double threads = ThreadsPerClock(stage);
  auto instructions = [&](const std::vector<double>& multiplicity, const PipeCycles& cycles) {
    PipeCycles per_thread = cycles;
    per_thread.alu = 0;
    for (uint32_t b = 0; b < n; ++b) per_thread.alu += alu_issue[b] * multiplicity[b];
    per_thread.tex *= threads;
    per_thread.varying *= threads;
    return PathInstructions(per_thread, stage);
  };
  score.instructions.longest = instructions(longest, score.longest);
  score.instructions.shortest = instructions(shortest, score.shortest);
  score.instructions.total = instructions(all_code, score.total);
  const PathCounts all = analysis.op_counts().Sum(all_code);
  score.instructions.complex = ComplexOps(all.alu, stage);
  score.instructions.fetches = all.tex_total;
  score.lines = LineCostsOnModel(analysis, stage, score.total, score.instructions.total);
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
