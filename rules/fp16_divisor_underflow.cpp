// fp16-divisor-underflow: a divisor (rsq / log operand, normalize length) that
// can be 0 at FP16 although the code floors it (max(x, 1e-5)).
// Reads ShaderAnalysis::fp16_hazards() through CheckFp16Hazards (rules/helpers.cpp):
// a hazard applies to a model when its value runs at FP16 there (FP16-only
// pipes: every float; FP16* and FP32-FP16 pipes: relaxed values; FP32, FP20: none).
#include "rules/rules.h"

namespace tierlint {
namespace {

// What the hazardous value is, by the operation that needs it away from 0.
std::string DivisorPhrase(const std::string& op) {
  if (op == "inversesqrt") return "the operand of inversesqrt()";
  if (op == "normalize") return "the squared length inside normalize()";
  if (op == "log" || op == "log2") return "the operand of " + op + "()";
  if (op == "mod" || op == "fmod") return "the divisor of mod()";
  if (op == "pow") return "the base of pow() with an exponent <= 0";
  return "the divisor of this " + Fp16OpPhrase(op.empty() ? "fdiv" : op);
}

}  // namespace

Rule Fp16DivisorUnderflowRule() {
  Rule rule;
  rule.info.id = "fp16-divisor-underflow";
  rule.info.summary =
      "divisor (or rsq/log operand) that can be 0 at FP16 although the code guards it";
  rule.info.default_severity = Severity::kWarning;
  rule.info.what_it_flags =
      "The divisor of a division, the operand of inversesqrt / log / log2, the squared length "
      "inside normalize, the divisor of mod, and the base of pow with an exponent that can be <= "
      "0, when the value's FP16 range reaches into (-6.1e-05, 6.1e-05): for instance max(x, 1e-5), "
      "which flushes to max(x, 0) at FP16. max(x, 1e-4) is not reported. Values of unknown range "
      "(a varying or uniform without a `// tierlint: range(NAME, LO, HI)` annotation) give no "
      "evidence and are not reported, nor are values whose only 0 comes from them (abs(x), x * x, "
      "sqrt(x) of such an x: [0, +inf] says nothing about how close to 0 x comes); the code's own "
      "too-small guard on them, max(abs(x), 1e-5), is.";
  rule.info.why =
      "The seed's slide \"Important GPU characteristics for PBR\": \"PBS is more prone to "
      "artifacts @ low precision\", \"Check your epsilons (1e-4 is OK, 1e-5 is not!)\". A divisor "
      "that reaches 0 gives inf, and a BRDF term that is inf or NaN shows as black or white pixels "
      "at grazing angles, on the device only.";
  rule.info.example =
      "float d = max(NoV * NoL, 1e-5);  // 0 at fp16\nfloat spec = D * F / (4.0 * d);";
  rule.info.instead =
      "Floor divisors at 1e-4 or more (shaders/fp16/epsilon_1e4.frag), or clamp the quotient (the "
      "seed's shipping code clamps specular to [0, 100]).";
  rule.info.models_affected = kFp16ModelsAffected;
  rule.check = [](RuleContext& ctx) {
    CheckFp16Hazards(ctx, HazardKind::kDivisorUnderflow, [](const Fp16Hazard& h) {
      return DivisorPhrase(h.op) + " can be 0 at fp16; floor it at 1e-4 or more";
    });
  };
  return rule;
}

}  // namespace tierlint
