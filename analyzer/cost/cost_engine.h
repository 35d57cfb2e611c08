// The cost engine: an architecture-neutral profile and a GPU model in, cycles
// per pipe, the bound pipe, ALU:TEX balance, registers, occupancy and the tier
// budget out. One documented formula per quantity (docs/cost-model.md); every
// constant comes from the model data.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analyses/shader_analysis.h"
#include "models/gpu_model.h"

namespace tierlint {

struct PipeCycles {
  double alu = 0;  // arithmetic: simple + complex (shared issue) or max (parallel slot)
  double alu_simple = 0;
  double alu_complex = 0;
  double tex = 0;               // texture unit
  double varying = 0;           // interpolation / load-store
  double overlap = 1;           // the model's pipe_overlap
  double bound_cycles() const;  // the slowest pipe
  // The estimate: the slowest pipe plus the part of the others that does not
  // overlap with it: max + (1 - overlap) * (alu + tex + varying - max).
  double estimated() const;
  const char* bound() const;  // "alu", "tex" or "varying"
};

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

struct GpuScore {
  const GpuModel* model = nullptr;
  Stage stage = Stage::kFragment;
  PipeCycles longest, shortest, total;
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
// Cycles of an ALU work item and of one fetch on one model.
double SimpleCycles(const AluByPrecision& alu, const StageModel& stage);
double ComplexCycles(const AluByPrecision& alu, const StageModel& stage);
double FetchCycles(const TextureFetch& fetch, const StageModel& stage);
// ALU-pipe cycles per core of the issue slots a block takes beside its ALU
// work: the model's per-shader slots and spill code (entry block) and each
// fetch's slots in the ALU stream; part of BlockCycles' alu_simple.
double IssueSlotCycles(ShaderAnalysis& analysis, uint32_t block, const StageModel& stage);
// The register peak in the model's units (vec4 or scalar registers, FP16
// packed per registers.fp16_per_register); `at`, when given, is set to the
// program point of the peak (null when the shader has none).
double RegisterPeak(ShaderAnalysis& analysis, const StageModel& stage,
                    const LivePoint** at = nullptr);

GpuScore ScoreOnModel(ShaderAnalysis& analysis, const GpuModel& model, const TierBudget& budget);

// Percentage of the baseline's cost on the same model (the seed's table).
double PercentOfBaseline(const GpuScore& variant, const GpuScore& baseline);

}  // namespace tierlint
