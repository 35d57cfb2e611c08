// Per-source-line cycles of one GPU model, estimated from the whole shader's
// cycles. The report gives, per source line, only architecture-neutral counts
// (profile.lines: scalar simple ops, complex ops, vector instructions, texture
// fetches) and, per model, the cycles of all the emitted code
// (gpus[].cycles.total); the HTML report's heat map needs the cycles of each
// line on each model, so they are shared out here.
#pragma once

#include <vector>

namespace tierlint {

// What one source line issues, as profile.lines counts it.
struct LineWork {
  double simple = 0;               // scalar simple ALU ops
  double complex = 0;              // complex ALU ops (transcendentals, ...)
  double vector_instructions = 0;  // vector ALU instructions
  double tex = 0;                  // texture fetches
};

// The model's cycles of the whole shader's emitted code (gpus[].cycles.total).
struct PipeTotals {
  double alu = 0;
  double alu_simple = 0;
  double alu_complex = 0;
  double tex = 0;
};

struct LineCycles {
  std::vector<double> alu, tex;  // one entry per line, in the order given
  // Cycles no line can take: a total with no weight on any line.
  double unattributed_alu = 0, unattributed_tex = 0;
};

// Shares the model's totals among the lines in proportion to the work each
// line issues:
//   simple_i  = total.alu_simple  * w_i / sum(w), w = vector instructions on
//               vec4 and wide-vector ALUs (`vector_alu`: what they issue),
//               scalar simple ops on the others (and the other count when the
//               preferred one is 0 on every line)
//   complex_i = total.alu_complex * c_i / sum(c), c = complex ops
//   alu_i     = total.alu * (simple_i + complex_i) / (total.alu_simple + total.alu_complex)
//               (= simple_i + complex_i where complex ops share the issue slot;
//               scaled down where they have their own slot and total.alu is the
//               larger of the two)
//   tex_i     = total.tex * t_i / sum(t), t = fetches
// so sum(alu_i) + unattributed_alu = total.alu and sum(tex_i) +
// unattributed_tex = total.tex: the heat map adds up to the report's totals.
// What it cannot see per line: FP16 vs FP32 issue rates, unfused multiply-adds,
// the cycles of each complex op kind, and the cube / dependent / LOD
// multipliers of each fetch; a line is exact when its ops cost what the
// shader's average op costs on that model.
LineCycles DistributeCyclesOverLines(const std::vector<LineWork>& lines, const PipeTotals& total,
                                     bool vector_alu);

}  // namespace tierlint
