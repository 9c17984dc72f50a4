#include "algorithms/parameterization/simplification_embedding.h"

#include <CGAL/boost/graph/Euler_operations.h>
#include <algorithm>
#include <array>
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <cmath>

#include "algorithms/parameterization/star_kernel.h"
#include "kernel/predicates.h"

namespace ism {
namespace {

struct Removal {
  Vertex_index vertex;
  std::vector<Vertex_index> ring;  // counterclockwise around the vertex
};

bool has_edge(const Mesh& m, Vertex_index a, Vertex_index b) { return CGAL::halfedge(a, b, m).second; }

// Diagonals (as ring positions) that triangulate the ring without adding an edge the
// mesh already has; empty optional when there are none.
std::optional<std::vector<std::pair<std::size_t, std::size_t>>> hole_diagonals(const Mesh& m,
                                                                               const std::vector<Vertex_index>& ring) {
  const std::size_t k = ring.size();
  if (k == 3) return std::vector<std::pair<std::size_t, std::size_t>>{};
  for (std::size_t i = 0; i < k; ++i) {
    std::vector<std::pair<std::size_t, std::size_t>> fan;
    for (std::size_t j = 2; j + 1 < k; ++j) fan.emplace_back(i, (i + j) % k);
    bool ok = true;
    for (const auto& [a, b] : fan) ok = ok && !has_edge(m, ring[a], ring[b]);
    if (ok) return fan;
  }
  return std::nullopt;
}

// Splits the non-triangular face that has both a and b on its boundary.
void split_between(Mesh& m, Vertex_index a, Vertex_index b) {
  for (Halfedge_index around : CGAL::halfedges_around_target(m.halfedge(a), m)) {
    if (m.is_border(around) || m.degree(m.face(around)) == 3) continue;
    Halfedge_index ha, hb;
    bool found_b = false;
    for (Halfedge_index h : CGAL::halfedges_around_face(around, m)) {
      if (m.target(h) == a) ha = h;
      if (m.target(h) == b) {
        hb = h;
        found_b = true;
      }
    }
    if (found_b) {
      CGAL::Euler::split_face(ha, hb, m);
      return;
    }
  }
}

Point_3 normalized(double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

bool is_in_spherical_kernel(const Point_3& p, const std::vector<Point_3>& ring) {
  for (std::size_t k = 0; k < ring.size(); ++k) {
    if (orientation_3_origin(p, ring[k], ring[(k + 1) % ring.size()]) != Orientation::positive) return false;
  }
  return true;
}

// A point in the kernel found in the gnomonic chart around the direction n (great
// arcs become segments there), verified exactly; nothing when the ring leaves n's
// hemisphere or the kernel is too thin.
std::optional<Point_3> kernel_point_in_chart(const std::vector<Point_3>& ring, const Vector_3& n) {
  const double length = std::sqrt(n.squared_length());
  if (!(length > 0)) return std::nullopt;
  const Vector_3 nv = n / length;
  // A right-handed basis (e1, e2, nv): counterclockwise seen from outside stays
  // counterclockwise in the chart.
  const Vector_3 helper = std::abs(nv.x()) < 0.6 ? Vector_3(1, 0, 0) : Vector_3(0, 1, 0);
  Vector_3 e1 = CGAL::cross_product(helper, nv);
  e1 = e1 / std::sqrt(e1.squared_length());
  const Vector_3 e2 = CGAL::cross_product(nv, e1);
  std::vector<Point_2> chart;
  for (const Point_3& p : ring) {
    const Vector_3 w(p.x(), p.y(), p.z());
    const double along = w * nv;
    if (!(along > 0)) return std::nullopt;
    chart.emplace_back((w * e1) / along, (w * e2) / along);
  }
  const std::optional<Point_2> inside = point_in_star_kernel(chart);
  if (!inside) return std::nullopt;
  const Vector_3 lifted = nv + inside->x() * e1 + inside->y() * e2;
  const Point_3 candidate = normalized(lifted.x(), lifted.y(), lifted.z());
  if (is_in_spherical_kernel(candidate, ring)) return candidate;
  return std::nullopt;
}

// The exact fallback for any polygon size: the kernel is the open cone
// {x : det[r_k, r_k+1, x] > 0 for all k}; maximize t subject to det[r_k, r_k+1, x] >= t
// in the box |x_i| <= 1, with exact coefficients (Gmpzf). The cone is non-empty when
// the optimum t is positive; its maximizer is rounded and verified.
std::optional<Point_3> kernel_point_by_lp(const std::vector<Point_3>& ring) {
  using ET = CGAL::Gmpzf;
  CGAL::Quadratic_program<ET> lp(CGAL::LARGER, true, -1, true, 1);
  lp.set_l(3, false);
  lp.set_u(3, true, 1);
  lp.set_c(3, -1);  // minimize -t
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Point_3& a = ring[k];
    const Point_3& b = ring[(k + 1) % ring.size()];
    // det[a, b, x] = (a x b) . x; the normal is scaled to unit length (in doubles:
    // the coefficients only steer the choice, the result is verified exactly), so t
    // is the distance to the nearest side and the maximizer a Chebyshev centre.
    const Vector_3 normal = CGAL::cross_product(Vector_3(a.x(), a.y(), a.z()), Vector_3(b.x(), b.y(), b.z()));
    const double length = std::sqrt(normal.squared_length());
    const int row = static_cast<int>(k);
    lp.set_a(0, row, ET(normal.x() / length));
    lp.set_a(1, row, ET(normal.y() / length));
    lp.set_a(2, row, ET(normal.z() / length));
    lp.set_a(3, row, -1);
    lp.set_b(row, 0);
  }
  const CGAL::Quadratic_program_solution<ET> solution = CGAL::solve_linear_program(lp, ET());
  if (!solution.is_optimal() || !(-solution.objective_value() > 0)) return std::nullopt;
  auto value = solution.variable_values_begin();
  const double x = CGAL::to_double(*value++), y = CGAL::to_double(*value++), z = CGAL::to_double(*value++);
  const Point_3 candidate = normalized(x, y, z);
  if (is_in_spherical_kernel(candidate, ring)) return candidate;
  return std::nullopt;
}

// A point strictly inside the spherical kernel of the ring (counterclockwise seen
// from outside), verified exactly, or nothing when none was found in doubles.
std::optional<Point_3> kernel_point_on_sphere(const std::vector<Point_3>& ring) {
  if (const std::optional<Point_3> centre = kernel_point_by_lp(ring)) return centre;
  // The LP's optimum may round outside a very thin kernel: try the charts.
  Vector_3 vertex_sum(0, 0, 0), normal_sum(0, 0, 0);
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vector_3 a(ring[k].x(), ring[k].y(), ring[k].z());
    const Point_3& next = ring[(k + 1) % ring.size()];
    const Vector_3 normal = CGAL::cross_product(a, Vector_3(next.x(), next.y(), next.z()));
    vertex_sum = vertex_sum + a;
    normal_sum = normal_sum + normal / std::sqrt(normal.squared_length());
  }
  for (const Vector_3& centre : {vertex_sum, normal_sum}) {
    if (const std::optional<Point_3> p = kernel_point_in_chart(ring, centre)) return p;
  }
  return std::nullopt;
}

}  // namespace

