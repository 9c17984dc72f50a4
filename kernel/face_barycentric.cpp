#include "kernel/face_barycentric.h"

namespace ism {

std::optional<Point_3> barycentric_in_face(const SurfacePoint& p, Face_index f, const Mesh& mesh) {
  const std::array<Vertex_index, 3> c = face_corners(f, mesh);
  std::array<double, 3> w{0.0, 0.0, 0.0};
  const auto corner = [&c](Vertex_index v) -> int {
    for (int i = 0; i < 3; ++i) {
      if (c[i] == v) return i;
    }
    return -1;
  };
  if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) {
    const int i = corner(v->vertex);
    if (i < 0) return std::nullopt;
    w[i] = 1.0;
  } else if (const auto* e = std::get_if<SurfacePoint::OnEdge>(&p.where)) {
    const int i = corner(mesh.source(e->halfedge)), j = corner(mesh.target(e->halfedge));
    if (i < 0 || j < 0) return std::nullopt;
    // Endpoints keep their exact corner so that a vertex written as an edge point at
    // t = 0 or 1 coincides with the vertex.
    w[i] = e->t == 1.0 ? 0.0 : 1.0 - e->t;
    w[j] = e->t;
  } else {
    const auto& in = std::get<SurfacePoint::InFace>(p.where);
    if (in.face != f) return std::nullopt;
    w = in.weights;
  }
  return Point_3(w[0], w[1], w[2]);
}

}  // namespace ism
