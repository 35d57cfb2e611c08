#include "analyses/interval.h"

#include <algorithm>

namespace tierlint {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double LowerBoundSum(double a, double b) {
  const double s = a + b;
  return std::isnan(s) ? -kInf : s;
}

// A bound chosen between two candidates, with its knowledge: the winner's, or
// either's on a tie (the same number is justified by the known one).
struct Bound {
  double value;
  bool known;
};
Bound Lower(Bound a, Bound b) {
  if (a.value == b.value) return {a.value, a.known || b.known};
  return a.value < b.value ? a : b;
}
Bound Upper(Bound a, Bound b) {
  if (a.value == b.value) return {a.value, a.known || b.known};
  return a.value > b.value ? a : b;
}
Interval FromBounds(Bound lo, Bound hi) {
  return MakeInterval(lo.value, lo.known, hi.value, hi.known);
}
Bound LoOf(const Interval& a) { return {a.lo, a.LoKnown()}; }
Bound HiOf(const Interval& a) { return {a.hi, a.HiKnown()}; }

}  // namespace

double UpperBoundSum(double a, double b) {
  const double s = a + b;
  return std::isnan(s) ? kInf : s;  // NOLINT(bugprone-narrowing-conversions): double to double
}
double BoundProduct(double a, double b) { return (a == 0 || b == 0) ? 0.0 : a * b; }

// An interval with explicit knowledge of each bound.
Interval MakeInterval(double lo, bool lo_known, double hi, bool hi_known) {
  Interval r{lo, hi};
  r.lo_known = lo_known;
  r.hi_known = hi_known;
  return r;
}

bool BothBoundsKnown(const Interval& a) { return a.LoKnown() && a.HiKnown(); }

bool AnyEmpty(std::initializer_list<Interval> intervals) {
  for (const Interval& i : intervals)
    if (i.empty()) return true;
  return false;
}

Interval Monotone(const Interval& a, double (*f)(double)) {
  if (a.empty()) return a;
  return MakeInterval(f(a.lo), a.LoKnown(), f(a.hi), a.HiKnown());
}

Interval Abs(const Interval& a) {
  if (a.empty() || a.lo >= 0) return a;
  if (a.hi <= 0) return Negate(a);
  // The 0 is only where the input's range crosses 0: as known as that range.
  return FromBounds({0.0, BothBoundsKnown(a)}, Upper({-a.lo, a.LoKnown()}, HiOf(a)));
}

Interval Min(const Interval& a, const Interval& b) {
  if (AnyEmpty({a, b})) return Interval::Empty();
  return FromBounds(Lower(LoOf(a), LoOf(b)), Lower(HiOf(a), HiOf(b)));
}

Interval Max(const Interval& a, const Interval& b) {
  if (AnyEmpty({a, b})) return Interval::Empty();
  return FromBounds(Upper(LoOf(a), LoOf(b)), Upper(HiOf(a), HiOf(b)));
}

// Clipping to [0, +inf): a bound raised to 0 is as known as the bound was.
Interval NonNegativePart(const Interval& a) {
  if (a.empty()) return a;
  return MakeInterval(std::max(a.lo, 0.0), a.LoKnown(), std::max(a.hi, 0.0), a.HiKnown());
}

Interval Sqrt(const Interval& a) {
  if (a.empty()) return a;
  const Interval p = NonNegativePart(a);
  return MakeInterval(std::sqrt(p.lo), p.LoKnown(), std::sqrt(p.hi), p.HiKnown());
}

Interval Log2(const Interval& a) {
  if (a.empty()) return a;
  const Interval p = NonNegativePart(a);
  return MakeInterval(std::log2(p.lo), p.LoKnown(), std::log2(p.hi),
                      p.HiKnown());  // log2(0) = -inf
}

Interval Exp2(const Interval& a) {
  if (a.empty()) return a;
  return MakeInterval(std::exp2(a.lo), a.LoKnown(), std::exp2(a.hi), a.HiKnown());
}

