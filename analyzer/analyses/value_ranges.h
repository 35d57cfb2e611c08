// Value ranges: a forward interval analysis over the SSA values of one function,
// one closed interval per scalar component (vectors and matrices component by
// component, matrices column-major), plus a bound on each vector's Euclidean
// length so that normalize(), cross() and dot() of unit vectors stay in [-1, 1]
// where per-component intervals alone would grow (|dot(N, H)| <= |N| |H|).
//
// Why: the seed's FP16 advice ("Check your epsilons (1e-4 is OK, 1e-5 is not!)",
// "Sometimes need additional clamping due to precision overflows", slide
// "Important GPU characteristics for PBR") is about the *values* a shader can
// produce. Mesa NIR's range analysis is a sign lattice; an FP16 check needs real
// magnitudes, so this is an interval domain (Cousot & Cousot 1977, "Abstract
// interpretation: a unified lattice model...", with widening at phis so loops
// terminate); the lattice and its arithmetic are in analyses/interval.h.
//
// What is known and what is not:
// - constants are exact; image samples are in [0, 1] (UNORM) unless
//   ValueRangesOptions::assume_unorm_textures is off (float / HDR textures are
//   under-approximated by the default; the run always uses it, so no FP16
//   finding rests on a texture value being larger); uniforms, varyings and memory
//   loads are unknown (-inf, +inf) unless the user gives a range for the
//   variable (by OpName, or the member name of a uniform block member), in
//   the configuration or in a `tierlint: range(...)` comment
//   (analyses/range_annotations.h).
// - branch conditions do not narrow ranges (`if (x > 0.0) y = 1.0 / x;` still
//   sees x's full range). A loop phi that keeps growing is widened to the next
//   threshold of {0, +-1, +-65504, +-inf}: loop counters and accumulators end
//   at +inf, a decaying s *= 0.5 stays in [0, 1].
// - each bound says whether it is evidence ("known"): constants, user ranges,
//   texture samples and the fixed output range of an operation whatever its
//   input (normalize's and sin's [-1, 1], fract's [0, 1]) are; a bound that an
//   operation only clips an unknown input's range to is not (abs(x) >= 0,
//   x * x >= 0, sqrt(x) >= 0 of an unknown x say nothing about how close to 0
//   x comes), nor is any infinite bound, nor a bound computed from one. The
//   FP16 hazards report a value near 0 only when the bound that reaches 0 is
//   known, so 1.0 / abs(vX) of an unannotated varying is no evidence while
//   1.0 / max(vX, 1e-5) is (its 1e-5 is the code's own guard).
// - NaN is not tracked: 0 * inf counts as 0 in bounds, sqrt/log of negative
//   numbers use the non-negative part of the interval.
// - `fp16` mode evaluates everything as FP16 would: constants and results whose
//   magnitude is below the smallest normal (6.103515625e-05) may be 0 (flush to
//   zero), results beyond 65504 become infinite. The FP16 hazard analysis reads
//   these ranges.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "analyses/interval.h"
#include "analyses/range_annotations.h"
#include "ir/module.h"

namespace tierlint {

// The range of one SSA value.
struct ValueRange {
  // One interval per scalar component (scalars: 1; vectors: n; matrices:
  // columns * rows, column-major). Empty for values that are not numbers
  // (bools, structs, arrays, images, pointers).
  std::vector<Interval> components;
  // Upper bound on the Euclidean length of a vector value (normalize() = 1).
  double max_length = std::numeric_limits<double>::infinity();

  Interval Hull() const;  // the union of the components (empty when none)
};

struct ValueRangesOptions {
  bool assume_unorm_textures = true;  // sampled / fetched image values in [0, 1]
  bool fp16 = false;                  // evaluate as FP16 (see the header comment)
  UserRanges user_ranges;
};

class ValueRanges {
 public:
  // `spirv` (optional) is the module's words, read again only for the
  // OpMemberName of uniform block members, which the compact IR does not keep.
  ValueRanges(const ir::Module& module, const ir::Function& function, ValueRangesOptions options,
              const std::vector<uint32_t>* spirv = nullptr);

  // The range of a value defined in the function or of a constant; null for ids
  // that are neither (or that are not numbers).
  const ValueRange* Find(ir::Id id) const;
  // The component's interval; Everything() when the id is unknown or the
  // component out of range.
  Interval Component(ir::Id id, uint32_t component) const;
  // The union over all components; Everything() when the id is unknown.
  Interval HullOf(ir::Id id) const;

  const ValueRangesOptions& options() const { return options_; }
  // Passes over the function until the fixed point; false if the pass limit hit
  // first (fuzzed, irreducible input): the ranges are then not sound.
  bool converged() const { return converged_; }
  size_t passes() const { return passes_; }

 private:
  ValueRange Evaluate(const ir::Instruction& instruction);
  ValueRange EvaluateExt(const ir::Instruction& instruction);
  ValueRange EvaluatePhi(const ir::Instruction& instruction);
  ValueRange EvaluateLoad(const ir::Instruction& instruction) const;
  ValueRange EvaluateImage(const ir::Instruction& instruction) const;
  ValueRange ConstantRange(ir::Id id, int depth = 0) const;
  ValueRange UnknownOf(ir::Id type) const;
  const ValueRange& Operand(ir::Id id) const;
  std::vector<Interval> ProductOf(ir::Id a, ir::Id b, size_t n) const;
  Interval Fix(Interval v, bool is_float) const;
  void Finish(ValueRange* range, ir::Id type) const;
  bool IsNumericType(ir::Id type) const;
  bool IsFloatType(ir::Id type) const;
  ir::Id TypeOf(ir::Id id) const;
  ir::Id StripNegate(ir::Id id, bool* negated) const;
  // Shapes that bound a vector's length (normalize written out by hand).
  bool IsSquaredLengthOrMore(ir::Id x, ir::Id q, int depth = 0) const;
  bool IsLengthOrMore(ir::Id x, ir::Id l, int depth = 0) const;
  bool IsInverseLengthOrLess(ir::Id x, ir::Id s, int depth = 0) const;
  bool IsUnitVector(ir::Id id, int depth = 0) const;
  const std::pair<double, double>* UserRangeForPointer(ir::Id pointer) const;

  const ir::Module& module_;
  const ir::Function& function_;
  ValueRangesOptions options_;
  std::unordered_map<ir::Id, ValueRange> values_;
  std::unordered_map<ir::Id, ValueRange> constants_;
  std::unordered_map<ir::Id, uint32_t> phi_changes_;
  std::map<std::pair<ir::Id, uint32_t>, std::string> member_names_;
  std::unordered_map<ir::Id, ir::Id> variable_types_;  // OpVariable -> its pointer type
  bool converged_ = true;
  size_t passes_ = 0;
};

}  // namespace tierlint
