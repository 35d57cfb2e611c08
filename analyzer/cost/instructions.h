// Machine instructions per thread: the profile of a shader translated into
// what one thread issues on a GPU, in the unit its compiler reports (lima's
// instruction words, Midgard's bundles, ir3's instruction slots, an estimated
// issue slot elsewhere; the model's "instructions" block names it). Cycles per
// core are derived from these (cost/cost_engine.h): a core issues
// alu.lanes_per_core threads per clock.
#pragma once

#include "analyses/shader_analysis.h"
#include "cost/pipe_cycles.h"
#include "models/gpu_model.h"

namespace tierlint {

// The threads one core issues per clock (alu.lanes_per_core; 1 when the model
// gives none): instructions per thread / this = cycles per core.
double ThreadsPerClock(const StageModel& stage);

// What the arithmetic pipe issues for one thread, in instructions.
struct AluIssue {
  double simple = 0;   // simple ops over the issue rate, plus the per-shader and per-fetch slots
  double latency = 0;  // of `simple`, the nops a dependent chain longer than the work adds
  double complex = 0;  // complex ops, each complex_cycles[kind] / complex_per_cycle
  double alu = 0;      // simple + complex (shared issue) or the larger (their own slot)
};

// Simple and complex instructions of a work item (a block's, a line's) for one
// thread: vector instructions on vec4 pipes, scalar ops on scalar ones, over
// the model's rate at each precision; dead components dropped where the
// model's compiler drops them.
double SimpleInstructions(const AluByPrecision& alu, const StageModel& stage);
double ComplexInstructions(const AluByPrecision& alu, const StageModel& stage);
// The complex (SFU) ops one thread issues for `alu`: scalar transcendental ops
// without those of dead components where the compiler drops them (ir3 `cat4`).
double ComplexOps(const AluByPrecision& alu, const StageModel& stage);
// The register peak in the model's units (vec4 or scalar registers, FP16
// packed per registers.fp16_per_register), at least registers.minimum; `at`,
// when given, is set to the program point of the peak (null when the shader
// has none).
double RegisterPeak(ShaderAnalysis& analysis, const StageModel& stage,
                    const LivePoint** at = nullptr);
// Issue slots of a block beside its arithmetic: the per-shader slots and the
// spill code (entry block), each fetch's slots in the ALU stream, and where
// the model charges them, the indexed uniform moves and the complex ops' own
// slots in that stream.
double IssueSlots(ShaderAnalysis& analysis, uint32_t block, const StageModel& stage);
AluIssue BlockAluIssue(ShaderAnalysis& analysis, uint32_t block, const StageModel& stage);

// The instructions one thread issues along a path, from the path's pipes in
// per-thread units (alu = its AluIssue.alu; tex and varying = their per-core
// cycles x ThreadsPerClock): the arithmetic issue on kIssueSlots families; on
// kWords ones (a lima word holds varying, texture and ALU stages at once) the
// estimate over all pipes.
double PathInstructions(const PipeCycles& per_thread, const StageModel& stage);

}  // namespace tierlint
