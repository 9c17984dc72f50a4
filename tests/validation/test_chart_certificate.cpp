// The step validator of ISM's coarse-to-fine optimization: a vertex's star in its
// chart certifies exactly when the vertex is strictly inside the kernel of its
// one-ring; a move outside the kernel, a fold and a point on a kernel edge (within
// rounding of it) are refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "kernel/kernels.h"
#include "validation/chart_certificate.h"

namespace ism {
namespace {

// The star of `centre` over a closed counterclockwise ring.
std::vector<std::array<Point_2, 3>> star(const Point_2& centre, const std::vector<Point_2>& ring) {
  std::vector<std::array<Point_2, 3>> out;
  for (std::size_t i = 0; i < ring.size(); ++i) out.push_back({centre, ring[i], ring[(i + 1) % ring.size()]});
  return out;
}

// A non-convex ring (an arrow head): its kernel is a proper part of its interior.
const std::vector<Point_2> arrow{{0, 0}, {4, 0}, {4, 3}, {2, 1}, {0, 3}};

}  // namespace

TEST_CASE("a star certifies exactly when its centre is inside the kernel", "[validation][chart]") {
  const ChartRegionCertificate inside = certify_chart_region(star({2, 0.5}, arrow));
  CHECK(inside.valid);
  CHECK(inside.triangles == 5);
  // Inside the ring but outside its kernel: behind the reflex corner (2, 1).
  const ChartRegionCertificate hidden = certify_chart_region(star({0.5, 2}, arrow));
  CHECK_FALSE(hidden.valid);
  CHECK(hidden.negative > 0);
  REQUIRE(hidden.first_failure);
  // Outside the ring altogether: a fold.
  const ChartRegionCertificate folded = certify_chart_region(star({5, 1}, arrow));
  CHECK_FALSE(folded.valid);
}

TEST_CASE("a centre on a kernel line is refused, one ulp inside is accepted", "[validation][chart]") {
  // The kernel's edge through (4, 3) and (2, 1) is the line y = x - 1. Points on it
  // whose coordinates are not exactly representable steps show what doubles get wrong.
  const double x = 1.7;
  const Point_2 on_line(x, x - 1);  // x - 1 is rounded: exactly on, above or below the line
  const ChartRegionCertificate c = certify_chart_region(star(on_line, arrow));
  // Whatever the rounding did, the verdict agrees with the exact side of the line.
  const bool exactly_inside = (Exact_rational(on_line.x()) - 1) > Exact_rational(on_line.y());
  CHECK(c.valid == exactly_inside);
  const Point_2 below(x, std::nextafter(x - 1, -HUGE_VAL));
  const Point_2 above(x, std::nextafter(x - 1, HUGE_VAL));
  CHECK(certify_chart_region(star(below, arrow)).valid == ((Exact_rational(x) - 1) > Exact_rational(below.y())));
  CHECK(certify_chart_region(star(above, arrow)).valid == ((Exact_rational(x) - 1) > Exact_rational(above.y())));
  // On the line through two exactly representable points: degenerate, refused.
  const ChartRegionCertificate degenerate = certify_chart_region(star({1.5, 0.5}, arrow));
  CHECK_FALSE(degenerate.valid);
  CHECK(degenerate.degenerate == 1);
}

}  // namespace ism