SimplificationEmbedding simplification_embedding(const Mesh& mesh, const BaseEmbedder& embed_base,
                                                 std::size_t base_vertices) {
  base_vertices = std::max<std::size_t>(base_vertices, 4);
  SimplificationEmbedding result;
  Mesh work = mesh;
  std::vector<Removal> removals;
  std::vector<int> blocked_in_round(mesh.number_of_vertices(), -1);
  while (work.number_of_vertices() > base_vertices) {
    const int round = static_cast<int>(result.levels++);
    std::size_t removed_this_round = 0;
    for (Vertex_index v : mesh.vertices()) {
      if (work.is_removed(v) || blocked_in_round[v.idx()] == round || work.number_of_vertices() <= base_vertices) continue;
      const std::size_t degree = work.degree(v);
      if (degree < 3 || degree > 5) continue;
      Removal removal{v, {}};
      for (Halfedge_index h : outgoing_halfedges_ccw(work, v)) removal.ring.push_back(work.target(h));
      const auto diagonals = hole_diagonals(work, removal.ring);
      if (!diagonals) continue;
      CGAL::Euler::remove_center_vertex(work.halfedge(v), work);
      for (const auto& [a, b] : *diagonals) split_between(work, removal.ring[a], removal.ring[b]);
      for (Vertex_index u : removal.ring) blocked_in_round[u.idx()] = round;
      removals.push_back(std::move(removal));
      ++removed_this_round;
    }
    if (removed_this_round == 0) {
      result.failure = "simplification stalled at " + std::to_string(work.number_of_vertices()) + " vertices";
      return result;
    }
  }

  // The base, compacted into a mesh of its own, embedded and certified face by face.
  Mesh base;
  std::vector<Vertex_index> to_base(mesh.number_of_vertices());
  std::vector<Vertex_index> from_base;
  for (Vertex_index v : work.vertices()) {
    to_base[v.idx()] = base.add_vertex(work.point(v));
    from_base.push_back(v);
  }
  for (Face_index f : work.faces()) {
    const auto c = face_corners(f, work);
    base.add_face(to_base[c[0].idx()], to_base[c[1].idx()], to_base[c[2].idx()]);
  }
  const std::vector<Point_3> base_xyz = embed_base(base);
  for (Face_index f : base.faces()) {
    const auto c = face_corners(f, base);
    if (base_xyz.size() != base.number_of_vertices() ||
        orientation_3_origin(base_xyz[c[0].idx()], base_xyz[c[1].idx()], base_xyz[c[2].idx()]) != Orientation::positive) {
      result.failure = "the base mesh of " + std::to_string(base.number_of_vertices()) + " vertices has no valid embedding";
      return result;
    }
  }
  std::vector<Point_3> xyz(mesh.number_of_vertices(), Point_3(0, 0, 0));
  for (Vertex_index b : base.vertices()) xyz[from_base[b.idx()].idx()] = base_xyz[b.idx()];

  for (auto it = removals.rbegin(); it != removals.rend(); ++it) {
    std::vector<Point_3> ring;
    for (Vertex_index u : it->ring) ring.push_back(xyz[u.idx()]);
    const std::optional<Point_3> p = kernel_point_on_sphere(ring);
    if (!p) {

      result.failure = "no double point in the kernel of vertex " + std::to_string(it->vertex.idx()) + "'s ring";
      return result;
    }
    xyz[it->vertex.idx()] = *p;
  }
  result.xyz = std::move(xyz);
  return result;
}

}  // namespace ism
