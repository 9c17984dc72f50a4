// The exact predicates against an independent rational reference, on inputs where a
// naive double determinant gets the sign wrong.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "kernel/exact_det.h"
#include "kernel/predicates.h"

namespace {

using ism::Exact_rational;
using ism::Orientation;
using ism::Point_2;
using ism::Point_3;

int sign_of(const Exact_rational& x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }
int sign_of(double x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

// Reference: the 2x2 determinant in rationals, written independently of CGAL's kernel.
int exact_orientation_2(const Point_2& a, const Point_2& b, const Point_2& c) {
  const Exact_rational ax(a.x()), ay(a.y()), bx(b.x()), by(b.y()), cx(c.x()), cy(c.y());
  return sign_of((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
}

int naive_orientation_2(const Point_2& a, const Point_2& b, const Point_2& c) {
  return sign_of((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

}  // namespace

TEST_CASE("orientation_2 follows the documented sign convention", "[kernel][predicates]") {
  CHECK(ism::orientation_2(Point_2(0, 0), Point_2(1, 0), Point_2(0, 1)) == Orientation::positive);
  CHECK(ism::orientation_2(Point_2(0, 0), Point_2(0, 1), Point_2(1, 0)) == Orientation::negative);
  CHECK(ism::orientation_2(Point_2(0, 0), Point_2(1, 1), Point_2(3, 3)) == Orientation::zero);
}

TEST_CASE("orientation_2 is exact where the naive determinant fails", "[kernel][predicates]") {
  // Kettner et al., "Classroom examples of robustness problems": p walks over a
  // 64x64 grid of neighbouring doubles near the line through q and r.
  const Point_2 q(12, 12), r(24, 24);
  int naive_wrong = 0, kernel_wrong = 0, checked = 0;
  double x = 0.5;
  for (int i = 0; i < 64; ++i, x = std::nextafter(x, 1.0)) {
    double y = 0.5;
    for (int j = 0; j < 64; ++j, y = std::nextafter(y, 1.0)) {
      const Point_2 p(x, y);
      const int exact = exact_orientation_2(p, q, r);
      if (naive_orientation_2(p, q, r) != exact) ++naive_wrong;
      if (static_cast<int>(ism::orientation_2(p, q, r)) != exact) ++kernel_wrong;
      ++checked;
    }
  }
  INFO(naive_wrong << " of " << checked << " naive signs are wrong");
  CHECK(naive_wrong > 0);  // the inputs really are adversarial
  CHECK(kernel_wrong == 0);
}

TEST_CASE("orientation_3 is exact on nearly coplanar points", "[kernel][predicates]") {
  // d walks near the plane x + y + z = 1 through a, b, c.
  const Point_3 a(1, 0, 0), b(0, 1, 0), c(0, 0, 1);
  int naive_wrong = 0, kernel_wrong = 0;
  double x = 1.0 / 3.0;
  for (int i = 0; i < 40; ++i, x = std::nextafter(x, 1.0)) {
    double y = 0.1;
    for (int j = 0; j < 40; ++j, y = std::nextafter(y, 1.0)) {
      const Point_3 d(x, y, 1.0 - x - y);
      // det[b - a, c - a, d - a] = x + y + z - 1 for this a, b, c; z is rounded, so
      // the sign is that of the rounding error.
      const int reference = sign_of(Exact_rational(x) + Exact_rational(y) + Exact_rational(d.z()) - 1);
      const double ux = b.x() - a.x(), uy = b.y() - a.y(), uz = b.z() - a.z();
      const double vx = c.x() - a.x(), vy = c.y() - a.y(), vz = c.z() - a.z();
      const double naive = (uy * vz - uz * vy) * (d.x() - a.x()) + (uz * vx - ux * vz) * (d.y() - a.y()) +
                           (ux * vy - uy * vx) * (d.z() - a.z());
      if (sign_of(naive) != reference) ++naive_wrong;
      if (static_cast<int>(ism::orientation_3(a, b, c, d)) != reference) ++kernel_wrong;
    }
  }
  CHECK(kernel_wrong == 0);
  INFO(naive_wrong << " naive signs are wrong");
  CHECK(naive_wrong > 0);
}

TEST_CASE("are_collinear_3 decides collinearity exactly", "[kernel][predicates]") {
  // (0.1, 0.1, 0.3) and (0.07, 0.07, 0.21) look like multiples, but as doubles they
  // are not; the naive cross product rounds to exactly zero.
  const double ax = 0.1, ay = 0.1, az = 0.3, bx = 0.07, by = 0.07, bz = 0.21;
  const Point_3 o(0, 0, 0), a(ax, ay, az), b(bx, by, bz);
  const Exact_rational Ax(ax), Ay(ay), Az(az), Bx(bx), By(by), Bz(bz);
  const bool reference = (Ay * Bz - Az * By == 0) && (Az * Bx - Ax * Bz == 0) && (Ax * By - Ay * Bx == 0);
  const bool naive = (ay * bz - az * by == 0.0) && (az * bx - ax * bz == 0.0) && (ax * by - ay * bx == 0.0);
  CHECK_FALSE(reference);
  CHECK(naive != reference);  // the naive cross product misjudges this input
  CHECK(ism::are_collinear_3(o, a, b) == reference);
  // Exactly collinear points with unequal spacing, and coincident points.
  CHECK(ism::are_collinear_3(Point_3(0, 0, 0), Point_3(0.25, 0.5, 0.75), Point_3(1, 2, 3)));
  CHECK(ism::are_collinear_3(Point_3(1, 2, 3), Point_3(1, 2, 3), Point_3(4, 5, 7)));
}

TEST_CASE("orientation_3_origin is the spherical triangle orientation", "[kernel][predicates]") {
  CHECK(ism::orientation_3_origin(Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1)) == Orientation::positive);
  CHECK(ism::orientation_3_origin(Point_3(0, 1, 0), Point_3(1, 0, 0), Point_3(0, 0, 1)) == Orientation::negative);
}

TEST_CASE("round_to_double rounds to the nearest double", "[kernel][numbers]") {
  CHECK(ism::round_to_double(Exact_rational(1) / 3) == 1.0 / 3.0);
  CHECK(ism::round_to_double(Exact_rational(2) / 3) == 2.0 / 3.0);
  CHECK(ism::round_to_double(Exact_rational(-7) / 10) == -0.7);
  // Halfway between 1 and the next double: ties go to the even one, 1.
  const Exact_rational half_ulp = Exact_rational(std::numeric_limits<double>::epsilon()) / 2;
  CHECK(ism::round_to_double(Exact_rational(1) + half_ulp) == 1.0);
  // Just above halfway rounds up.
  CHECK(ism::round_to_double(Exact_rational(1) + half_ulp + half_ulp / 1024) ==
        std::nextafter(1.0, 2.0));
}

// The reference rounding: the enclosing double interval, then the exact comparison
// with its midpoint (ties to the even double).
double nearest_double(const Exact_rational& x) {
  const std::pair<double, double> b = CGAL::to_interval(x);
  if (b.first == b.second) return b.first;
  const int side = sign_of(x - (Exact_rational(b.first) + Exact_rational(b.second)) / 2);
  if (side != 0) return side < 0 ? b.first : b.second;
  std::int64_t bits = 0;
  std::memcpy(&bits, &b.first, sizeof bits);
  return bits % 2 == 0 ? b.first : b.second;
}

TEST_CASE("round_to_double is the nearest double on ties, subnormals, huge and random rationals", "[kernel][numbers]") {
  std::mt19937_64 rng(7);
  std::vector<Exact_rational> values{0, 1, -1};
  const double tiny = std::numeric_limits<double>::min(), huge = std::numeric_limits<double>::max();
  for (double d : {1.0, 0.1, -3.75, tiny, -tiny, tiny / 3, 4.9e-324, huge, -huge, 1e-300, 1e300}) {
    const double up = std::nextafter(d, std::numeric_limits<double>::infinity());
    values.push_back(Exact_rational(d));
    if (std::isfinite(up)) {
      const Exact_rational mid = (Exact_rational(d) + Exact_rational(up)) / 2;  // a tie
      values.push_back(mid);
      values.push_back(mid + (Exact_rational(up) - Exact_rational(d)) / 1000000);
      values.push_back(mid - (Exact_rational(up) - Exact_rational(d)) / 1000000);
    }
  }
  std::uniform_int_distribution<long long> big(-(1LL << 62), 1LL << 62);
  std::uniform_int_distribution<int> shift(-1100, 900);
  for (int i = 0; i < 4000; ++i) {
    Exact_rational x(static_cast<long>(big(rng)));
    x /= Exact_rational(static_cast<long>(big(rng) | 1));
    const int k = shift(rng);
    mpq_ptr q = x.get_mpq_t();
    if (k >= 0) mpz_mul_2exp(mpq_numref(q), mpq_numref(q), static_cast<mp_bitcnt_t>(k));
    else mpz_mul_2exp(mpq_denref(q), mpq_denref(q), static_cast<mp_bitcnt_t>(-k));
    mpq_canonicalize(q);
    values.push_back(x);
  }
  // Beyond the largest double: DBL_MAX up to half an ulp above it, infinity from there.
  const Exact_rational ulp_of_max = Exact_rational(huge) - Exact_rational(std::nextafter(huge, 0.0));
  CHECK(ism::round_to_double(Exact_rational(huge) + ulp_of_max / 3) == huge);
  CHECK(ism::round_to_double(Exact_rational(huge) + ulp_of_max / 2) == std::numeric_limits<double>::infinity());
  CHECK(ism::round_to_double(-Exact_rational(huge) * 4) == -std::numeric_limits<double>::infinity());
  for (const Exact_rational& x : values) {
    INFO(x);
    const double expected = nearest_double(x), got = ism::round_to_double(x);
    CHECK(std::memcmp(&expected, &got, sizeof got) == 0);
  }
}

TEST_CASE("exact_det_2 is the rational determinant, bit for bit", "[kernel][numbers]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-1070, 1000), pick(0, 5);
  const auto reference = [](const Point_2& a, const Point_2& b, const Point_2& c) -> Exact_rational {
    const Exact_rational ax(a.x()), ay(a.y());
    return (Exact_rational(b.x()) - ax) * (Exact_rational(c.y()) - ay) - (Exact_rational(b.y()) - ay) * (Exact_rational(c.x()) - ax);
  };
  for (int i = 0; i < 3000; ++i) {
    std::array<double, 6> v;
    for (double& x : v) {
      switch (pick(rng)) {
        case 0: x = 0; break;
        case 1: x = std::ldexp(unit(rng), exponent(rng)); break;  // any magnitude, subnormals included
        case 2: x = 0.5 + std::ldexp(unit(rng), -50); break;     // nearly equal coordinates
        default: x = unit(rng);
      }
    }
    const Point_2 a(v[0], v[1]), b(v[2], v[3]), c(v[4], v[5]);
    CHECK(ism::exact_det_2(a, b, c) == reference(a, b, c));
    // Collinear on a line the doubles cannot hold exactly: the sign must still be exact.
    const Point_2 p(0.5, 0.5), q(12, 12), r(24 + std::ldexp(1.0, -48) * (i % 3 - 1), 24);
    CHECK(ism::exact_det_2(p, q, r) == reference(p, q, r));
  }
  CHECK(ism::exact_det_2(Point_2(0, 0), Point_2(0, 0), Point_2(0, 0)) == 0);
  CHECK(ism::exact_det_2(Point_2(0, 0), Point_2(1, 0), Point_2(0, 1)) == 1);
}

TEST_CASE("normal_agreement_3 agrees with exact constructions where doubles do not", "[kernel][predicates]") {
  // Two triangles whose normals are perpendicular up to a few ulps: the dot product of
  // the normals is decided exactly, like Epeck's constructed vectors decide it.
  std::mt19937_64 random(7);
  std::uniform_int_distribution<int> ulps(-4, 4);
  std::size_t disagreements_with_doubles = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    auto jitter = [&](double x) {
      for (int k = ulps(random); k != 0; k += k > 0 ? -1 : 1) x = std::nextafter(x, k > 0 ? HUGE_VAL : -HUGE_VAL);
      return x;
    };
    // def contains the direction of abc's normal (up to rounding), so the normals are
    // perpendicular in real numbers and the exact dot product is a rounding residue.
    const Point_3 a(0.1, 0.2, 0.3), b(1.1, 0.25, 0.35), c(0.15, 1.2, 0.33);
    const ism::Vector_3 n0 = CGAL::cross_product(b - a, c - a);
    const Point_3 d(0.7, 0.3, 0.1), e(1.7, 0.9, 0.4);
    const double s = 0.37 + 1e-3 * trial;
    const Point_3 f(jitter(d.x() + s * n0.x()), jitter(d.y() + s * n0.y()), jitter(d.z() + s * n0.z()));
    const Orientation ours = ism::normal_agreement_3(a, b, c, d, e, f);
    const ism::Exact_point_3 ea(a.x(), a.y(), a.z()), eb(b.x(), b.y(), b.z()), ec(c.x(), c.y(), c.z());
    const ism::Exact_point_3 ed(d.x(), d.y(), d.z()), ee(e.x(), e.y(), e.z()), ef(f.x(), f.y(), f.z());
    const auto reference = CGAL::sign(CGAL::cross_product(eb - ea, ec - ea) * CGAL::cross_product(ee - ed, ef - ed));
    CHECK(static_cast<int>(ours) == static_cast<int>(reference));
    const ism::Vector_3 n = CGAL::cross_product(b - a, c - a), m = CGAL::cross_product(e - d, f - d);
    const double naive = n * m;
    disagreements_with_doubles += (naive > 0) - (naive < 0) != static_cast<int>(reference);
  }
  INFO("double-precision dot products with the wrong sign: " << disagreements_with_doubles);
  CHECK(disagreements_with_doubles > 0);
}
