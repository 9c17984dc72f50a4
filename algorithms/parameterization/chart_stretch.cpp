#include "algorithms/parameterization/chart_stretch.h"

#include <cmath>
#include <limits>

namespace ism {

double l2_stretch_squared(const std::array<Point_2, 3>& p, const std::array<Point_3, 3>& q) {
  const double twice_area = (p[1].x() - p[0].x()) * (p[2].y() - p[0].y()) - (p[1].y() - p[0].y()) * (p[2].x() - p[0].x());
  if (!(twice_area > 0)) return std::numeric_limits<double>::infinity();
  const Vector_3 q0 = q[0] - CGAL::ORIGIN, q1 = q[1] - CGAL::ORIGIN, q2 = q[2] - CGAL::ORIGIN;
  const Vector_3 ss = (q0 * (p[1].y() - p[2].y()) + q1 * (p[2].y() - p[0].y()) + q2 * (p[0].y() - p[1].y())) / twice_area;
  const Vector_3 st = (q0 * (p[2].x() - p[1].x()) + q1 * (p[0].x() - p[2].x()) + q2 * (p[1].x() - p[0].x())) / twice_area;
  return 0.5 * (ss.squared_length() + st.squared_length());
}

double normalized_l2_stretch(double weighted_sum, double surface_area, double chart_area) {
  return std::sqrt(weighted_sum / surface_area) * std::sqrt(chart_area / surface_area);
}

}  // namespace ism
