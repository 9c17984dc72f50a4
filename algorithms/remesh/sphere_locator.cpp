#include "algorithms/remesh/sphere_locator.h"

#include <stdexcept>

#include "kernel/predicates.h"

namespace ism {

SphereLocator::SphereLocator(const Mesh& mesh, const std::vector<Point_3>& xyz)
    : mesh_(mesh), xyz_(xyz), last_(*mesh.faces().begin()) {}

bool SphereLocator::contains(Face_index f, const Point_3& q) const {
  for (const Halfedge_index h : mesh_.halfedges_around_face(mesh_.halfedge(f))) {
    if (orientation_3_origin(xyz_[mesh_.source(h).idx()], xyz_[mesh_.target(h).idx()], q) == Orientation::negative)
      return false;
  }
  return true;
}

SurfaceSample SphereLocator::weights_in(Face_index f, const Point_3& q) const {
  // Central projection: q = (w0 p0 + w1 p1 + w2 p2) * s with w_k proportional to the
  // determinant of the triangle with p_k replaced by q (Cramer's rule).
  const std::array<Vertex_index, 3> c = face_corners(f, mesh_);
  const Vector_3 p0 = xyz_[c[0].idx()] - CGAL::ORIGIN, p1 = xyz_[c[1].idx()] - CGAL::ORIGIN,
                 p2 = xyz_[c[2].idx()] - CGAL::ORIGIN, v = q - CGAL::ORIGIN;
  const auto det = [](const Vector_3& a, const Vector_3& b, const Vector_3& d) {
    return CGAL::scalar_product(CGAL::cross_product(a, b), d);
  };
  std::array<double, 3> w{std::max(0.0, det(v, p1, p2)), std::max(0.0, det(p0, v, p2)),
                          std::max(0.0, det(p0, p1, v))};
  const double sum = w[0] + w[1] + w[2];
  if (!(sum > 0)) return {f, {1.0 / 3, 1.0 / 3, 1.0 / 3}};
  for (double& x : w) x /= sum;
  return {f, w};
}

SurfaceSample SphereLocator::locate(const Point_3& q) {
  Face_index f = last_;
  const std::size_t limit = 3 * mesh_.number_of_faces();
  for (std::size_t step = 0; step < limit; ++step) {
    Halfedge_index exit;
    const Halfedge_index first = mesh_.halfedge(f);
    Halfedge_index h = first;
    for (unsigned k = 0; k < turn_ % 3; ++k) h = mesh_.next(h);
    ++turn_;
    for (int k = 0; k < 3; ++k, h = mesh_.next(h)) {
      if (orientation_3_origin(xyz_[mesh_.source(h).idx()], xyz_[mesh_.target(h).idx()], q) ==
          Orientation::negative) {
        exit = h;
        break;
      }
    }
    if (exit == Halfedge_index()) {
      last_ = f;
      return weights_in(f, q);
    }
    f = mesh_.face(mesh_.opposite(exit));
  }
  for (const Face_index g : mesh_.faces()) {
    if (contains(g, q)) {
      last_ = g;
      return weights_in(g, q);
    }
  }
  throw std::logic_error("a direction lies in no face of a sphere embedding (was it certified?)");
}

}  // namespace ism
