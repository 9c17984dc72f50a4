#include "algorithms/parameterization/sphere_stretch.h"

#include <cmath>
#include <limits>

#include "algorithms/parameterization/chart_stretch.h"
#include "kernel/predicates.h"

namespace ism {

namespace {

// Surface area times squared L2 stretch of one face, its chord triangle s -> surface q.
double face_energy(const std::array<Point_3, 3>& s, const std::array<Point_3, 3>& q, double surface_area) {
  const Vector_3 e1 = s[1] - s[0], e2 = s[2] - s[0];
  const Vector_3 normal = CGAL::cross_product(e1, e2);
  const double l1 = std::sqrt(e1.squared_length()), twice_chart = std::sqrt(normal.squared_length());
  if (!(l1 > 0) || !(twice_chart > 0) || CGAL::scalar_product(normal, s[0] - CGAL::ORIGIN) <= 0)
    return std::numeric_limits<double>::infinity();
  const Vector_3 x = e1 / l1, y = CGAL::cross_product(normal, e1) / (twice_chart * l1);
  return surface_area * l2_stretch_squared({Point_2(0, 0), Point_2(l1, 0), Point_2(e2 * x, e2 * y)}, q);
}

Point_3 normalized(const Vector_3& v) {
  const double n = std::sqrt(v.squared_length());
  return CGAL::ORIGIN + v / n;
}

}  // namespace

double sphere_l2_stretch(const Mesh& mesh, const std::vector<Point_3>& xyz) {
  double sum = 0, surface = 0, chart = 0;
  for (const Face_index f : mesh.faces()) {
    const std::array<Vertex_index, 3> c = face_corners(f, mesh);
    const std::array<Point_3, 3> q{mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2])};
    const std::array<Point_3, 3> s{xyz[c[0].idx()], xyz[c[1].idx()], xyz[c[2].idx()]};
    const double a3 = 0.5 * std::sqrt(CGAL::cross_product(q[1] - q[0], q[2] - q[0]).squared_length());
    surface += a3;
    chart += 0.5 * std::sqrt(CGAL::cross_product(s[1] - s[0], s[2] - s[0]).squared_length());
    sum += face_energy(s, q, a3);
  }
  return normalized_l2_stretch(sum, surface, chart);
}

SphereStretch reduce_sphere_stretch(const Mesh& mesh, const std::vector<Point_3>& start,
                                    const SphereStretchOptions& options) {
  SphereStretch result;
  result.xyz = start;
  std::vector<Point_3>& xyz = result.xyz;
  result.before = sphere_l2_stretch(mesh, xyz);
  std::vector<double> area(mesh.number_of_faces());
  for (const Face_index f : mesh.faces()) {
    const std::array<Vertex_index, 3> c = face_corners(f, mesh);
    area[f.idx()] = 0.5 * std::sqrt(CGAL::cross_product(mesh.point(c[1]) - mesh.point(c[0]),
                                                        mesh.point(c[2]) - mesh.point(c[0])).squared_length());
  }
  // The energy of v's faces with v at p, and whether they are all strictly positive.
  const auto local = [&](Vertex_index v, const Point_3& p, bool* positive) {
    double e = 0;
    *positive = true;
    for (const Face_index f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
      const std::array<Vertex_index, 3> c = face_corners(f, mesh);
      std::array<Point_3, 3> s;
      for (int k = 0; k < 3; ++k) s[k] = c[k] == v ? p : xyz[c[k].idx()];
      if (*positive && orientation_3_origin(s[0], s[1], s[2]) != Orientation::positive) *positive = false;
      e += face_energy(s, {mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2])}, area[f.idx()]);
    }
    return e;
  };
  double last = result.before;
  for (int pass = 0; pass < options.passes; ++pass) {
    std::size_t moved = 0;
    for (const Vertex_index v : mesh.vertices()) {
      const Point_3 p = xyz[v.idx()];
      bool ok = true;
      const double e0 = local(v, p, &ok);
      // The tangent plane at p and a step of a tenth of the shortest edge to a neighbour.
      const Vector_3 n = p - CGAL::ORIGIN;
      const Vector_3 any = std::abs(n.x()) < 0.9 ? Vector_3(1, 0, 0) : Vector_3(0, 1, 0);
      const Vector_3 t1 = CGAL::cross_product(n, any) / std::sqrt(CGAL::cross_product(n, any).squared_length());
      const Vector_3 t2 = CGAL::cross_product(n, t1);
      double shortest = std::numeric_limits<double>::infinity();
      for (const Vertex_index u : CGAL::vertices_around_target(mesh.halfedge(v), mesh))
        shortest = std::min(shortest, std::sqrt(CGAL::squared_distance(p, xyz[u.idx()])));
      const double h = 1e-3 * shortest;
      bool positive = true;
      const double gx = (local(v, normalized(n + h * t1), &positive) - local(v, normalized(n - h * t1), &positive)) / (2 * h);
      const double gy = (local(v, normalized(n + h * t2), &positive) - local(v, normalized(n - h * t2), &positive)) / (2 * h);
      const double g = std::sqrt(gx * gx + gy * gy);
      if (!std::isfinite(g) || g == 0) continue;
      const Vector_3 d = -(gx * t1 + gy * t2) / g;
      for (double step = 0.5 * shortest; step > 1e-4 * shortest; step *= 0.5) {
        const Point_3 q = normalized(n + step * d);
        const double e = local(v, q, &positive);
        if (positive && e < e0) {
          xyz[v.idx()] = q;
          ++moved;
          break;
        }
      }
    }
    result.moves += moved;
    ++result.passes;
    const double now = sphere_l2_stretch(mesh, xyz);
    if (moved == 0 || !(now < (1 - options.min_gain) * last)) break;
    last = now;
  }
  result.after = sphere_l2_stretch(mesh, xyz);
  return result;
}

}  // namespace ism