Interval Pow(const Interval& x, const Interval& y) {
  if (AnyEmpty({x, y})) return Interval::Empty();
  if (y.lo == y.hi) {
    if (y.lo == 1) return x;
    if (y.lo == 2) return Square(x);
    if (y.lo == 0) return Interval::Point(1);
  }
  // pow(x, y) = exp2(y * log2(x)), undefined for x < 0.
  return Exp2(Mul(y, Log2(x)));
}

Interval Fract(const Interval& a) {
  if (a.empty()) return a;
  if (std::isfinite(a.lo) && std::isfinite(a.hi) && std::floor(a.lo) == std::floor(a.hi))
    return {a.lo - std::floor(a.lo), a.hi - std::floor(a.lo)};
  return {0.0, 1.0};
}

Interval Sign(const Interval& a) {
  if (a.empty()) return a;
  if (a.lo > 0) return Interval::Point(1);
  if (a.hi < 0) return Interval::Point(-1);
  return {a.lo >= 0 ? 0.0 : -1.0, a.hi <= 0 ? 0.0 : 1.0};
}

Interval Clamp11(double (*f)(double), const Interval& a, bool decreasing) {
  if (a.empty()) return a;
  const double lo = std::clamp(a.lo, -1.0, 1.0), hi = std::clamp(a.hi, -1.0, 1.0);
  return decreasing ? Interval{f(hi), f(lo)} : Interval{f(lo), f(hi)};
}

// A normalized component keeps the sign of the input component.
Interval NormalizedComponent(const Interval& a) {
  if (a.empty()) return a;
  if (a.lo == 0 && a.hi == 0) return MakeInterval(0, BothBoundsKnown(a), 0, BothBoundsKnown(a));
  // +-1 holds whatever the input; a 0 bound is the input's sign, as known as it.
  return MakeInterval(a.lo >= 0 ? 0.0 : -1.0, a.lo >= 0 ? a.LoKnown() : true, a.hi <= 0 ? 0.0 : 1.0,
                      a.hi <= 0 ? a.HiKnown() : true);
}

Interval Mod(const Interval& x, const Interval& y) {
  if (AnyEmpty({x, y})) return Interval::Empty();
  // GLSL mod: x - y * floor(x / y), with the sign of y.
  if (y.lo > 0) {
    if (x.lo >= 0 && x.hi < y.lo) return x;
    return {0.0, y.hi};
  }
  if (y.hi < 0) return {y.lo, 0.0};
  const double m = y.MaxAbs();
  return {-m, m};
}

Interval Rem(const Interval& x, const Interval& y) {
  if (AnyEmpty({x, y})) return Interval::Empty();
  // The sign of x, magnitude below |y|.
  const double m = std::min(y.MaxAbs(), x.MaxAbs());
  return {x.lo >= 0 ? 0.0 : -m, x.hi <= 0 ? 0.0 : m};
}

bool Interval::unknown() const { return lo == -kInf && hi == kInf; }

bool Interval::Near(double center, double epsilon) const {
  return !empty() && lo < center + epsilon && hi > center - epsilon;
}

double Interval::MaxAbs() const { return empty() ? 0.0 : std::max(std::fabs(lo), std::fabs(hi)); }

double Interval::MinAbs() const {
  if (empty()) return 0.0;
  if (Contains(0)) return 0.0;
  return std::min(std::fabs(lo), std::fabs(hi));
}

bool Interval::operator==(const Interval& other) const {
  if (empty() && other.empty()) return true;
  return lo == other.lo && hi == other.hi && LoKnown() == other.LoKnown() &&
         HiKnown() == other.HiKnown();
}

Interval Hull(const Interval& a, const Interval& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return FromBounds(Lower(LoOf(a), LoOf(b)), Upper(HiOf(a), HiOf(b)));
}

