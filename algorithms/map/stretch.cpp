#include "algorithms/map/stretch.h"

#include <array>
#include <cmath>

namespace ism {
namespace {

double squared_length(const Point_3& p, const Point_3& q) { return CGAL::to_double(CGAL::squared_distance(p, q)); }

double area(const Point_3& p, const Point_3& q, const Point_3& r) {
  const Vector_3 n = CGAL::cross_product(q - p, r - p);
  return 0.5 * std::sqrt(CGAL::to_double(n.squared_length()));
}

// |J|_F^2 of the affine map from triangle (p0 p1 p2) to (q0 q1 q2), by the cotangent
// formula: sum_i cot(theta_i) |e_i'|^2 / (2 area), theta_i the angle of the source
// opposite edge i. \pre the source area is positive.
double frobenius_squared(const std::array<Point_3, 3>& p, const std::array<Point_3, 3>& q, double source_area) {
  double sum = 0;
  for (int i = 0; i < 3; ++i) {
    const Point_3 &apex = p[i], &u = p[(i + 1) % 3], &v = p[(i + 2) % 3];
    const Vector_3 a = u - apex, b = v - apex;
    const double cot = CGAL::to_double(a * b) / (2 * source_area);  // |a x b| = 2 area
    sum += cot * squared_length(q[(i + 1) % 3], q[(i + 2) % 3]);
  }
  return sum / (2 * source_area);
}

}  // namespace

MapStretch map_stretch(const std::vector<Point_3>& on_a, const std::vector<Point_3>& on_b,
                       const std::vector<Triangle>& triangles) {
  MapStretch out;
  double total_a = 0, total_b = 0;
  for (const Triangle& t : triangles) {
    total_a += area(on_a[t[0]], on_a[t[1]], on_a[t[2]]);
    total_b += area(on_b[t[0]], on_b[t[1]], on_b[t[2]]);
  }
  if (!(total_a > 0 && total_b > 0)) return out;
  // Scaling both surfaces to unit area multiplies the map's singular values by
  // sqrt(total_a / total_b), so |J|^2 scales by `scale` and |J^-1|^2 by 1 / scale.
  const double scale = total_a / total_b;
  double energy_ab = 0, energy_ba = 0;
  for (const Triangle& t : triangles) {
    const std::array<Point_3, 3> a{on_a[t[0]], on_a[t[1]], on_a[t[2]]};
    const std::array<Point_3, 3> b{on_b[t[0]], on_b[t[1]], on_b[t[2]]};
    const double area_a = area(a[0], a[1], a[2]), area_b = area(b[0], b[1], b[2]);
    ++out.triangles;
    if (!(area_a > 0 && area_b > 0)) {
      ++out.skipped;
      continue;
    }
    // G^2 + g^2 = |J|^2 and 1/G^2 + 1/g^2 = |J^-1|^2, each weighted by its image's area.
    energy_ab += (area_b / total_b) * scale * frobenius_squared(a, b, area_a) / 2;
    energy_ba += (area_a / total_a) * frobenius_squared(b, a, area_b) / scale / 2;
  }
  out.a_to_b = std::sqrt(energy_ab);
  out.b_to_a = std::sqrt(energy_ba);
  out.symmetric = std::sqrt((energy_ab + energy_ba) / 2);
  return out;
}

}  // namespace ism
