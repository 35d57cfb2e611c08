// The rule registry: the one list of the rules. Adding a rule is its file
// under rules/, one line in TIERLINT_RULES below (sorted by id;
// scripts/new-rule.py inserts it) and its fixture tests/rules/<id>.frag. The
// list both declares each rule's factory and builds AllRules(), so no header
// repeats it. An explicit list rather than self-registering static objects: the
// linker drops the object file of a static library that nothing references,
// and the rule in it.
#include <cmath>
#include <cstdio>

#include "rules/rules.h"

// RULE(factory) for every rule, sorted by id: `Rule factory();` is defined in
// rules/<id>.cpp.
#define TIERLINT_RULES(RULE)         \
  RULE(AluTexImbalanceRule)          \
  RULE(ComplexOpPressureRule)        \
  RULE(CubeLodExpensiveRule)         \
  RULE(CubeLodUnsupportedRule)       \
  RULE(DependentTextureReadRule)     \
  RULE(EsslVersionUnsupportedRule)   \
  RULE(Fp16CancellationRule)         \
  RULE(Fp16ConstantOverflowRule)     \
  RULE(Fp16ConstantUnderflowRule)    \
  RULE(Fp16DivisorUnderflowRule)     \
  RULE(Fp16IntermediateOverflowRule) \
  RULE(HighpOnFp16OnlyPipeRule)      \
  RULE(PerPixelLodRule)              \
  RULE(PerVertexCandidateRule)       \
  RULE(PowGammaConversionRule)       \
  RULE(RegisterFileOverflowRule)     \
  RULE(RegisterPressureRule)         \
  RULE(RegisterSpillRule)            \
  RULE(TierBudgetExceededRule)       \
  RULE(UnusedSuppressionRule)        \
  RULE(VectorLaneUnderuseRule)       \
  RULE(VectorLanesWastedRule)

namespace tierlint {

#define TIERLINT_DECLARE_RULE(factory) Rule factory();
TIERLINT_RULES(TIERLINT_DECLARE_RULE)
#undef TIERLINT_DECLARE_RULE

const std::vector<Rule>& AllRules() {
#define TIERLINT_CALL_RULE(factory) factory(),
  static const auto* rules = new std::vector<Rule>{TIERLINT_RULES(TIERLINT_CALL_RULE)};
#undef TIERLINT_CALL_RULE
  return *rules;
}

// What is reported about inputs that could not be analyzed (rules/<id>.cpp),
// sorted by id: documented like the rules, but no lint rules (rule.h).
RuleInfo CompileErrorInfo();

const std::vector<RuleInfo>& InputErrorRules() {
  static const auto* infos = new std::vector<RuleInfo>{CompileErrorInfo()};
  return *infos;
}

std::string FormatNumber(double value) {
  char buffer[64];
  if (std::fabs(value - std::round(value)) < 1e-9 || std::fabs(value) >= 100)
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
