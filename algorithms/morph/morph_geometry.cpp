#include "algorithms/morph/morph_geometry.h"

#include <Eigen/Geometry>

namespace ism {

std::vector<double> vertex_area_weights(const MorphMesh& morph) {
  std::vector<double> w(morph.on_a.size(), 0.0);
  for (const Triangle& t : morph.triangles) {
    double area = 0;
    for (const std::vector<Point_3>* shape : {&morph.on_a, &morph.on_b}) {
      const Eigen::Vector3d p = to_eigen((*shape)[t[0]]);
      area += 0.5 * (to_eigen((*shape)[t[1]]) - p).cross(to_eigen((*shape)[t[2]]) - p).norm();
    }
    for (Index v : t) w[v] += area / 6.0;
  }
  return w;
}

}  // namespace ism
