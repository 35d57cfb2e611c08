#include "analyses/fp16_hazards.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <tuple>

#include <glslang/SPIRV/GLSL.std.450.h>

#include "analyses/op_table.h"
#include "frontend/shader_source.h"
#include "ir/source_lines.h"

namespace tierlint {
namespace {

// c - x cancels when x comes within this fraction of |c| of c: well above the
// FP16 rounding step near c (2^-11 |c|), so the rounding error of x is a
// large part of the result.
constexpr double kCancellationWindow = 1e-3;
constexpr int kMaxDepth = 12;

bool IsIdentifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool IsPowerOfTwo(double v) {
  if (v == 0 || !std::isfinite(v)) return false;
  int exponent = 0;
  return std::fabs(std::frexp(v, &exponent)) == 0.5;
}

// A scalar interval that can be 0 or a value FP16 cannot invert, by evidence:
// the bound that reaches into (-6.1e-05, 6.1e-05) must be known (a guard's
// constant, a clamp, a user range), or both bounds when the interval spans 0.
// abs(x) and x * x of an unknown x are [0, +inf] with an unknown 0: no evidence.
bool NearZero(const Interval& v) {
  if (v.empty() || !v.Near(0, kFp16MinNormal)) return false;
  const bool lo_near = v.lo > -kFp16MinNormal;
  const bool hi_near = v.hi < kFp16MinNormal;
  if ((lo_near && v.LoKnown()) || (hi_near && v.HiKnown())) return true;
  return !lo_near && !hi_near && v.LoKnown() && v.HiKnown();
}

double NearZeroScore(const Interval& v) {
  return v.Contains(0) ? 2.0 : 1.0 + (kFp16MinNormal - v.MinAbs()) / kFp16MinNormal;
}

}  // namespace

const char* HazardKindName(HazardKind kind) {
  switch (kind) {
    case HazardKind::kConstantUnderflow:
      return "constant-underflow";
    case HazardKind::kConstantOverflow:
      return "constant-overflow";
    case HazardKind::kDivisorUnderflow:
      return "divisor-underflow";
    case HazardKind::kOverflow:
      return "overflow";
    case HazardKind::kCancellation:
      return "cancellation";
  }
  return "overflow";
}

Fp16Hazards::Fp16Hazards(const ir::Module& module, const ir::Function& function,
                         const ValueRanges& fp16_ranges, const ValueRanges& exact_ranges,
                         const std::string& source_text, const std::string& source_file)
    : module_(module),
      ranges_(fp16_ranges),
      exact_ranges_(exact_ranges),
      source_file_(source_file) {
  // Columns are searched in the code only: a token or number in a comment
  // (`/* tierlint: disable-line ... */`, `// 1e-5 is too small`) is no hit.
  const std::string code = BlankComments(source_text);
  size_t start = 0;
  while (start <= code.size() && !code.empty()) {
    size_t end = code.find('\n', start);
    if (end == std::string::npos) end = code.size();
    std::string line = code.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    source_lines_.push_back(std::move(line));
    if (end == code.size()) break;
    start = end + 1;
  }
  for (const ir::Block& block : function.blocks)
    for (const ir::Instruction& instruction : block.instructions)
      for (size_t i = 0; i < instruction.operands.size(); ++i)
        if (module_.def(instruction.operands[i]))
          uses_[instruction.operands[i]].push_back({&instruction, i});
  // Instructions after OpNoLine (spirv-opt's negations) take the line
  // ir/source_lines.h gives them, as in the op counts.
  const std::vector<std::vector<ir::SourceLine>> attributed = ir::AttributedLines(function);
  for (size_t b = 0; b < function.blocks.size(); ++b) {
    const auto& instructions = function.blocks[b].instructions;
    const std::vector<ir::SourceLine>& lines = attributed[b];
    for (size_t i = 0; i < instructions.size(); ++i) {
      const ir::Instruction& instruction = instructions[i];
      if (!instruction.result) continue;
      if (instruction.opcode == spv::OpExtInst && !module_.IsGlslStd450(instruction)) continue;
      CheckConstants(instruction, lines[i]);
      CheckDivisors(instruction, lines[i]);
      CheckOverflow(instruction, lines[i]);
      CheckCancellation(instruction, lines[i]);
    }
  }
  std::sort(hazards_.begin(), hazards_.end(), [](const Fp16Hazard& a, const Fp16Hazard& b) {
    return std::tie(a.file, a.line, a.kind) < std::tie(b.file, b.line, b.kind);
  });
}

size_t Fp16Hazards::Count(HazardKind kind) const {
  return static_cast<size_t>(std::count_if(hazards_.begin(), hazards_.end(),
                                           [&](const Fp16Hazard& h) { return h.kind == kind; }));
}

bool Fp16Hazards::IsFloatValue(ir::Id id) const {
  ir::Id type = 0;
  if (const ir::Instruction* d = module_.def(id))
    type = d->type;
  else if (const ir::Constant* c = module_.constant(id))
    type = c->type;
  const ir::Type* scalar = module_.ScalarType(type);
  return scalar && scalar->kind == ir::TypeKind::kFloat;
}

void Fp16Hazards::CheckConstants(const ir::Instruction& instruction, const ir::SourceLine& line) {
  if (EntryFor(module_, instruction).category != OpCategory::kArithmetic) return;
  for (uint32_t operand : instruction.operands) {
    const ir::Constant* c = module_.constant(operand);
    if (!c || c->is_spec || !IsFloatValue(operand)) continue;
    // The scalars of the constant (composites up to matrices).
    std::vector<double> scalars;
    std::vector<std::pair<const ir::Constant*, int>> stack{{c, 0}};
    while (!stack.empty() && scalars.size() < 64) {
      auto [k, depth] = stack.back();
      stack.pop_back();
      if (!k->is_composite) {
        scalars.push_back(k->value);
        continue;
      }
      if (depth > 3) continue;
      for (ir::Id part : k->constituents)
        if (const ir::Constant* p = module_.constant(part)) stack.push_back({p, depth + 1});
    }
    for (double v : scalars) {
      const double magnitude = std::fabs(v);
      if (magnitude == 0 || (magnitude >= kFp16MinNormal && magnitude <= kFp16Max)) continue;
      Fp16Hazard h;
      h.kind = magnitude < kFp16MinNormal ? HazardKind::kConstantUnderflow
                                          : HazardKind::kConstantOverflow;
      h.range = AsFp16(Interval::Point(v));
      h.relaxed = module_.IsRelaxed(instruction);
      h.instruction = instruction.result;
      h.value = operand;
      h.op = EntryFor(module_, instruction).name;
      h.constant = v;
      h.score = h.kind == HazardKind::kConstantUnderflow ? 1.0 / magnitude : magnitude;
      const double number = magnitude;
      h.column = FindColumn(line, {}, &number);
      Report(std::move(h), line);
    }
  }
}

void Fp16Hazards::CheckDivisors(const ir::Instruction& instruction, const ir::SourceLine& line) {
  const auto& ops = instruction.operands;
  ir::Id operand = 0;
  std::vector<std::string> tokens;
  bool squared_length = false;
  if (instruction.opcode == spv::OpFDiv && ops.size() >= 2) {
    operand = ops[1];
    tokens = {"/"};
  } else if ((instruction.opcode == spv::OpFMod || instruction.opcode == spv::OpFRem) &&
             ops.size() >= 2) {
    operand = ops[1];
    tokens = {"mod", "fmod", "%"};
  } else if (module_.IsGlslStd450(instruction) && !ops.empty()) {
    switch (instruction.ext_opcode) {
      case GLSLstd450InverseSqrt:
        tokens = {"inversesqrt", "rsqrt"};
        break;
      case GLSLstd450Log:
        tokens = {"log"};
        break;
      case GLSLstd450Log2:
        tokens = {"log2"};
        break;
      case GLSLstd450Normalize:
        tokens = {"normalize"};
        squared_length = true;
        break;
      case GLSLstd450Pow: {
        if (ops.size() < 2) return;
        // pow(0, e) = exp2(e * -inf) is 0 (right) for e > 0; inf or NaN
        // otherwise. An exponent of unknown range (an unannotated uniform
        // shininess) is no evidence that it is ever <= 0.
        const Interval exponent = ranges_.HullOf(ops[1]);
        if (exponent.empty() || !exponent.LoKnown() || exponent.lo > 0) return;
        tokens = {"pow"};
        break;
      }
      default:
        return;
    }
    operand = ops[0];
  } else {
    return;
  }
  if (!IsFloatValue(operand)) return;
  const ValueRange* range = ranges_.Find(operand);
  if (!range || range->components.empty()) return;
  Interval worst = Interval::Empty();
  // The divisor's exact (FP32) range: a hazard of FP16 is a divisor that stays
  // away from 0 in exact arithmetic (the code's guard holds) and reaches 0 only
  // because FP16 flushes the guard. One whose exact range already holds 0
  // (normalize(texture2D(n, uv).rgb * 2.0 - 1.0): each component in [-1, 1],
  // the squared length in [0, 3] by intervals although a normal map's decoded
  // vector has length near 1; pow(max(0.0, x), e)) is not about FP16, and
  // intervals cannot tell a real 0 there from their own over-approximation.
  const ValueRange* exact = exact_ranges_.Find(operand);
  auto exact_component = [&](size_t i) {
    if (!exact || exact->components.empty()) return Interval::Everything();
    return exact
        ->components[exact->components.size() == 1 ? 0 : std::min(i, exact->components.size() - 1)];
  };
  if (squared_length) {
    // The implied rsq sees dot(v, v); nothing is known when no component is.
    bool known = false;
    Interval sum = Interval::Point(0), exact_sum = Interval::Point(0);
    for (size_t i = 0; i < range->components.size(); ++i) {
      const Interval& c = range->components[i];
      known = known || !c.unknown();
      sum = AsFp16(Add(sum, AsFp16(Square(c))));
      exact_sum = Add(exact_sum, Square(exact_component(i)));
    }
    if (!known || !NearZero(sum) || exact_sum.empty() || exact_sum.Contains(0)) return;
    worst = sum;
  } else {
    for (size_t i = 0; i < range->components.size(); ++i) {
      const Interval& c = range->components[i];
      const Interval e = exact_component(i);
      if (NearZero(c) && !e.empty() && !e.Contains(0)) worst = Hull(worst, c);
    }
    if (worst.empty()) return;
  }
  Fp16Hazard h;
  h.kind = HazardKind::kDivisorUnderflow;
  h.range = worst;
  h.relaxed = module_.IsRelaxed(instruction);
  h.instruction = instruction.result;
  h.value = operand;
  h.op = EntryFor(module_, instruction).name;
  h.score = NearZeroScore(worst);
  h.column = FindColumn(line, tokens, nullptr);
  Report(std::move(h), line);
}

void Fp16Hazards::CheckOverflow(const ir::Instruction& instruction, const ir::SourceLine& line) {
  const OpCostEntry& entry = EntryFor(module_, instruction);
  if (entry.category != OpCategory::kArithmetic || !IsFloatValue(instruction.result)) return;
  const ValueRange* result = ranges_.Find(instruction.result);
  if (!result || result->components.empty()) return;
  Interval worst = Interval::Empty();
  for (const Interval& c : result->components) {
    if (c.empty()) return;
    if (c.MaxAbs() > kFp16Max && (worst.empty() || c.MaxAbs() > worst.MaxAbs())) worst = c;
  }
  if (worst.empty()) return;
  // Only where the overflow starts: every operand is a finite FP16 value.
  for (uint32_t operand : instruction.operands) {
    if (!module_.def(operand) && !module_.constant(operand)) continue;  // literals, types
    const ValueRange* r = ranges_.Find(operand);
    if (!r || r->components.empty()) return;
    for (const Interval& c : r->components)
      if (c.empty() || c.MaxAbs() > kFp16Max) return;
  }
  std::vector<std::string> tokens;
  switch (instruction.opcode) {
    case spv::OpFDiv:
      tokens = {"/"};
      break;
    case spv::OpFMul:
    case spv::OpVectorTimesScalar:
    case spv::OpMatrixTimesScalar:
    case spv::OpMatrixTimesVector:
    case spv::OpVectorTimesMatrix:
    case spv::OpMatrixTimesMatrix:
    case spv::OpDot:
      tokens = {"*", "dot"};
      break;
    case spv::OpFAdd:
      tokens = {"+"};
      break;
    case spv::OpFSub:
      tokens = {"-"};
      break;
    default:
      if (instruction.opcode == spv::OpExtInst && instruction.ext_opcode == GLSLstd450Fma)
        tokens = {"fma", "*"};
      else
        tokens = {entry.name};
  }
  Fp16Hazard h;
  h.kind = HazardKind::kOverflow;
  h.range = worst;
  h.relaxed = module_.IsRelaxed(instruction);
  h.instruction = instruction.result;
  h.value = instruction.result;
  h.op = entry.name;
  h.score = worst.MaxAbs();
  h.column = FindColumn(line, tokens, nullptr);
  Report(std::move(h), line);
}

uint32_t Fp16Hazards::WidthOf(ir::Id id) const {
  if (const ir::Instruction* d = module_.def(id)) return module_.ComponentCount(d->type);
  if (const ir::Constant* c = module_.constant(id)) return module_.ComponentCount(c->type);
  return 1;
}

std::optional<double> Fp16Hazards::ConstantComponent(ir::Id id, uint32_t component,
                                                     int depth) const {
  const ir::Constant* c = module_.constant(id);
  if (!c || c->is_spec || depth > 3) return std::nullopt;
  if (!c->is_composite) return c->value;  // a scalar, or a null vector
  for (ir::Id part : c->constituents) {
    const uint32_t width =
        module_.ComponentCount(module_.constant(part) ? module_.constant(part)->type : 0);
    if (component < width) return ConstantComponent(part, component, depth + 1);
    component -= width;
  }
  return std::nullopt;
}

// Whether component `component` of a value carries rounding error from
// arithmetic, as opposed to being an exact input moved, negated, swizzled,
// min / max'ed or scaled by a power of two.
bool Fp16Hazards::IsRounded(ir::Id id, uint32_t component, int depth) const {
  if (module_.constant(id)) return false;
  const ir::Instruction* d = module_.def(id);
  if (!d) return false;  // a global variable or parameter: an input
  if (depth > kMaxDepth || component >= 64) return true;
  // Memoized (linear time on wide composites); a cycle through a phi counts as
  // exact until its other operands say otherwise.
  const uint64_t key = (static_cast<uint64_t>(id) << 6) | component;
  auto memo = rounded_.find(key);
  if (memo != rounded_.end()) return memo->second;
  rounded_[key] = false;
  const bool rounded = ComputeRounded(*d, component, depth);
  rounded_[key] = rounded;
  return rounded;
}

bool Fp16Hazards::ComputeRounded(const ir::Instruction& instruction, uint32_t component,
                                 int depth) const {
  const auto& ops = instruction.operands;
  // The component of an operand that feeds `component` of a component-wise op.
  auto sub = [&](ir::Id operand) { return WidthOf(operand) == 1 ? 0u : component; };
  auto rounded = [&](ir::Id operand, uint32_t c) { return IsRounded(operand, c, depth + 1); };
  auto any_rounded = [&](size_t first, size_t last, size_t step) {
    for (size_t i = first; i < ops.size() && i < last; i += step)
      if (rounded(ops[i], sub(ops[i]))) return true;
    return false;
  };
  auto pow2 = [&](ir::Id operand) {
    const std::optional<double> c = ConstantComponent(operand, sub(operand));
    return c && IsPowerOfTwo(*c);
  };
  // The op adds no rounding of its own: the component is as rounded as its inputs.
  if (EntryFor(module_, instruction).adds_no_rounding) return any_rounded(0, ops.size(), 1);
  switch (instruction.opcode) {
    case spv::OpLoad:
    case spv::OpUndef:
    case spv::OpImageSampleImplicitLod:
    case spv::OpImageSampleExplicitLod:
    case spv::OpImageSampleProjImplicitLod:
    case spv::OpImageSampleProjExplicitLod:
    case spv::OpImageFetch:
    case spv::OpImageGather:
      return false;
    case spv::OpCompositeExtract: {
      if (ops.size() < 2) return true;
      const ir::Type* source = module_.type(module_.def(ops[0]) ? module_.def(ops[0])->type : 0);
      if (!source) return rounded(ops[0], 0);
      if (source->kind == ir::TypeKind::kVector && ops.size() == 2) return rounded(ops[0], ops[1]);
      if (source->kind == ir::TypeKind::kMatrix && ops.size() == 2)
        return rounded(ops[0], ops[1] * module_.ComponentCount(source->element) + component);
      return rounded(ops[0], 0);
    }
    case spv::OpVectorShuffle: {
      if (ops.size() < 2 || component + 2 >= ops.size()) return true;
      const uint32_t index = ops[component + 2];
      if (index == 0xffffffffu) return false;
      const uint32_t na = WidthOf(ops[0]);
      return index < na ? rounded(ops[0], index) : rounded(ops[1], index - na);
    }
    case spv::OpCompositeConstruct: {
      uint32_t c = component;
      for (ir::Id part : ops) {
        const uint32_t width = WidthOf(part);
        if (c < width) return rounded(part, c);
        c -= width;
      }
      return true;
    }
    case spv::OpSelect:
      return any_rounded(1, 3, 1);
    case spv::OpPhi:
      for (size_t i = 0; i < ops.size(); i += 2)
        if (rounded(ops[i], component)) return true;
      return false;
    case spv::OpFMul:
    case spv::OpVectorTimesScalar:
      // Scaling by a power of two is exact.
      if (ops.size() < 2) return true;
      if (pow2(ops[1])) return rounded(ops[0], sub(ops[0]));
      if (pow2(ops[0])) return rounded(ops[1], sub(ops[1]));
      return true;
    default:
      return true;
  }
}

// Whether the value reaches a divisor (FDiv's, mod's, or the operand of
// inversesqrt, log, log2, normalize or pow's base) through products, moves and
// guards, where an error in it is magnified (GGX: a2 / (pi d d)).
bool Fp16Hazards::FeedsDivisor(ir::Id id, int depth) const {
  if (depth > 8) return false;
  auto it = uses_.find(id);
  if (it == uses_.end()) return false;
  for (const auto& [use, index] : it->second) {
    const spv::Op op = use->opcode;
    if ((op == spv::OpFDiv || op == spv::OpFMod || op == spv::OpFRem) && index == 1) return true;
    if (module_.IsGlslStd450(*use)) {
      switch (use->ext_opcode) {
        case GLSLstd450InverseSqrt:
        case GLSLstd450Log:
        case GLSLstd450Log2:
        case GLSLstd450Normalize:
          return true;
        case GLSLstd450Pow: {
          // As a base only when the exponent can be <= 0 (pow(0, e > 0) = 0).
          const Interval exponent =
              use->operands.size() > 1 ? ranges_.HullOf(use->operands[1]) : Interval();
          if (index == 0 && (exponent.empty() || exponent.lo <= 0)) return true;
          break;
        }
        default:
          break;
      }
    }
    // An absolute error survives additions: 1 - NoH^2 + a^2 still carries it.
    const bool through = EntryFor(module_, *use).carries_error;
    if (through && use->result && use->result != id && FeedsDivisor(use->result, depth + 1))
      return true;
  }
  return false;
}

void Fp16Hazards::CheckCancellation(const ir::Instruction& instruction,
                                    const ir::SourceLine& line) {
  if (!IsFloatValue(instruction.result)) return;
  const auto& ops = instruction.operands;
  const ValueRange* result = ranges_.Find(instruction.result);
  if (!result || result->components.empty()) return;
  const uint32_t n = static_cast<uint32_t>(result->components.size());
  auto component_of = [&](ir::Id id, uint32_t i) {
    const ValueRange* r = ranges_.Find(id);
    if (!r || r->components.empty()) return Interval::Everything();
    return r
        ->components[r->components.size() == 1 ? 0 : std::min<size_t>(i, r->components.size() - 1)];
  };
  auto sub = [&](ir::Id id, uint32_t i) { return WidthOf(id) == 1 ? 0u : i; };
  // result = c + t per component: the constant c, the term t, and whether t
  // carries rounding error.
  ir::Id constant = 0;
  double sign = 1;  // x - k: c = -k
  std::vector<Interval> term(n);
  std::vector<bool> rounded(n, false);
  std::vector<std::string> tokens;
  if ((instruction.opcode == spv::OpFAdd || instruction.opcode == spv::OpFSub) && ops.size() >= 2) {
    const bool sub_op = instruction.opcode == spv::OpFSub;
    size_t side;
    if (module_.constant(ops[0]) && !module_.constant(ops[1])) {
      side = 1;  // k + x, k - x = k + (-x)
    } else if (module_.constant(ops[1]) && !module_.constant(ops[0])) {
      side = 0;  // x + k, x - k = x + (-k)
      if (sub_op) sign = -1;
    } else {
      return;
    }
    constant = ops[1 - side];
    for (uint32_t i = 0; i < n; ++i) {
      const Interval x = component_of(ops[side], i);
      term[i] = sub_op && side == 1 ? Negate(x) : x;
      rounded[i] = IsRounded(ops[side], sub(ops[side], i));
    }
    tokens = {sub_op ? "-" : "+"};
  } else if (module_.IsGlslStd450(instruction) && instruction.ext_opcode == GLSLstd450Fma &&
             ops.size() >= 3 && module_.constant(ops[2]) && !module_.constant(ops[0])) {
    constant = ops[2];
    // The product, as a square when both factors are one value (fma(-x, x, 1)).
    auto strip = [&](ir::Id id, bool* negated) {
      *negated = false;
      for (int depth = 0; depth < 8; ++depth) {
        const ir::Instruction* d = module_.def(id);
        if (!d || d->opcode != spv::OpFNegate || d->operands.empty()) break;
        id = d->operands[0];
        *negated = !*negated;
      }
      return id;
    };
    bool neg_a = false, neg_b = false;
    const ir::Id a = strip(ops[0], &neg_a), b = strip(ops[1], &neg_b);
    for (uint32_t i = 0; i < n; ++i) {
      if (a == b) {
        const Interval square = Square(component_of(a, i));
        term[i] = neg_a != neg_b ? Negate(square) : square;
      } else {
        term[i] = Mul(component_of(ops[0], i), component_of(ops[1], i));
      }
      // A product rounds unless a factor is a power of two.
      const std::optional<double> ka = ConstantComponent(ops[0], sub(ops[0], i));
      const std::optional<double> kb = ConstantComponent(ops[1], sub(ops[1], i));
      rounded[i] = IsRounded(ops[0], sub(ops[0], i)) || IsRounded(ops[1], sub(ops[1], i)) ||
                   !((ka && IsPowerOfTwo(*ka)) || (kb && IsPowerOfTwo(*kb)));
    }
    tokens = {"-", "+", "fma"};
  } else {
    return;
  }
  double best_score = -1;
  Fp16Hazard h;
  for (uint32_t i = 0; i < n; ++i) {
    const std::optional<double> k = ConstantComponent(constant, sub(constant, i));
    if (!rounded[i] || !k || *k == 0) continue;
    const double c = sign * *k;
    const Interval& t = term[i];
    if (t.empty() || t.unknown()) continue;
    const double target = -c;  // t = -c cancels
    const double distance =
        t.Contains(target) ? 0.0 : std::min(std::fabs(t.lo - target), std::fabs(t.hi - target));
    const double window = kCancellationWindow * std::fabs(c);
    if (distance > window) continue;
    const double score = 1.0 - distance / window;
    if (score <= best_score) continue;
    best_score = score;
    h.range = result->components[i];
    h.constant = c;
    h.score = score;
  }
  if (best_score < 0) return;
  h.kind = HazardKind::kCancellation;
  h.relaxed = module_.IsRelaxed(instruction);
  h.instruction = instruction.result;
  h.value = instruction.result;
  h.op = EntryFor(module_, instruction).name;
  h.feeds_divisor = FeedsDivisor(instruction.result);
  if (h.feeds_divisor) h.score += 1;  // the dedupe keeps the one that matters
  const double number = std::fabs(h.constant);
  h.column = FindColumn(line, {}, &number);
  if (!h.column) h.column = FindColumn(line, tokens, nullptr);
  Report(std::move(h), line);
}

void Fp16Hazards::Report(Fp16Hazard hazard, const ir::SourceLine& line) {
  auto file = module_.strings.find(line.file);
  hazard.file = file == module_.strings.end() ? std::string() : file->second;
  hazard.line = line.line;
  for (Fp16Hazard& existing : hazards_) {
    if (existing.kind != hazard.kind || existing.line != hazard.line ||
        existing.file != hazard.file)
      continue;
    const uint32_t occurrences = existing.occurrences + 1;
    const bool relaxed = existing.relaxed || hazard.relaxed;
    const bool feeds_divisor = existing.feeds_divisor || hazard.feeds_divisor;
    if (hazard.score > existing.score) existing = std::move(hazard);
    existing.occurrences = occurrences;
    existing.relaxed = relaxed;
    existing.feeds_divisor = feeds_divisor;
    return;
  }
  hazards_.push_back(std::move(hazard));
}

uint32_t Fp16Hazards::FindColumn(const ir::SourceLine& line, const std::vector<std::string>& tokens,
                                 const double* number) const {
  if (source_lines_.empty() || line.line == 0 || line.line > source_lines_.size()) return 0;
  if (!source_file_.empty()) {
    auto file = module_.strings.find(line.file);
    if (file == module_.strings.end() || file->second != source_file_) return 0;
  }
  const std::string& text = source_lines_[line.line - 1];
  if (number) {
    // Numeric literals on the line whose value is the constant (as a float).
    for (size_t i = 0; i < text.size(); ++i) {
      const bool starts = std::isdigit(static_cast<unsigned char>(text[i])) ||
                          (text[i] == '.' && i + 1 < text.size() &&
                           std::isdigit(static_cast<unsigned char>(text[i + 1])));
      if (!starts || (i > 0 && (IsIdentifierChar(text[i - 1]) || text[i - 1] == '.'))) continue;
      char* end = nullptr;
      const double v = std::strtod(text.c_str() + i, &end);
      const size_t length = static_cast<size_t>(end - (text.c_str() + i));
      if (static_cast<float>(v) == static_cast<float>(*number)) return static_cast<uint32_t>(i + 1);
      if (length > 0) i += length - 1;
    }
    return 0;
  }
  for (const std::string& token : tokens) {
    if (token.empty()) continue;
    if (IsIdentifierChar(token[0])) {
      // A function: its call, not a variable that contains the name (`power`).
      const size_t pos = FindCallColumn(text, token);
      if (pos != std::string::npos) return static_cast<uint32_t>(pos + 1);
      continue;
    }
    const size_t pos = text.find(token);
    if (pos != std::string::npos) return static_cast<uint32_t>(pos + 1);
  }
  return 0;
}

}  // namespace tierlint