Interval Intersect(const Interval& a, const Interval& b) {
  if (AnyEmpty({a, b})) return Interval::Empty();
  return FromBounds(Upper(LoOf(a), LoOf(b)), Lower(HiOf(a), HiOf(b)));
}

Interval Add(const Interval& a, const Interval& b) {
  if (AnyEmpty({a, b})) return Interval::Empty();
  return MakeInterval(LowerBoundSum(a.lo, b.lo), a.LoKnown() && b.LoKnown(),
                      UpperBoundSum(a.hi, b.hi), a.HiKnown() && b.HiKnown());
}

Interval Negate(const Interval& a) {
  if (a.empty()) return a;
  return MakeInterval(-a.hi, a.HiKnown(), -a.lo, a.LoKnown());
}

Interval Sub(const Interval& a, const Interval& b) { return Add(a, Negate(b)); }

namespace {

// A product of two bounds; known when both are, or when a known factor is an
// exact 0 (0 * x = 0 whatever x is).
Bound ProductBound(Bound x, Bound y) {
  const bool known = (x.known && y.known) || (x.known && x.value == 0) || (y.known && y.value == 0);
  return {BoundProduct(x.value, y.value), known};
}

}  // namespace

Interval Mul(const Interval& a, const Interval& b) {
  if (AnyEmpty({a, b})) return Interval::Empty();
  const Bound p[4] = {ProductBound(LoOf(a), LoOf(b)), ProductBound(LoOf(a), HiOf(b)),
                      ProductBound(HiOf(a), LoOf(b)), ProductBound(HiOf(a), HiOf(b))};
  Bound lo = p[0], hi = p[0];
  for (const Bound& q : p) {
    lo = Lower(lo, q);
    hi = Upper(hi, q);
  }
  return FromBounds(lo, hi);
}

Interval Square(const Interval& a) {
  if (a.empty()) return a;
  if (a.lo >= 0)
    return MakeInterval(BoundProduct(a.lo, a.lo), a.LoKnown(), BoundProduct(a.hi, a.hi),
                        a.HiKnown());
  if (a.hi <= 0)
    return MakeInterval(BoundProduct(a.hi, a.hi), a.HiKnown(), BoundProduct(a.lo, a.lo),
                        a.LoKnown());
  // As in Abs: the 0 says only that the input's range crosses 0.
  return FromBounds({0.0, BothBoundsKnown(a)}, Upper({BoundProduct(a.lo, a.lo), a.LoKnown()},
                                                     {BoundProduct(a.hi, a.hi), a.HiKnown()}));
}

Interval Reciprocal(const Interval& a) {
  if (a.empty()) return a;
  if (a.lo > 0 || a.hi < 0) return MakeInterval(1.0 / a.hi, a.HiKnown(), 1.0 / a.lo, a.LoKnown());
  if (a.lo == 0 && a.hi > 0) return MakeInterval(1.0 / a.hi, a.HiKnown(), kInf, false);
  if (a.hi == 0 && a.lo < 0) return MakeInterval(-kInf, false, 1.0 / a.lo, a.LoKnown());
  return Interval::Everything();  // straddles 0, or exactly 0 (either infinity)
}

Interval Div(const Interval& a, const Interval& b) {
  if (AnyEmpty({a, b})) return Interval::Empty();
  return Mul(a, Reciprocal(b));
}

Interval AsFp16(const Interval& a) {
  if (a.empty()) return a;
  Interval r = a;
  if (r.lo > 0 && r.lo < kFp16MinNormal) r.lo = 0;  // may flush to zero
  if (r.hi < 0 && r.hi > -kFp16MinNormal) r.hi = 0;
  if (r.hi > kFp16Max) r.hi = kInf;  // overflows to infinity
  if (r.lo < -kFp16Max) r.lo = -kInf;
  if (r.lo > kFp16Max) r.lo = kInf;
  if (r.hi < -kFp16Max) r.hi = -kInf;
  return r;
}

}  // namespace tierlint
