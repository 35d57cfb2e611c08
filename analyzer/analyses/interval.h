// The interval lattice of the value-range analysis (analyses/value_ranges.h):
// closed intervals of the extended reals, each bound marked as evidence or not,
// and the arithmetic of the GLSL operations on them.
//
// Conventions every function here follows:
// - Bounds are extended reals: 0 * inf counts as 0, and a sum that would be NaN
//   (inf - inf) is the widest bound (-inf for a lower, +inf for an upper one).
//   NaN is not tracked: sqrt and log of negative numbers use the interval's
//   non-negative part.
// - Any empty operand gives an empty result.
// - A result bound is known (evidence, see value_ranges.h) when the operand
//   bounds it is computed from are; a tie between two candidates is known when
//   either is; a product with a known exact 0 factor is a known 0; a bound that
//   an operation only clips an unknown input to (abs(x) >= 0) is not known.
#pragma once

#include <cmath>
#include <initializer_list>
#include <limits>

namespace tierlint {

constexpr double kFp16MinNormal = 6.103515625e-05;  // 2^-14
constexpr double kFp16Max = 65504.0;

// A closed interval [lo, hi] of reals extended with +-inf; lo > hi is empty
// (a value not reached yet, e.g. a loop's back edge before the first pass).
struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  // Whether the bound is evidence (see the header comment); read through
  // LoKnown() / HiKnown(), which count infinite bounds as unknown.
  bool lo_known = true;
  bool hi_known = true;

  static Interval Everything() { return {}; }
  static Interval Empty() {
    return {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  }
  static Interval Point(double v) { return {v, v}; }

  bool empty() const { return lo > hi; }
  bool unknown() const;  // (-inf, +inf): nothing is known
  bool LoKnown() const { return lo_known && std::isfinite(lo); }
  bool HiKnown() const { return hi_known && std::isfinite(hi); }
  bool Contains(double v) const { return lo <= v && v <= hi; }
  // Intersects the open interval (-epsilon, +epsilon).
  bool Near(double center, double epsilon) const;
  double MaxAbs() const;  // largest magnitude; 0 when empty
  double MinAbs() const;  // smallest magnitude (0 when the interval contains 0)
  // Equal bounds and equal knowledge of them (the fixed point needs both).
  bool operator==(const Interval& other) const;
  bool operator!=(const Interval& other) const { return !(*this == other); }
};

// [lo, hi] with the given knowledge of each bound.
Interval MakeInterval(double lo, bool lo_known, double hi, bool hi_known);
bool BothBoundsKnown(const Interval& a);
bool AnyEmpty(std::initializer_list<Interval> intervals);

// Bound arithmetic on extended reals: an upper bound's sum (+inf where a + b
// is NaN) and a bound's product (0 * inf = 0).
double UpperBoundSum(double a, double b);
double BoundProduct(double a, double b);

// The lattice: the smallest interval holding both, and the common part.
Interval Hull(const Interval& a, const Interval& b);
Interval Intersect(const Interval& a, const Interval& b);

// Arithmetic.
Interval Add(const Interval& a, const Interval& b);
Interval Sub(const Interval& a, const Interval& b);
Interval Negate(const Interval& a);
Interval Mul(const Interval& a, const Interval& b);
Interval Square(const Interval& a);      // x * x of one value: never negative
Interval Reciprocal(const Interval& a);  // 1 / x; unbounded where x can be 0
Interval Div(const Interval& a, const Interval& b);
Interval Mod(const Interval& x, const Interval& y);  // GLSL mod(): the sign of y
Interval Rem(const Interval& x, const Interval& y);  // OpFRem: the sign of x

// Built-in functions.
// f applied to both bounds, for a non-decreasing f (floor, exp, atan, ...).
Interval Monotone(const Interval& a, double (*f)(double));
Interval Abs(const Interval& a);
Interval Min(const Interval& a, const Interval& b);
Interval Max(const Interval& a, const Interval& b);
Interval NonNegativePart(const Interval& a);  // clipped to [0, +inf)
Interval Sqrt(const Interval& a);
Interval Log2(const Interval& a);  // log2(0) = -inf
Interval Exp2(const Interval& a);
Interval Pow(const Interval& x, const Interval& y);  // exp2(y * log2(x)), x < 0 undefined
Interval Fract(const Interval& a);
Interval Sign(const Interval& a);
// f (asin, acos) of the interval clipped to [-1, 1]; `decreasing` for acos.
Interval Clamp11(double (*f)(double), const Interval& a, bool decreasing);
// One component of normalize(v) from the same component of v: its sign.
Interval NormalizedComponent(const Interval& a);

// The interval as FP16 would hold it (flush to zero below the smallest normal,
// overflow to infinity beyond 65504).
Interval AsFp16(const Interval& a);

}  // namespace tierlint
