#include "calibration/targets.h"

namespace tierlint {

const char* CyclesMeasureName(CyclesMeasure measure) {
  return measure == CyclesMeasure::kEstimate ? "estimate" : "alu";
}

const char* CycleUnitsName(CycleUnits units) {
  return units == CycleUnits::kPerThread ? "thread" : "core";
}

const char* ComparedQuantityName(CyclesMeasure measure, CycleUnits units) {
  return units == CycleUnits::kPerThread ? "instructions" : CyclesMeasureName(measure);
}

namespace {

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

Result<ReferenceProfile> ProfileForTarget(const std::string& target, ReferenceFormat format,
                                          const std::string& cycles_override) {
  ReferenceProfile p;
  if (format == ReferenceFormat::kMaliocJson) {
    p.family = "malioc";
    p.cycles = "total_cycles";
    p.cycles_why =
        "malioc's total cycles of the bound pipeline, per thread per core: the vendor tool's own "
        "estimate over every pipe, compared with tierlint's estimate";
    p.measure = CyclesMeasure::kEstimate;
    p.units = CycleUnits::kPerCore;
    p.registers = {{"work_registers_used", 1.0}};
    p.registers_why = "work registers as malioc reports them";
    p.texture = "total_cycles.texture";
    p.occupancy = "thread_occupancy";
    p.occupancy_max = 100;
    p.spills = "has_stack_spilling";
    p.not_printed = {"complex-op count"};
  } else if (StartsWith(target, "lima-")) {
    p.family = "lima";
    p.cycles = "inst";
    p.cycles_why =
        "scheduled instruction words: the PP and the GP issue one word per clock, and a word "
        "holds the varying, texture and ALU stages together, so the word count is the time of "
        "the whole shader: the model's instruction words (its `words` translation: the estimate "
        "over "
        "all pipes per thread)";
    p.measure = CyclesMeasure::kEstimate;
    p.units = CycleUnits::kPerThread;
    if (target == "lima-pp") {
      p.registers = {{"pp_regs", 1.0}};
      p.registers_why = "the highest vec4 register used + 1 (6 = the whole file)";
    }
    p.spills = "spills";
    p.not_printed = {"complex-op count", "texture count", "occupancy"};
  } else if (StartsWith(target, "midgard-")) {
    p.family = "midgard";
    p.cycles = "bundles";
    p.cycles_why =
        "VLIW bundles, the closest proxy of arithmetic cycles; an issue count that does not see "
        "the texture unit's throughput: the model's bundles (its `issue_slots` translation: the "
        "arithmetic pipe per thread)";
    p.measure = CyclesMeasure::kAlu;
    p.units = CycleUnits::kPerThread;
    p.registers = {{"registers", 1.0}};
    p.registers_why = "work registers (vec4)";
    p.occupancy = "threads";
    p.occupancy_max = 4;
    p.spills = "spills";
    // Registers do pack: relaxed values in full registers doubles the error.
    p.relaxed.fp32_rate = true;
    p.relaxed.why =
        "Mesa 22.3's Midgard back end issues relaxed code at the FP32 rate: on shared/calibration "
        "it takes as many bundles per vector op as highp code (least squares: 0.60 against "
        "0.64); registers do pack";
    p.not_printed = {"complex-op count", "texture count"};
  } else if (StartsWith(target, "ir3-")) {
    p.family = "ir3";
    p.cycles = "inst";
    p.cycles_why =
        "issue slots including nops and (rpt) repeats: a3xx/a4xx have no ALU interlocks, so the "
        "nops the scheduler inserts are slots the wave really waits; non_nops would count work "
        "only and hide latency that a mostly-dependent shader pays. An issue count that does "
        "not see the texture unit's throughput: the model's slots (its `issue_slots` translation: "
        "the "
        "arithmetic pipe per thread)";
    p.measure = CyclesMeasure::kAlu;
    p.units = CycleUnits::kPerThread;
    p.registers = {{"full", 1.0}, {"half", 0.5}};
    p.registers_why =
        "the highest full and half vec4 register + 1, a half register counted as half a full one";
    p.complex = "cat4";
    p.texture = "cat5";
    p.occupancy = "waves";
    p.occupancy_max = 16;
    p.spills = "stp";
    p.relaxed.fp32_rate = true;
    p.relaxed.full_registers = true;
    p.relaxed.why =
        "Mesa 22.3's ir3 does not lower mediump to 16 bits on a3xx/a4xx: half <= 1 on every "
        "shader of shared/calibration";
  } else {
    return Error{"no statistics profile for target '" + target +
                 "': shader-db targets start with lima-, midgard- or ir3-"};
  }
  if (!cycles_override.empty()) {
    p.cycles = cycles_override;
    p.cycles_why = "chosen with --proxy";
  }
  return p;
}

}  // namespace tierlint
