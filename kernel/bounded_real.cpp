#include "kernel/bounded_real.h"

#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernel/error_free.h"

namespace ism {
namespace {

constexpr double unknown = std::numeric_limits<double>::infinity();
// A bound on the relative error of one double-double operation below: the accurate sum
// (Joldes, Muller and Popescu 2017, Algorithm 6) is within 3u^2 / (1 - 4u) of the exact
// sum of its operands, the product within 17u^2 of theirs (derivation at operator*),
// u = 2^-53; 2^-96 is 1024 u^2.
constexpr double rel = 0x1p-96;
// Every bound is itself computed in a few rounded operations (each off by a relative u
// at most); inflating it by 2^-40 makes it an upper bound.
constexpr double slack = 1.0 + 0x1p-40;

// >= |hi + lo|, since |lo| <= ulp(hi) / 2 <= u |hi|.
double magnitude(const BoundedReal& x) { return std::abs(x.hi) * (1.0 + 0x1p-50); }

// A value with the invariant checked: out of range or not normalized, nothing is known.
BoundedReal make(double hi, double lo, double error) {
  BoundedReal r{hi, lo, error};
  const bool normalized = hi == 0.0 ? lo == 0.0 : std::isfinite(lo) && std::abs(lo) <= 0.5 * (next_up(std::abs(hi)) - std::abs(hi));
  if (!in_error_free_range(hi) || !normalized || !(error >= 0.0)) r.error = unknown;
  return r;
}

// Double-double sum of the centres (Joldes, Muller and Popescu 2017, Algorithm 6,
// AccurateDWPlusDW), and its product.
void dd_add(const BoundedReal& x, const BoundedReal& y, double& zh, double& zl) {
  double sh, sl, th, tl, vh, vl;
  two_sum(x.hi, y.hi, sh, sl);
  two_sum(x.lo, y.lo, th, tl);
  fast_two_sum(sh, sl + th, vh, vl);
  fast_two_sum(vh, tl + vl, zh, zl);
}

void dd_mul(const BoundedReal& x, const BoundedReal& y, double& zh, double& zl) {
  double ch, cl;
  two_product(x.hi, y.hi, ch, cl);
  fast_two_sum(ch, cl + (x.hi * y.lo + x.lo * y.hi), zh, zl);
}

}  // namespace

BoundedReal BoundedReal::exact(double v) { return make(v, 0.0, 0.0); }

BoundedReal BoundedReal::difference(double a, double b) {
  if (!in_error_free_range(a) || !in_error_free_range(b)) return {a - b, 0.0, unknown};
  double s, e;
  two_sum(a, -b, s, e);
  return make(s, e, 0.0);
}

BoundedReal BoundedReal::of(const Exact_rational& q) {
  const mpq_srcptr value = q.get_mpq_t();
  if (mpq_sgn(value) == 0) return exact(0.0);
  if (mpz_cmp(mpq_numref(value), mpq_denref(value)) == 0) return exact(1.0);
  // mpq_get_d truncates, so it is faithful: each part is within one ulp of what it
  // approximates, and the second part's ulp is at most 2^-52 of it.
  const double h = mpq_get_d(value);
  if (h == 0.0 || !in_error_free_range(h)) return {h, 0.0, unknown};
  mpq_t rest;
  mpq_init(rest);
  mpq_set_d(rest, h);
  mpq_sub(rest, value, rest);
  const double l = mpq_get_d(rest);
  // Exactly h + l (a double-double, e.g. 1 - t for a double t): no error, so that its
  // rounding, often a tie, is decided by the rounded sum below.
  mpq_t tail;
  mpq_init(tail);
  mpq_set_d(tail, l);
  const bool exact_sum = mpq_equal(rest, tail) != 0;
  mpq_clear(tail);
  mpq_clear(rest);
  double hi, lo;
  fast_two_sum(h, l, hi, lo);  // exact: |l| < ulp(h)
  // Truncating a normal tail errs by at most ulp(l) <= 2^-52 |l|; a subnormal (or
  // vanished) one by at most 2^-1074, which |l| 2^-51 may not cover.
  return make(hi, lo, exact_sum ? 0.0 : std::max(std::abs(l) * 0x1p-51, 0x1p-1074));
}

bool BoundedReal::certainly_positive() const {
  // hi + lo >= hi (1 - u), so an error below hi / 2 leaves the whole interval above 0.
  return hi > 0.0 && error < 0.5 * hi;
}

std::optional<double> BoundedReal::rounded() const {
  if (!(error < unknown)) return std::nullopt;
  if (is_exact_zero()) return 0.0;
  if (hi == 0.0) return std::nullopt;
  const double r = hi + lo;  // the centre correctly rounded, ties to even
  if (!in_error_free_range(r) || r == 0.0) return std::nullopt;
  if (error == 0.0) return r;  // the value is the centre
  // The centre is r + delta; hi - r is exact (r and hi are within an ulp of each other)
  // and the sum with lo is off by at most 2^-53 of delta.
  const double delta = (hi - r) + lo;
  const double reach = (error + std::abs(delta) * 0x1p-52) * slack;
  // Every point within `reach` of the centre rounds to r when it stays strictly inside
  // (r - gap_down / 2, r + gap_up / 2), the gaps to the neighbouring doubles (they differ
  // at powers of two); the 2^-50 covers this test's own rounding.
  const double gap_up = next_up(r) - r, gap_down = r - next_down(r);
  if (delta + reach < 0.5 * gap_up * (1.0 - 0x1p-50) && reach - delta < 0.5 * gap_down * (1.0 - 0x1p-50)) return r;
  return std::nullopt;
}

BoundedReal operator+(const BoundedReal& x, const BoundedReal& y) {
  double zh, zl;
  dd_add(x, y, zh, zl);
  return make(zh, zl, (x.error + y.error + rel * (magnitude(x) + magnitude(y))) * slack);
}

BoundedReal operator-(const BoundedReal& x, const BoundedReal& y) {
  return x + BoundedReal{-y.hi, -y.lo, y.error};
}

BoundedReal operator*(const BoundedReal& x, const BoundedReal& y) {
  // X Y - z = (X Y - x y) + (x y - z) for exact values X, Y within the errors of the
  // centres x, y. The first is at most |x| e_y + |y| e_x + e_x e_y. For the second, with
  // P = x.hi y.hi (exact in ch + cl), |x.lo| <= u |x.hi| and |y.lo| <= u |y.hi|: the two
  // cross products are at most u |P| each and rounded by u^2 |P|, their sum by 2u^2 |P|,
  // its sum with cl (<= u |P|) by 3u^2 |P|, the dropped x.lo y.lo is at most u^2 |P|, and
  // the last step is exact: 7u^2 |P|, within the 17u^2 allowed above.
  double zh, zl;
  dd_mul(x, y, zh, zl);
  const double mx = magnitude(x), my = magnitude(y);
  return make(zh, zl, (mx * y.error + my * x.error + x.error * y.error + rel * mx * my) * slack);
}

BoundedReal operator/(const BoundedReal& x, const BoundedReal& y) {
  const double y_low = std::abs(y.hi) * (1.0 - 0x1p-50) - y.error;  // <= |Y| for every exact Y
  if (!(y_low > 0.0) || !(x.error < unknown)) return {0.0, 0.0, unknown};
  // Proposal: one double quotient corrected by the quotient of its residual.
  const double q1 = x.hi / y.hi;
  const BoundedReal centre_x{x.hi, x.lo, 0.0}, centre_y{y.hi, y.lo, 0.0};
  const BoundedReal r1 = centre_x - BoundedReal::exact(q1) * centre_y;
  double zh, zl;
  fast_two_sum(q1, r1.hi / y.hi, zh, zl);
  BoundedReal z = make(zh, zl, 0.0);
  if (!(z.error < unknown)) return z;
  // A posteriori: |x / y - z| = |x - z y| / |y|, the residual bounded by its own
  // double-double evaluation. Then |X / Y - x / y| <= (e_x + |x / y| e_y) / |Y|.
  const BoundedReal residual = centre_x - z * centre_y;
  const double to_centre = (magnitude(residual) + residual.error) / y_low;
  const double quotient = magnitude(z) + to_centre;
  z.error = (to_centre + (x.error + quotient * y.error) / y_low) * slack;
  return make(z.hi, z.lo, z.error);
}

BoundedReal bounded_det_2(const Point_2& a, const Point_2& b, const Point_2& c) {
  const BoundedReal bx = BoundedReal::difference(b.x(), a.x()), by = BoundedReal::difference(b.y(), a.y());
  const BoundedReal cx = BoundedReal::difference(c.x(), a.x()), cy = BoundedReal::difference(c.y(), a.y());
  return bx * cy - by * cx;
}

}  // namespace ism
