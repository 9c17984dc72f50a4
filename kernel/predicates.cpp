#include "kernel/predicates.h"

#include <mpfr.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

namespace ism {
namespace {

Orientation from_cgal(CGAL::Orientation o) { return static_cast<Orientation>(static_cast<int>(o)); }

}  // namespace

Orientation orientation_2(const Point_2& a, const Point_2& b, const Point_2& c) {
  return from_cgal(CGAL::orientation(a, b, c));
}

Orientation orientation_2(const Exact_point_2& a, const Exact_point_2& b,
                          const Exact_point_2& c) {
  return from_cgal(CGAL::orientation(a, b, c));
}

Orientation orientation_3(const Point_3& a, const Point_3& b, const Point_3& c,
                          const Point_3& d) {
  // CGAL::orientation(p, q, r, s) is the sign of det[q - p, r - p, s - p].
  return from_cgal(CGAL::orientation(a, b, c, d));
}

bool are_collinear_3(const Point_3& a, const Point_3& b, const Point_3& c) {
  return CGAL::collinear(a, b, c);
}

int direction_quadrant(const Point_2& from, const Point_2& to) {
  const CGAL::Comparison_result dx = CGAL::compare(to.x(), from.x());
  const CGAL::Comparison_result dy = CGAL::compare(to.y(), from.y());
  if (dy == CGAL::EQUAL) return dx == CGAL::LARGER ? 0 : 2;
  if (dy == CGAL::LARGER) return dx == CGAL::LARGER ? 0 : 1;
  return dx == CGAL::SMALLER ? 2 : 3;
}

Orientation orientation_3_origin(const Point_3& u, const Point_3& v, const Point_3& w) {
  return orientation_3(CGAL::ORIGIN, u, v, w);
}

namespace {

// ((b - a) x (c - a)) . ((e - d) x (f - d)) in the number type NT, from exact doubles.
template <class NT>
NT normal_dot(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& d, const Point_3& e,
              const Point_3& f) {
  const NT ux = NT(b.x()) - NT(a.x()), uy = NT(b.y()) - NT(a.y()), uz = NT(b.z()) - NT(a.z());
  const NT vx = NT(c.x()) - NT(a.x()), vy = NT(c.y()) - NT(a.y()), vz = NT(c.z()) - NT(a.z());
  const NT px = NT(e.x()) - NT(d.x()), py = NT(e.y()) - NT(d.y()), pz = NT(e.z()) - NT(d.z());
  const NT qx = NT(f.x()) - NT(d.x()), qy = NT(f.y()) - NT(d.y()), qz = NT(f.z()) - NT(d.z());
  const NT nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const NT mx = py * qz - pz * qy, my = pz * qx - px * qz, mz = px * qy - py * qx;
  return nx * mx + ny * my + nz * mz;
}

}  // namespace

Orientation normal_agreement_3(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& d,
                               const Point_3& e, const Point_3& f) {
  // Filter first (interval arithmetic), exact rationals only when the interval holds 0.
  {
    CGAL::Protect_FPU_rounding<true> protect;
    const CGAL::Interval_nt<false> dot = normal_dot<CGAL::Interval_nt<false>>(a, b, c, d, e, f);
    if (dot.inf() > 0) return Orientation::positive;
    if (dot.sup() < 0) return Orientation::negative;
  }
  const Exact_rational dot = normal_dot<Exact_rational>(a, b, c, d, e, f);
  return static_cast<Orientation>(CGAL::sign(dot));
}

namespace {

// Round to nearest, ties to even, by comparing exactly with the midpoint of the
// enclosing double interval (CGAL::to_double on a rational may truncate).
double round_by_midpoint(const Exact_rational& x) {
  const std::pair<double, double> bounds = CGAL::to_interval(x);
  if (bounds.first == bounds.second) return bounds.first;
  const Exact_rational midpoint = (Exact_rational(bounds.first) + Exact_rational(bounds.second)) / 2;
  const CGAL::Comparison_result side = CGAL::compare(x, midpoint);
  if (side == CGAL::SMALLER) return bounds.first;
  if (side == CGAL::LARGER) return bounds.second;
  std::int64_t low_bits = 0;
  std::memcpy(&low_bits, &bounds.first, sizeof low_bits);
  return (low_bits % 2 == 0) ? bounds.first : bounds.second;
}

// One MPFR number of 53 bits per thread.
struct Mpfr53 {
  mpfr_t value;
  Mpfr53() { mpfr_init2(value, 53); }
  ~Mpfr53() { mpfr_clear(value); }
  Mpfr53(const Mpfr53&) = delete;
  Mpfr53& operator=(const Mpfr53&) = delete;
};

}  // namespace

double round_to_double(const Exact_rational& x) {
  // MPFR rounds a rational correctly to 53 bits (to nearest, ties to even): the double
  // nearest x whenever that 53-bit value is a normal double (tested on the value itself:
  // just below the smallest normal double it can be a 53-bit number that is no double,
  // which mpfr_get_d would round a second time). Near zero the midpoint comparison
  // decides; beyond the largest double the result is infinite, as IEEE rounding
  // overflows. Several times faster than the midpoint comparison alone: the map
  // builder rounds every weight of every node.
  static thread_local Mpfr53 scratch;
  mpfr_set_q(scratch.value, x.get_mpq_t(), MPFR_RNDN);
  if (mpfr_regular_p(scratch.value) && mpfr_get_exp(scratch.value) >= std::numeric_limits<double>::min_exponent &&
      mpfr_get_exp(scratch.value) <= std::numeric_limits<double>::max_exponent)
    return mpfr_get_d(scratch.value, MPFR_RNDN);  // a normal double: exact
  if (mpfr_regular_p(scratch.value) && mpfr_get_exp(scratch.value) > std::numeric_limits<double>::max_exponent)
    return std::copysign(std::numeric_limits<double>::infinity(), mpfr_sgn(scratch.value));  // IEEE's overflow
  return round_by_midpoint(x);
}
double round_to_double(const Exact_kernel::FT& x) { return round_to_double(x.exact()); }
Point_3 round_to_double(const Exact_point_3& p) {
  return {round_to_double(p.x()), round_to_double(p.y()), round_to_double(p.z())};
}
Point_2 round_to_double(const Exact_point_2& p) {
  return {round_to_double(p.x()), round_to_double(p.y())};
}

}  // namespace ism
