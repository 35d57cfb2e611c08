#include "cost/line_costs.h"

#include <algorithm>

namespace tierlint {

LineCycles DistributeCyclesOverLines(const std::vector<LineWork>& lines, const PipeTotals& total,
                                     bool vector_alu) {
  const size_t n = lines.size();
  std::vector<double> simple_w(n), complex_w(n), tex_w(n);
  double simple_sum = 0, complex_sum = 0, tex_sum = 0;
  for (size_t i = 0; i < n; ++i) {
    simple_w[i] = vector_alu ? lines[i].vector_instructions : lines[i].simple;
    complex_w[i] = lines[i].complex;
    tex_w[i] = lines[i].tex;
    simple_sum += simple_w[i];
    complex_sum += complex_w[i];
    tex_sum += tex_w[i];
  }
  if (simple_sum <= 0) {  // no line has the preferred count: fall back to the other
    simple_sum = 0;
    for (size_t i = 0; i < n; ++i) {
      simple_w[i] = vector_alu ? lines[i].simple : lines[i].vector_instructions;
      simple_sum += simple_w[i];
    }
  }
  const double issued = total.alu_simple + total.alu_complex;
  const double alu_scale = issued > 0 ? total.alu / issued : 0;
  LineCycles out;
  out.alu.assign(n, 0);
  out.tex.assign(n, 0);
  double simple_taken = 0, complex_taken = 0;
  for (size_t i = 0; i < n; ++i) {
    const double s = simple_sum > 0 ? total.alu_simple * simple_w[i] / simple_sum : 0;
    const double c = complex_sum > 0 ? total.alu_complex * complex_w[i] / complex_sum : 0;
    simple_taken += s;
    complex_taken += c;
    out.alu[i] = (s + c) * alu_scale;
    out.tex[i] = tex_sum > 0 ? total.tex * tex_w[i] / tex_sum : 0;
  }
  out.unattributed_alu = std::max(0.0, (issued - simple_taken - complex_taken) * alu_scale);
  out.unattributed_tex = tex_sum > 0 ? 0 : total.tex;
  return out;
}

}  // namespace tierlint
