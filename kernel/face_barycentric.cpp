#include "kernel/face_barycentric.h"

namespace ism {

namespace {

// Index of v among f's corners, or -1.
int corner_index(const std::array<Vertex_index, 3>& corners, Vertex_index v) {
  for (int i = 0; i < 3; ++i) {
    if (corners[i] == v) return i;
  }
  return -1;
}

}  // namespace

std::optional<Point_3> barycentric_in_face(const SurfacePoint& p, Face_index f, const Mesh& mesh) {
  const std::array<Vertex_index, 3> c = face_corners(f, mesh);
  std::array<double, 3> w{0.0, 0.0, 0.0};
  const auto corner = [&c](Vertex_index v) { return corner_index(c, v); };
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

std::optional<std::array<Exact_rational, 3>> exact_barycentric_in_face(const SurfacePoint& p, Face_index f,
                                                                        const Mesh& mesh) {
  const std::array<Vertex_index, 3> c = face_corners(f, mesh);
  std::array<Exact_rational, 3> w{Exact_rational(0), Exact_rational(0), Exact_rational(0)};
  if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) {
    const int i = corner_index(c, v->vertex);
    if (i < 0) return std::nullopt;
    w[i] = 1;
  } else if (const auto* e = std::get_if<SurfacePoint::OnEdge>(&p.where)) {
    const int i = corner_index(c, mesh.source(e->halfedge)), j = corner_index(c, mesh.target(e->halfedge));
    if (i < 0 || j < 0) return std::nullopt;
    w[j] = e->t;
    w[i] = Exact_rational(1) - w[j];
  } else {
    const auto& in = std::get<SurfacePoint::InFace>(p.where);
    if (in.face != f) return std::nullopt;
    const Exact_rational sum = Exact_rational(in.weights[0]) + in.weights[1] + in.weights[2];
    if (CGAL::sign(sum) != CGAL::POSITIVE) return std::nullopt;
    for (int k = 0; k < 3; ++k) w[k] = Exact_rational(in.weights[k]) / sum;
  }
  return w;
}

CGAL::Sign exact_orientation_in_face(const std::array<Exact_rational, 3>& p, const std::array<Exact_rational, 3>& q,
                                     const std::array<Exact_rational, 3>& r) {
  const Exact_rational det = p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) +
                             p[2] * (q[0] * r[1] - q[1] * r[0]);
  return CGAL::sign(det);
}

}  // namespace ism
