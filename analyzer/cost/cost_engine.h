// The cost engine: an architecture-neutral profile and a GPU model in, the
// machine instructions one thread issues (cost/instructions.h), cycles per pipe
// per core derived from them, the bound pipe, ALU:TEX balance, registers,
// occupancy, per-line costs and the tier budget out. One documented formula per quantity
// (docs/cost-model.md); every constant comes from the model data.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analyses/shader_analysis.h"
#include "cost/instructions.h"
#include "cost/line_costs.h"
#include "cost/pipe_cycles.h"
#include "models/gpu_model.h"

namespace tierlint {

struct BudgetCheck {
  bool applies = false;  // fragment stage only
  double needed = 0;     // cycles per fragment on the longest path
  double available = 0;  // cores * clock / (width * height * coverage * fps * overdraw)
  bool pass = true;
  double frame_share = 0;  // needed / available
  double width = 0, height = 0, fps = 0, overdraw = 0;
  double coverage = 1;          // share of the screen the shader covers
  std::string coverage_source;  // where it was declared; "" = assumed (the whole screen)
};

// What one thread issues, in the unit of the model's compiler
// (StageModel::instructions.unit): lima words, Midgard bundles, ir3 slots.
struct InstructionCounts {
  double longest = 0, shortest = 0;  // along the model's longest and shortest paths
  double total = 0;                  // all emitted code once (a rolled loop's body once)
  double complex = 0;                // SFU (transcendental) ops in all emitted code
  double fetches = 0;                // texture instructions in all emitted code
};

struct GpuScore {
  const GpuModel* model = nullptr;
  Stage stage = Stage::kFragment;
  PipeCycles longest, shortest, total;  // cycles per fragment (vertex) per core
  InstructionCounts instructions;       // per thread
  ModelLineCosts lines;                 // per source line, adding up to `total`
  bool longest_exact = true;
  double alu_tex_ratio = 0;  // simple scalar ALU ops per bilinear-equivalent fetch (longest path)
  double balance_point = 0;  // the model's (simple ops per clock) / (bilinear fetches per clock)
  double registers = 0;      // peak, in the model's register units
  double register_file = 0;  // the most one thread may use
  double full_occupancy_registers = 0;
  int occupancy_threads = 0;  // threads in flight at that register count (0 = unknown)
  int max_threads = 0;
  bool spills = false;
  ir::SourceLine register_peak_line;
  BudgetCheck budget;
  // Why the GPU cannot run the shader at all (cost/support.h), "" when it can;
  // set by the driver, which knows the input's language.
  std::string unsupported;
};

// Cycles of one block on one model (for paths and per-line heat maps).
PipeCycles BlockCycles(ShaderAnalysis& analysis, uint32_t block, const StageModel& stage);
// Cycles per core of an ALU work item and of one fetch on one model (the
// item's instructions over ThreadsPerClock).
double SimpleCycles(const AluByPrecision& alu, const StageModel& stage);
double ComplexCycles(const AluByPrecision& alu, const StageModel& stage);
double FetchCycles(const TextureFetch& fetch, const StageModel& stage);

// The instructions one thread issues for all the emitted code, every block
// once (= ScoreOnModel's instructions.total, without the rest of the score):
// what a compiler's static count is compared with.
double StaticInstructions(ShaderAnalysis& analysis, const StageModel& stage);

GpuScore ScoreOnModel(ShaderAnalysis& analysis, const GpuModel& model, const TierBudget& budget);

// Percentage of the baseline's cost on the same model (the seed's table).
double PercentOfBaseline(const GpuScore& variant, const GpuScore& baseline);

}  // namespace tierlint
