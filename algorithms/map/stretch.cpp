#include "algorithms/map/stretch.h"

#include <array>
#include <cmath>

#include "algorithms/morph/morph.h"

namespace ism {
namespace {

double squared_length(const Point_3& p, const Point_3& q) { return CGAL::to_double(CGAL::squared_distance(p, q)); }

double area(const Point_3& p, const Point_3& q, const Point_3& r) {
  const Vector_3 n = CGAL::cross_product(q - p, r - p);
  return 0.5 * std::sqrt(CGAL::to_double(n.squared_length()));
}

// |J|_F^2 of the affine map from triangle (p0 p1 p2) to (q0 q1 q2), in an orthonormal
// frame of the source with its longest edge as first axis: there the source is
// (0, 0), (l, 0), (x, y) with y = 2 area / l, J's columns are (q1 - q0) / l and
// ((q2 - q0) - (x / l)(q1 - q0)) / y, and |J|^2 is the sum of their squared lengths.
// A sum of squares cannot come out negative; the cotangent formula, a sum of terms of
// opposite sign, loses every digit on a needle and went negative, and the energy NaN,
// on a sliver cell of a certified map. \pre the source area is positive.
double frobenius_squared(const std::array<Point_3, 3>& p, const std::array<Point_3, 3>& q, double source_area) {
  int first = 0;
  double longest = -1;
  for (int i = 0; i < 3; ++i) {
    const double l2 = squared_length(p[i], p[(i + 1) % 3]);
    if (l2 > longest) longest = l2, first = i;
  }
  const int i0 = first, i1 = (first + 1) % 3, i2 = (first + 2) % 3;
  const double l = std::sqrt(longest);
  const Vector_3 e = p[i1] - p[i0], f = p[i2] - p[i0];
  const double x = CGAL::to_double(e * f) / l, y = 2 * source_area / l;
  const Vector_3 c1 = (q[i1] - q[i0]) / l;
  const Vector_3 c2 = ((q[i2] - q[i0]) - (q[i1] - q[i0]) * (x / l)) / y;
  return CGAL::to_double(c1.squared_length() + c2.squared_length());
}

}  // namespace

double surface_area(const std::vector<Point_3>& points, const std::vector<Triangle>& triangles) {
  double total = 0;
  for (const Triangle& t : triangles) total += area(points[t[0]], points[t[1]], points[t[2]]);
  return total;
}

StretchTerms stretch_terms(const std::array<Point_3, 3>& a, const std::array<Point_3, 3>& b, double total_a,
                           double total_b) {
  StretchTerms out;
  const double area_a = area(a[0], a[1], a[2]), area_b = area(b[0], b[1], b[2]);
  if (!(area_a > 0 && area_b > 0)) {
    out.skipped = true;
    return out;
  }
  // Scaling both surfaces to unit area multiplies the map's singular values by
  // sqrt(total_a / total_b), so |J|^2 scales by `scale` and |J^-1|^2 by 1 / scale.
  // G^2 + g^2 = |J|^2 and 1/G^2 + 1/g^2 = |J^-1|^2, each weighted by its image's area.
  const double scale = total_a / total_b;
  out.a_to_b = (area_b / total_b) * scale * frobenius_squared(a, b, area_a) / 2;
  out.b_to_a = (area_a / total_a) * frobenius_squared(b, a, area_b) / scale / 2;
  return out;
}

MapStretch map_stretch(const std::vector<Point_3>& on_a, const std::vector<Point_3>& on_b,
                       const std::vector<Triangle>& triangles) {
  MapStretch out;
  double total_a = 0, total_b = 0;
  for (const Triangle& t : triangles) {
    total_a += area(on_a[t[0]], on_a[t[1]], on_a[t[2]]);
    total_b += area(on_b[t[0]], on_b[t[1]], on_b[t[2]]);
  }
  if (!(total_a > 0 && total_b > 0)) return out;
  double energy_ab = 0, energy_ba = 0;
  for (const Triangle& t : triangles) {
    const StretchTerms terms = stretch_terms({on_a[t[0]], on_a[t[1]], on_a[t[2]]}, {on_b[t[0]], on_b[t[1]], on_b[t[2]]},
                                             total_a, total_b);
    ++out.triangles;
    if (terms.skipped) {
      ++out.skipped;
      continue;
    }
    energy_ab += terms.a_to_b;
    energy_ba += terms.b_to_a;
  }
  out.a_to_b = std::sqrt(energy_ab);
  out.b_to_a = std::sqrt(energy_ba);
  out.symmetric = std::sqrt((energy_ab + energy_ba) / 2);
  return out;
}

MapStretch map_stretch(const InterSurfaceMap& map) {
  const MorphMesh morph = morph_mesh(map);
  return map_stretch(morph.on_a, morph.on_b, morph.triangles);
}

}  // namespace ism
