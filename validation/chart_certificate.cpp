#include "validation/chart_certificate.h"

#include "kernel/predicates.h"

namespace ism {

ChartRegionCertificate certify_chart_region(const std::vector<std::array<Point_2, 3>>& triangles) {
  ChartRegionCertificate c;
  c.triangles = triangles.size();
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const Orientation o = orientation_2(triangles[i][0], triangles[i][1], triangles[i][2]);
    if (o == Orientation::positive) continue;
    (o == Orientation::zero ? c.degenerate : c.negative) += 1;
    if (!c.first_failure) c.first_failure = i;
  }
  c.valid = c.negative == 0 && c.degenerate == 0;
  return c;
}

}  // namespace ism
