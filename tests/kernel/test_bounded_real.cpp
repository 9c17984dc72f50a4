// BoundedReal (kernel/bounded_real.h) against GMP rationals: on random expressions of
// the shapes the map builder evaluates (ratios and products of determinants, sums of
// products) the exact value always lies within the bound, a rounding it proves is the
// exact value's rounding bit for bit, and it proves nearly every generic case; ties,
// near-ties, values that may be zero and magnitudes out of range prove nothing.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "kernel/bounded_real.h"
#include "kernel/exact_det.h"
#include "kernel/predicates.h"

namespace ism {
namespace {

using Q = Exact_rational;

Q centre(const BoundedReal& x) { return Q(x.hi) + Q(x.lo); }

// |exact - centre| <= error, decided in rationals.
bool encloses(const BoundedReal& x, const Q& exact) {
  if (!std::isfinite(x.error)) return true;
  Q distance = exact - centre(x);
  if (distance < 0) distance = -distance;
  return distance <= Q(x.error);
}

struct Pair {
  BoundedReal bounded;
  Q exact;
};

Pair det(const Point_2& a, const Point_2& b, const Point_2& c) { return {bounded_det_2(a, b, c), exact_det_2(a, b, c)}; }

// Checks one value: enclosure always; a proven rounding equals the exact one.
// Returns whether the rounding was proven.
bool check(const Pair& p) {
  REQUIRE(encloses(p.bounded, p.exact));
  const std::optional<double> r = p.bounded.rounded();
  if (r) REQUIRE(*r == round_to_double(p.exact));
  if (p.bounded.certainly_positive()) REQUIRE(p.exact > 0);
  return r.has_value();
}

}  // namespace

TEST_CASE("bounded reals enclose and round random determinant expressions exactly", "[kernel][bounded_real]") {
  std::mt19937_64 random(20261217);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-40, 40);
  const auto coordinate = [&] { return std::ldexp(unit(random), exponent(random) / 8); };
  int proven = 0, total = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Point_2 a(coordinate(), coordinate()), b(coordinate(), coordinate()), c(coordinate(), coordinate()),
        d(coordinate(), coordinate());
    const Pair d0 = det(a, b, c), d1 = det(a, b, d), d2 = det(b, c, d);
    // An edge parameter and its complement as the builder forms them, products and
    // sums of them, a face weight.
    const Pair whole{d0.bounded - d1.bounded, d0.exact - d1.exact};
    if (whole.exact == 0) continue;
    const Pair t{d0.bounded / whole.bounded, d0.exact / whole.exact};
    const Pair s{BoundedReal{-d1.bounded.hi, -d1.bounded.lo, d1.bounded.error} / whole.bounded, -d1.exact / whole.exact};
    const Pair product{t.bounded * s.bounded, t.exact * s.exact};
    const Pair sum{product.bounded + t.bounded * t.bounded, product.exact + t.exact * t.exact};
    if (d2.exact == 0) continue;
    const Pair ratio{d0.bounded / d2.bounded, d0.exact / d2.exact};
    for (const Pair* p : {&d0, &d1, &whole, &t, &s, &product, &sum, &ratio}) {
      ++total;
      proven += check(*p) ? 1 : 0;
    }
  }
  INFO(proven << " of " << total << " roundings proven");
  CHECK(proven > 0.999 * total);
}

TEST_CASE("bounded reals decide signs of nearly collinear determinants only when right", "[kernel][bounded_real][degenerate]") {
  // Points on the line y = x / 3 moved by a few ulps: the determinant is tiny and its
  // double evaluation has the wrong sign about half the time.
  int decided = 0;
  for (int k = 1; k < 400; ++k) {
    const double x = k / 97.0;
    double y = x / 3.0;
    for (int step = 0; step < k % 5; ++step) y = std::nextafter(y, 1.0);
    const Point_2 a(0.1, 0.1 / 3.0), b(7.3, 7.3 / 3.0), p(x, y);
    const Pair d = det(a, b, p);
    check(d);
    const BoundedReal negative{-d.bounded.hi, -d.bounded.lo, d.bounded.error};
    if (d.bounded.certainly_positive() || negative.certainly_positive()) ++decided;
    if (negative.certainly_positive()) REQUIRE(d.exact < 0);
  }
  CHECK(decided > 300);  // double-double resolves what doubles cannot
}

TEST_CASE("bounded reals prove no rounding at or next to a tie, and none out of range", "[kernel][bounded_real][degenerate]") {
  const BoundedReal one = BoundedReal::exact(1.0);
  // 1 + 2^-53 is the midpoint between 1 and its successor.
  const BoundedReal tie = one + BoundedReal::exact(0x1p-53);
  CHECK_FALSE(tie.rounded().has_value());
  CHECK_FALSE((tie + BoundedReal::exact(0x1p-110)).rounded().has_value());
  // Far enough from the tie, the rounding is proven and right.
  const BoundedReal above = tie + BoundedReal::exact(0x1p-80);
  REQUIRE(above.rounded().has_value());
  CHECK(*above.rounded() == 1.0 + 0x1p-52);
  CHECK(*(tie - BoundedReal::exact(0x1p-80)).rounded() == 1.0);
  // Rationals: exact for doubles and one, within the bound otherwise.
  const std::vector<Q> rationals{Q(1), Q(0), Q(Q(1) / 3), Q(Q(2) / 3), Q(Q(1) / 10), Q(Q(12345) / 678901),
                                 Q(Q(0.1) + Q(1e-30))};
  for (const Q& q : rationals) {
    const Pair p{BoundedReal::of(q), q};
    check(p);
    if (q != 0) CHECK(p.bounded.rounded().has_value());
  }
  CHECK(BoundedReal::of(Q(1)).error == 0.0);
  CHECK(BoundedReal::of(Q(0)).is_exact_zero());
  // A tail below the smallest normal (or below every double) is not exact: the bound
  // still encloses the rational, and a value just above one is not taken for one.
  for (const int k : {670, 700}) {
    Q tiny(1);
    for (int i = 0; i < k; ++i) tiny /= 3;
    const Pair p{BoundedReal::of(Q(1) + tiny), Q(1) + tiny};
    check(p);
    CHECK(p.bounded.error > 0.0);
  }
  // Out of the safe range, or a divisor that may be zero: nothing is proven.
  CHECK_FALSE(BoundedReal::exact(1e-310).rounded().has_value());
  CHECK_FALSE(BoundedReal::exact(1e300).rounded().has_value());
  CHECK_FALSE((one / (one - one)).rounded().has_value());
  const BoundedReal maybe_zero{0x1p-60, 0.0, 0x1p-59};
  CHECK_FALSE(maybe_zero.certainly_positive());
  CHECK_FALSE((one / maybe_zero).rounded().has_value());
}

}  // namespace ism
