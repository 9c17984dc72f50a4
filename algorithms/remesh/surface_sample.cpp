#include "algorithms/remesh/surface_sample.h"

namespace ism {

Point_3 sample_position(const Mesh& mesh, const SurfaceSample& sample) {
  const std::array<Vertex_index, 3> c = face_corners(sample.face, mesh);
  double x = 0, y = 0, z = 0;
  for (int k = 0; k < 3; ++k) {
    const Point_3& p = mesh.point(c[k]);
    x += sample.weights[k] * p.x();
    y += sample.weights[k] * p.y();
    z += sample.weights[k] * p.z();
  }
  return {x, y, z};
}

}  // namespace ism
