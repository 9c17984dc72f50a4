#include "kernel/surface_point.h"

#include <cmath>

namespace ism {
namespace {

bool is_admissible(double x) { return std::isfinite(x); }
bool is_admissible(const Exact_rational&) { return true; }

template <class FT>
bool valid(const BasicSurfacePoint<FT>& p, const Mesh& mesh) {
  using Point = BasicSurfacePoint<FT>;
  if (const auto* v = std::get_if<typename Point::OnVertex>(&p.where)) {
    return v->vertex.idx() < mesh.number_of_vertices() && !mesh.is_removed(v->vertex);
  }
  if (const auto* e = std::get_if<typename Point::OnEdge>(&p.where)) {
    return e->halfedge.idx() < mesh.number_of_halfedges() && !mesh.is_removed(e->halfedge) &&
           is_admissible(e->t) && !(e->t < FT(0)) && !(FT(1) < e->t);
  }
  const auto& f = std::get<typename Point::InFace>(p.where);
  if (f.face.idx() >= mesh.number_of_faces() || mesh.is_removed(f.face)) return false;
  FT sum(0);
  for (const FT& w : f.weights) {
    if (!is_admissible(w) || w < FT(0)) return false;
    sum += w;
  }
  return FT(0) < sum;
}

Exact_point_3 exact(const Point_3& p) { return {p.x(), p.y(), p.z()}; }

template <class FT>
Exact_point_3 position(const BasicSurfacePoint<FT>& p, const Mesh& mesh) {
  using Point = BasicSurfacePoint<FT>;
  using EFT = Exact_kernel::FT;
  if (const auto* v = std::get_if<typename Point::OnVertex>(&p.where)) {
    return exact(mesh.point(v->vertex));
  }
  if (const auto* e = std::get_if<typename Point::OnEdge>(&p.where)) {
    const Exact_point_3 a = exact(mesh.point(mesh.source(e->halfedge)));
    const Exact_point_3 b = exact(mesh.point(mesh.target(e->halfedge)));
    return a + EFT(e->t) * (b - a);
  }
  const auto& f = std::get<typename Point::InFace>(p.where);
  const std::array<Vertex_index, 3> corners = face_corners(f.face, mesh);
  const EFT w0(f.weights[0]), w1(f.weights[1]), w2(f.weights[2]);
  const EFT sum = w0 + w1 + w2;
  const auto p0 = exact(mesh.point(corners[0])) - CGAL::ORIGIN;
  const auto p1 = exact(mesh.point(corners[1])) - CGAL::ORIGIN;
  const auto p2 = exact(mesh.point(corners[2])) - CGAL::ORIGIN;
  return CGAL::ORIGIN + (p0 * w0 + p1 * w1 + p2 * w2) / sum;
}

}  // namespace

bool is_valid(const SurfacePoint& p, const Mesh& mesh) { return valid(p, mesh); }
bool is_valid(const ExactSurfacePoint& p, const Mesh& mesh) { return valid(p, mesh); }
Exact_point_3 exact_position_3(const SurfacePoint& p, const Mesh& mesh) { return position(p, mesh); }
Exact_point_3 exact_position_3(const ExactSurfacePoint& p, const Mesh& mesh) { return position(p, mesh); }
Point_3 position_3(const SurfacePoint& p, const Mesh& mesh) {
  return round_to_double(exact_position_3(p, mesh));
}

}  // namespace ism
