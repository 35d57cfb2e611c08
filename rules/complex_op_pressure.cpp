// complex-op-pressure: transcendental ops (RCP, RSQ, EXP, LOG, SIN...) are the
// expensive ones: PowerVR G6x00 issues one per cycle beside many simple ops, and
// elsewhere each one is latency.
#include <glslang/SPIRV/GLSL.std.450.h>

#include "rules/rules.h"

namespace tierlint {
namespace {

// Advice for the ops that are there: the GGX remark answers a specular
// pow(NoH, shininess) (normalized Blinn-Phong: RCP + LOG + EXP), not a gamma
// pow(c, 2.2), nor exp2/log2 written out, nor a shader of divisions or rsqs.
std::string Advice(ShaderAnalysis& analysis, const AluWork& longest) {
  auto count = [&](ComplexOp op) { return longest.complex[static_cast<size_t>(op)]; };
  if (count(ComplexOp::kExp) + count(ComplexOp::kLog) > 0) {
    const ir::Module& module = analysis.module();
    bool gamma_pow = false, other_pow = false;
    for (const ir::Block& block : analysis.entry().blocks)
      for (const ir::Instruction& instruction : block.instructions) {
        if (!module.IsGlslStd450(instruction) || instruction.ext_opcode != GLSLstd450Pow) continue;
        (IsGammaPow(module, instruction) ? gamma_pow : other_pow) = true;
      }
    if (other_pow) return "exp/log (pow) are avoidable: GGX needs only one shared RCP";
    if (gamma_pow) return "the gamma pow() is avoidable: gamma 2.0 (x*x, sqrt) or sRGB";
    return "exp/log are avoidable: fit the curve with a polynomial or a lookup";
  }
  const double divisions = count(ComplexOp::kRcp);
  const double roots = count(ComplexOp::kRsq) + count(ComplexOp::kSqrt);
  const double trig = count(ComplexOp::kSinCos);
  if (divisions >= roots && divisions >= trig) return "share one division between terms";
  if (roots >= trig) return "normalize each vector once and reuse its length";
  return "move sin/cos to the vertex shader or a lookup";
}

}  // namespace

Rule ComplexOpPressureRule() {
  Rule rule;
  rule.info.id = "complex-op-pressure";
  rule.info.summary = "complex (transcendental) ops take a large share of ALU cycles";
  rule.info.default_severity = Severity::kWarning;
  rule.info.what_it_flags =
      "A shader whose complex ops (rcp, rsq, sqrt, exp, log, sin/cos) take more than "
      "`share_percent` of its ALU cycles on a model, counted on the longest path.";
  rule.info.why =
      "The seed's \"Simple vs Complex op\" slide: PowerVR G6x00 \"can do many ops / cycle, but "
      "only 1 complex!\"; on most other architectures a complex op means latency. GGX needs one "
      "complex op (RCP) whose cost is shared with the other terms of the BRDF, while normalized "
      "Blinn-Phong needs several (RCP, EXP, LOG).";
  rule.info.example = "float spec = (n + 2.0) / (2.0 * PI) * pow(NoH, n);   // RCP + LOG + EXP";
  rule.info.instead =
      "Share one division among the BRDF terms (the seed's final specular: \"just 1 "
      "division\"), replace pow with multiplications where the exponent is small and constant, "
      "and avoid exp2 in approximations (the seed's environment BRDF refit).";
  rule.info.models_affected =
      "Every model; most pronounced where complex ops share the issue slot (G6x30, G6x50).";
  rule.info.options = {{"share_percent", 25, "complex share of ALU cycles that is reported"},
                       {"min_complex_ops", 4, "fewer complex ops than this are never reported"}};
  rule.check = [](RuleContext& ctx) {
    const AluWork longest = ctx.analysis().profile().longest.alu.Sum();
    if (longest.complex_total() < ctx.option("min_complex_ops")) return;
    const ir::SourceLine where = HottestLine(
        ctx.analysis(), [](const LineCounts& l) { return l.alu.Sum().complex_total(); });
    std::string breakdown;
    for (size_t k = 0; k < kComplexOpCount; ++k)
      if (longest.complex[k] > 0)
        breakdown += std::string(breakdown.empty() ? "" : ", ") +
                     ComplexOpName(static_cast<ComplexOp>(k)) + " " +
                     FormatNumber(longest.complex[k]);
    const std::string message =
        "complex ops dominate the ALU time; " + Advice(ctx.analysis(), longest);
    for (const GpuScore& score : ctx.scores()) {
      if (score.longest.alu <= 0) continue;
      const double share = 100.0 * score.longest.alu_complex / score.longest.alu;
      if (share < ctx.option("share_percent")) continue;
      ctx.Report(
          ctx.Locate(where), message, score.model,
          FormatNumber(longest.complex_total()) + " complex ops (" + breakdown + ") take " +
              FormatNumber(share) + "% of " + FormatNumber(score.longest.alu) + " ALU cycles",
          Json{{"complex_ops", Number(longest.complex_total())}, {"share_percent", Number(share)}});
    }
  };
  return rule;
}

}  // namespace tierlint
