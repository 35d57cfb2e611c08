// The rule registry: one line per rule, sorted by id.
#include <cmath>
#include <cstdio>

#include "rules/rules.h"

namespace tierlint {

const std::vector<Rule>& AllRules() {
  static const auto* rules = new std::vector<Rule>{
      AluTexImbalanceRule(),      ComplexOpPressureRule(),        CubeLodExpensiveRule(),
      CubeLodUnsupportedRule(),   DependentTextureReadRule(),     EsslVersionUnsupportedRule(),
      Fp16CancellationRule(),     Fp16ConstantOverflowRule(),     Fp16ConstantUnderflowRule(),
      Fp16DivisorUnderflowRule(), Fp16IntermediateOverflowRule(), HighpOnFp16OnlyPipeRule(),
      PerPixelLodRule(),          PerVertexCandidateRule(),       PowGammaConversionRule(),
      RegisterFileOverflowRule(), RegisterPressureRule(),         RegisterSpillRule(),
      TierBudgetExceededRule(),   UnusedSuppressionRule(),        VectorLaneUnderuseRule(),
      VectorLanesWastedRule(),
  };
  return *rules;
}

std::string FormatNumber(double value) {
  char buffer[64];
  if (std::fabs(value - std::round(value)) < 1e-9)
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
  else if (std::fabs(value) >= 100)
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
  else
    std::snprintf(buffer, sizeof buffer, "%.1f", value);
  return buffer;
}

ir::SourceLine HottestLine(ShaderAnalysis& analysis,
                           const std::function<double(const LineCounts&)>& weight) {
  ir::SourceLine best;
  double best_value = 0;
  for (const auto& [key, line] : analysis.op_counts().lines()) {
    const double value = weight(line);
    if (key.line == 0 || value <= best_value) continue;
    best_value = value;
    best.line = key.line;
    best.file = 0;
    for (const auto& [id, name] : analysis.module().strings)
      if (name == key.file) best.file = id;
  }
  if (best.line == 0 && !analysis.entry().blocks.empty() &&
      !analysis.entry().blocks.front().instructions.empty())
    best = analysis.entry().blocks.front().instructions.front().line;
  return best;
}

}  // namespace tierlint
