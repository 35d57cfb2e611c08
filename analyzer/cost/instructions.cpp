#include "cost/instructions.h"

#include <algorithm>
#include <cmath>

#include "analyses/dependent_chains.h"
#include "analyses/indexed_uniform_reads.h"

namespace tierlint {
namespace {

double Positive(double v) { return v > 0 ? v : 1.0; }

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

}  // namespace

double ThreadsPerClock(const StageModel& stage) { return Positive(stage.alu.lanes_per_core.value); }

double SimpleInstructions(const AluByPrecision& alu, const StageModel& stage) {
  double issued_total = 0;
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
    // One-lane instructions fill the scalar units of a VLIW word beside the
    // vector ones (or ride in a vector unit's spare lanes), so they issue at
    // their own, denser rate; every precision alike (a scalar unit packs no
    // FP16 pair).
    const double single_rate = stage.alu.single_lane_per_cycle.value;
    const double single = stage.alu.is_vector() && single_rate > 0 ? work.single_lane_vector : 0;
    issued_total += (issued - single) / Positive(SimpleRate(static_cast<Precision>(p), stage)) +
                    single / Positive(single_rate);
  }
  return issued_total;
}

double ComplexOps(const AluByPrecision& alu, const StageModel& stage) {
  const AluWork sum = alu.Sum();
  double ops = sum.complex_total();
  // Complex ops are scalar on every pipe: a dead component's is never issued
  // where the compiler drops dead components.
  if (stage.alu.removes_dead_lanes)
    for (double dead : sum.dead_complex) ops -= dead;
  return ops;
}

double ComplexInstructions(const AluByPrecision& alu, const StageModel& stage) {
  const AluWork sum = alu.Sum();
  const bool drop = stage.alu.removes_dead_lanes;
  double issued = 0;
  for (size_t k = 0; k < kComplexOpCount; ++k)
    issued +=
        (sum.complex[k] - (drop ? sum.dead_complex[k] : 0)) * stage.alu.complex_cycles[k].value;
  return issued / Positive(stage.alu.complex_per_cycle.value);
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
  // A compiler that reserves registers for the output write reports them even
  // for a shader with nothing live.
  return std::max(peak, stage.registers.minimum.value);
}

double IssueSlots(ShaderAnalysis& analysis, uint32_t block, const StageModel& stage) {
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
  fixed += static_cast<double>(work.fetches.size()) * stage.texture.alu_slots_per_fetch.value;
  // In-order issue streams that carry more than the arithmetic (ir3): the
  // address-register moves of indexed uniforms and the complex ops' own slots.
  if (stage.alu.indexed_uniform_slots.value > 0)
    fixed += stage.alu.indexed_uniform_slots.value *
             IndexedUniformComponents(analysis.module(), analysis.entry().blocks[block]);
  if (stage.alu.complex_issue_slots.value > 0)
    fixed += stage.alu.complex_issue_slots.value * ComplexOps(work.alu, stage);
  return fixed;
}

AluIssue BlockAluIssue(ShaderAnalysis& analysis, uint32_t block, const StageModel& stage) {
  const BlockWork& work = analysis.op_counts().blocks()[block];
  AluIssue issue;
  issue.simple = SimpleInstructions(work.alu, stage) + IssueSlots(analysis, block, stage);
  // Without interlocks a block takes at least its longest dependent chain:
  // the delays independent work does not fill are nops.
  const ChainDelays delays{stage.alu.dependent_alu_slots.value,
                           stage.alu.dependent_sync_slots.value};
  if (delays.alu_to_alu > 0 || delays.alu_to_sync > 0) {
    const double chain = LongestDependentChain(analysis.module(), analysis.entry().blocks[block],
                                               delays, analysis.stage() == Stage::kFragment);
    issue.latency = std::max(0.0, chain - issue.simple);
    issue.simple += issue.latency;
  }
  issue.complex = ComplexInstructions(work.alu, stage);
  issue.alu = stage.alu.complex_issue == ComplexIssue::kShared
                  ? issue.simple + issue.complex
                  : std::max(issue.simple, issue.complex);
  return issue;
}

double PathInstructions(const PipeCycles& per_thread, const StageModel& stage) {
  return stage.instructions.translation == InstructionTranslation::kWords ? per_thread.estimated()
                                                                          : per_thread.alu;
}

}  // namespace tierlint
