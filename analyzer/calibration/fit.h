// Fitting stage-model numbers to reference data: the model quantities the
// calibration compares (shared with the report so both agree) and a small,
// explainable search. Only numbers the model format already documents are
// fitted, plus the documented complex_issue choice (shared / parallel); a
// number is fitted only when enough training shaders exercise it.
//
// The search: coordinate descent over one number at a time, each tried on a
// grid of factors 2^(k/4), k = -8..8, of its current value (fractions on a
// 0.05 grid, counts on {1, 2, 4}), within the schema's bounds and within
// `max_factor` of the documented value, until a sweep
// changes nothing; values are then rounded to two significant digits and any
// change that does not lower the objective by `min_gain` is undone.
// Objective: mean |ln(model / reference)| over the training shaders (a
// log-ratio so that a 2x over- and a 2x under-estimate weigh the same).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calibration/targets.h"
#include "cost/cost_engine.h"

namespace tierlint {

// The model's pipes on the code the compiler emits, per core: every block
// once. Short constant-trip loops are unrolled by the front end as Mesa unrolls
// them; a loop left rolled counts its body once, as shader-db's static counts do.
PipeCycles StaticPipeCycles(ShaderAnalysis& analysis, const StageModel& stage);
// The cycles to compare with a reference cycle proxy.
double PredictCycles(ShaderAnalysis& analysis, const StageModel& stage, CyclesMeasure measure,
                     CycleUnits units);
// The profile of that emitted code (op counts by kind, for counts and for
// deciding what a sample exercises).
PathCounts StaticCounts(ShaderAnalysis& analysis);
// The stage as a compiler that ignores relaxed precision runs it (see
// RelaxedPrecision): the FP16 rate set to the FP32 rate, one value per register.
StageModel AsCompiled(const StageModel& stage, const RelaxedPrecision& relaxed);
GpuModel AsCompiled(const GpuModel& model, const RelaxedPrecision& relaxed);
// The model's register estimate, at most the register file (the rest spills).
double PredictRegisters(ShaderAnalysis& analysis, const GpuModel& model, const TierBudget& budget);

struct FitSample {
  ShaderAnalysis* analysis = nullptr;
  double reference_cycles = 0;  // <= 0: not used for cycles
  std::optional<double> reference_registers;
};

struct FitOptions {
  CyclesMeasure measure = CyclesMeasure::kAlu;
  CycleUnits units = CycleUnits::kPerThread;
  std::vector<std::string> only;  // keys to consider (empty: all)
  // Training shaders a number must move by 2% or more (when doubled or halved)
  // to be fitted: at least this many and at least a tenth of them.
  size_t min_exercising = 5;
  double min_gain = 0.01;  // relative objective gain a change must bring to stay
  // A fitted number stays within [start / max_factor, start x max_factor]: the
  // documented value is a prior the data may correct, not replace wholesale.
  double max_factor = 4;
  // Compare as AsCompiled does; the FP16 numbers it overrides are then not
  // fitted, and an FP16 rate keeps its ratio to a fitted FP32 rate
  // (StageFit::derived).
  RelaxedPrecision relaxed;
};

struct FittedValue {
  std::string key;      // "alu.simple_per_cycle", "alu.complex_cycles.rsq", "pipe_overlap"...
  std::string pointer;  // JSON pointer below the stage: "/alu/complex_cycles/rsq"
  double before = 0, after = 0;
  std::string before_text, after_text;  // a documented choice (complex_issue): its values
  size_t exercising = 0;                // training shaders that use it
  std::vector<std::string> tied;        // keys set to the same value
};

struct SkippedValue {
  std::string key;
  std::string why;
};

struct StageFit {
  StageModel stage;  // the fitted stage
  std::vector<FittedValue> changed;
  std::vector<FittedValue> derived;  // moved along with a fitted number, not fitted
  std::vector<SkippedValue> skipped;
  size_t cycle_samples = 0, register_samples = 0;
  size_t cycle_samples_spilled = 0;  // left out of the cycles by the caller (it spilled)
  double cycles_objective_before = 0, cycles_objective_after = 0;
  double registers_objective_before = 0, registers_objective_after = 0;
};

// The keys the fit knows, in the order it tries them.
std::vector<std::string> FitParameterKeys();

// Fits `model`'s stage `stage` to the samples (their analyses must be of that stage).
StageFit FitStage(const GpuModel& model, Stage stage, const TierBudget& budget,
                  const std::vector<FitSample>& samples, const FitOptions& options);

}  // namespace tierlint
