// Which reference statistic stands for which tierlint quantity, per compiler
// family (lima, midgard, ir3, malioc). This is about what compilers print, not
// about GPUs: which targets calibrate which GPU model is data in the model file
// ("calibration.reference_targets", GpuModel::calibration_targets).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "calibration/reference.h"
#include "core/result.h"

namespace tierlint {

// What a compiler makes of relaxed (mediump) precision on a target, when it
// ignores what the model says: relaxed work issued at the FP32 rate, relaxed
// values kept one per full register. tierlint is then compared as the compiler
// runs the code, and those FP16 numbers are not calibrated by it.
struct RelaxedPrecision {
  bool fp32_rate = false;
  bool full_registers = false;
  std::string why;
  bool any() const { return fp32_rate || full_registers; }
};

// The model quantity a cycle proxy is compared with.
enum class CyclesMeasure {
  kEstimate,  // the model's estimate over all pipes (the word stream holds every stage: Utgard)
  kAlu,       // the arithmetic pipe only (issue-slot counts that do not see texture throughput)
};
// What one reference cycle means.
enum class CycleUnits {
  kPerThread,  // issue slots of one thread (shader-db): the model's instructions per thread
  kPerCore,    // cycles per thread per core (malioc): the model's own unit
};

const char* CyclesMeasureName(CyclesMeasure measure);  // "estimate", "alu"
const char* CycleUnitsName(CycleUnits units);          // "thread", "core"
// What a cycle proxy is compared with: "instructions" (per thread, any
// measure: the model's translation decides), else the measure's name.
const char* ComparedQuantityName(CyclesMeasure measure, CycleUnits units);

// How one target's statistics map onto tierlint's numbers. An empty column
// name means the compiler prints no such statistic.
struct ReferenceProfile {
  std::string family;  // lima, midgard, ir3, malioc
  std::string cycles;  // the cycle proxy column
  std::string cycles_why;
  CyclesMeasure measure = CyclesMeasure::kAlu;
  CycleUnits units = CycleUnits::kPerThread;
  // Register estimate = sum of weight x column (ir3: full + half / 2).
  std::vector<std::pair<std::string, double>> registers;
  std::string registers_why;
  std::string complex;       // scalar complex-op count column
  std::string texture;       // texture-instruction count column
  std::string occupancy;     // threads/waves column
  double occupancy_max = 0;  // its full-occupancy value
  std::string spills;        // > 0 when the compiler spilled
  RelaxedPrecision relaxed;
  std::vector<std::string> not_printed;  // quantities this compiler does not report
};

// The profile of a target ("lima-pp", "midgard-t760", "ir3-a330", a malioc core).
// `cycles_override` (--proxy) replaces the cycle proxy column.
Result<ReferenceProfile> ProfileForTarget(const std::string& target, ReferenceFormat format,
                                          const std::string& cycles_override = "");

}  // namespace tierlint
