// Per-source-line costs of one GPU model (gpus[].lines): what each line's own
// ops cost there, computed from them, so the HTML heat map and the editor show
// a model's numbers instead of sharing out its totals.
#pragma once

#include <string>
#include <vector>

#include "analyses/shader_analysis.h"
#include "cost/pipe_cycles.h"
#include "models/gpu_model.h"

namespace tierlint {

struct ModelLineCost {
  std::string file;  // as the report's profile.lines names it ("" = the main file)
  uint32_t line = 0;
  double instructions = 0;  // per thread, in the model's unit (StageModel::instructions)
  double alu = 0, tex = 0;  // cycles per core of the ALU and texture pipes
};

struct ModelLineCosts {
  std::vector<ModelLineCost> lines;  // profile.lines' order; only lines that cost something
  // What no line issues: per-shader slots, the varying pipe, a line-less op;
  // the lines plus these equal gpus[].instructions.total and cycles.total.
  double unattributed_instructions = 0, unattributed_alu = 0, unattributed_tex = 0;
};

// Each line's static code (every op once, as cycles.total counts it) on the
// model:
//   alu_i  = (simple_i + complex_i + fetch slots_i) / ThreadsPerClock, scaled
//            by total.alu / (total.alu_simple + total.alu_complex) where
//            complex ops have their own slot (the larger of two pipes is not
//            a sum of lines);
//   tex_i  = the cycles of the line's fetches, each with its own multipliers;
//   instructions_i = alu_i x ThreadsPerClock on issue-slot families; on word
//            families the line's share of the words, (alu_i + tex_i) x
//            total_instructions / (total.alu + total.tex + total.varying).
ModelLineCosts LineCostsOnModel(ShaderAnalysis& analysis, const StageModel& stage,
                                const PipeCycles& total, double total_instructions);

}  // namespace tierlint
