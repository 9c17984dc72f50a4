#include "validation/embedding_certificate.h"

#include <CGAL/Polygon_2.h>
#include <array>
#include <cmath>

#include "kernel/boundary_loops.h"
#include "kernel/exact_det.h"
#include "kernel/predicates.h"
#include "kernel/surface_point.h"

namespace ism {
namespace {

// Whether the direction o -> a has a smaller angle in [0, 2 pi) than o -> b. Exact.
bool angle_less(const Point_2& o, const Point_2& a, const Point_2& b) {
  const int qa = direction_quadrant(o, a), qb = direction_quadrant(o, b);
  if (qa != qb) return qa < qb;
  return orientation_2(o, a, b) == Orientation::positive;
}

Exact_rational twice_signed_area(const Point_2& a, const Point_2& b, const Point_2& c) { return exact_det_2(a, b, c); }

Exact_rational determinant(const Point_3& u, const Point_3& v, const Point_3& w) {
  const Exact_rational ux(u.x()), uy(u.y()), uz(u.z()), vx(v.x()), vy(v.y()), vz(v.z()), wx(w.x()), wy(w.y()), wz(w.z());
  return ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
}

std::string face_text(std::size_t f) { return "face " + std::to_string(f); }

}  // namespace

EmbeddingCertificate certify_disk_embedding(const Mesh& mesh, const std::vector<Point_2>& uv) {
  EmbeddingCertificate c;
  c.faces = mesh.number_of_faces();
  std::optional<Exact_rational> smallest;
  for (Face_index f : mesh.faces()) {
    const auto v = face_corners(f, mesh);
    const Point_2 &a = uv[v[0].idx()], &b = uv[v[1].idx()], &p = uv[v[2].idx()];
    const Orientation o = orientation_2(a, b, p);
    if (o == Orientation::negative) ++c.flipped;
    if (o == Orientation::zero) ++c.degenerate;
    const Exact_rational area = twice_signed_area(a, b, p) / 2;
    if (!smallest || area < *smallest) {
      smallest = area;
      c.worst_face = f.idx();
    }
    if (o != Orientation::positive && c.failure.empty()) {
      c.failure = face_text(f.idx()) + (o == Orientation::zero ? " is degenerate" : " is flipped");
    }
  }
  if (smallest) c.min_signed_area = round_to_double(*smallest);

  const std::vector<std::vector<Vertex_index>> loops = boundary_loops(mesh);
  if (loops.size() != 1) {
    if (c.failure.empty()) c.failure = "the mesh has " + std::to_string(loops.size()) + " boundary loops, a disk has 1";
    return c;
  }
  CGAL::Polygon_2<Kernel> boundary;
  for (Vertex_index v : loops[0]) boundary.push_back(uv[v.idx()]);
  c.boundary_simple = boundary.is_simple();
  c.boundary_counterclockwise = c.boundary_simple && boundary.orientation() == CGAL::COUNTERCLOCKWISE;
  if (c.failure.empty() && !c.boundary_simple) c.failure = "the boundary polygon is not simple";
  if (c.failure.empty() && !c.boundary_counterclockwise) c.failure = "the boundary polygon is clockwise";

  for (Vertex_index v : mesh.vertices()) {
    if (mesh.is_border(v) || mesh.is_isolated(v)) continue;
    const Point_2& o = uv[v.idx()];
    const std::vector<Halfedge_index> out = outgoing_halfedges_ccw(mesh, v);
    bool steps_positive = true;
    int wraps = 0;
    for (std::size_t k = 0; k < out.size(); ++k) {
      const Point_2& a = uv[mesh.target(out[k]).idx()];
      const Point_2& b = uv[mesh.target(out[(k + 1) % out.size()]).idx()];
      if (orientation_2(o, a, b) != Orientation::positive) steps_positive = false;
      if (angle_less(o, b, a)) ++wraps;  // the step from a to b passes angle 0
    }
    // With every step turning left by less than pi, the wraps past angle 0 count the
    // turns. A vertex beside a bad face already failed check 1 and is not counted.
    if (steps_positive && wraps != 1) {
      ++c.winding_violations;
      if (!c.first_winding_violation) c.first_winding_violation = v.idx();
    }
  }
  if (c.failure.empty() && c.winding_violations > 0) {
    c.failure = "the 1-ring of vertex " + std::to_string(*c.first_winding_violation) + " does not turn exactly once";
  }
  c.valid = c.failure.empty();
  return c;
}

EmbeddingCertificate certify_sphere_embedding(const Mesh& mesh, const std::vector<Point_3>& xyz) {
  EmbeddingCertificate c;
  c.faces = mesh.number_of_faces();
  for (Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) {
      c.failure = "the mesh has a boundary; a sphere embedding needs a closed mesh";
      return c;
    }
  }
  std::optional<Exact_rational> smallest;
  std::vector<Orientation> sign(mesh.number_of_faces());
  for (Face_index f : mesh.faces()) {
    const auto v = face_corners(f, mesh);
    const Point_3 &a = xyz[v[0].idx()], &b = xyz[v[1].idx()], &p = xyz[v[2].idx()];
    const Orientation o = orientation_3_origin(a, b, p);
    sign[f.idx()] = o;
    if (o == Orientation::negative) ++c.flipped;
    if (o == Orientation::zero) ++c.degenerate;
    const Exact_rational volume = determinant(a, b, p) / 6;
    if (!smallest || volume < *smallest) {
      smallest = volume;
      c.worst_face = f.idx();
    }
    if (o != Orientation::positive && c.failure.empty()) {
      c.failure = face_text(f.idx()) + (o == Orientation::zero ? " is degenerate" : " is flipped");
    }
  }
  if (smallest) c.min_signed_area = round_to_double(*smallest);

  // Degree: signed count of the faces whose cone contains a direction that lies on no
  // face's edge plane. Fixed candidate directions keep the result deterministic.
  const std::array<Point_3, 4> directions{Point_3(0.3141592653589793, 0.5772156649015329, 0.7548776662466927),
                                          Point_3(-0.6180339887498949, 0.2718281828459045, -0.4142135623730950),
                                          Point_3(0.1234567890123457, -0.9876543210987654, 0.5555555555555556),
                                          Point_3(-0.7071067811865476, -0.3333333333333333, 0.2222222222222222)};
  bool counted = false;
  for (const Point_3& d : directions) {
    long long degree = 0;
    bool generic = true;
    for (Face_index f : mesh.faces()) {
      if (sign[f.idx()] == Orientation::zero) continue;
      const auto v = face_corners(f, mesh);
      const Point_3 &a = xyz[v[0].idx()], &b = xyz[v[1].idx()], &p = xyz[v[2].idx()];
      const Orientation s0 = orientation_3_origin(a, b, d), s1 = orientation_3_origin(b, p, d),
                        s2 = orientation_3_origin(p, a, d);
      if (s0 == Orientation::zero || s1 == Orientation::zero || s2 == Orientation::zero) {
        generic = false;
        break;
      }
      if (s0 == sign[f.idx()] && s1 == sign[f.idx()] && s2 == sign[f.idx()]) {
        degree += static_cast<int>(sign[f.idx()]);
      }
    }
    if (generic) {
      c.covering_degree = degree;
      counted = true;
      break;
    }
  }
  if (c.failure.empty() && !counted) c.failure = "no generic direction found to count the covering degree";
  if (c.failure.empty() && c.covering_degree != 1) {
    c.failure = "the faces cover the sphere " + std::to_string(c.covering_degree) + " times";
  }
  c.valid = c.failure.empty();
  return c;
}

EmbeddingCertificate certify_torus_embedding(const Mesh& mesh, const TorusChart& chart) {
  EmbeddingCertificate c;
  c.faces = mesh.number_of_faces();
  if (chart.uv.size() != mesh.number_of_vertices() || chart.shift.size() != mesh.number_of_halfedges()) {
    c.failure = "the chart has " + std::to_string(chart.uv.size()) + " points and " +
                std::to_string(chart.shift.size()) + " shifts for " + std::to_string(mesh.number_of_vertices()) +
                " vertices and " + std::to_string(mesh.number_of_halfedges()) + " halfedges";
    return c;
  }
  for (std::size_t v = 0; v < chart.uv.size(); ++v) {
    if (!std::isfinite(chart.uv[v].x()) || !std::isfinite(chart.uv[v].y())) {
      c.failure = "vertex " + std::to_string(v) + " has a non-finite chart position";
      return c;
    }
  }
  for (Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) {
      c.failure = "the mesh has a boundary; a torus embedding needs a closed mesh";
      return c;
    }
    const Lattice_shift s = chart.shift[h.idx()], t = chart.shift[mesh.opposite(h).idx()];
    if (s[0] != -t[0] || s[1] != -t[1]) {
      c.failure = "halfedge " + std::to_string(h.idx()) + " and its opposite have shifts that do not cancel";
      return c;
    }
  }
  // Exact rationals throughout: the area sum must be exact, and a sum of lazy numbers
  // over every face would be one deep expression.
  Exact_rational twice_area = 0;
  std::optional<Exact_rational> smallest;
  for (Face_index f : mesh.faces()) {
    const Halfedge_index h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    const Lattice_shift s0 = chart.shift[h0.idx()], s1 = chart.shift[h1.idx()], s2 = chart.shift[h2.idx()];
    // Sums in 64 bits: the checker must not overflow on an adversarial chart.
    const auto sum = [](int x, int y) { return static_cast<long long>(x) + y; };
    if (sum(s0[0], s1[0]) + s2[0] != 0 || sum(s0[1], s1[1]) + s2[1] != 0) {
      c.failure = face_text(f.idx()) + ": its shifts do not sum to zero";
      return c;
    }
    const Point_2 &a = chart.uv[mesh.target(h0).idx()], &b = chart.uv[mesh.target(h1).idx()],
                  &d = chart.uv[mesh.target(h2).idx()];
    const Exact_rational bx = Exact_rational(b.x()) + s1[0] - a.x(), by = Exact_rational(b.y()) + s1[1] - a.y();
    const Exact_rational dx = Exact_rational(d.x()) + Exact_rational(static_cast<double>(sum(s1[0], s2[0]))) - a.x(),
                         dy = Exact_rational(d.y()) + Exact_rational(static_cast<double>(sum(s1[1], s2[1]))) - a.y();
    const Exact_rational det = bx * dy - by * dx;
    twice_area += det;
    if (!smallest || det < *smallest) {
      smallest = det;
      c.worst_face = f.idx();
    }
    const CGAL::Sign sign = CGAL::sign(det);
    if (sign == CGAL::NEGATIVE) ++c.flipped;
    if (sign == CGAL::ZERO) ++c.degenerate;
    if (sign != CGAL::POSITIVE && c.failure.empty())
      c.failure = face_text(f.idx()) + (sign == CGAL::ZERO ? " is degenerate" : " is flipped");
  }
  if (smallest) c.min_signed_area = round_to_double(*smallest / 2);
  const Exact_rational area = twice_area / 2;
  const Exact_rational whole = CGAL::Exact_rational(static_cast<long>(std::floor(round_to_double(area))));
  if (area == whole) c.covering_degree = static_cast<long long>(round_to_double(area));
  if (c.failure.empty() && area != 1) {
    c.failure = area == whole ? "the faces cover the torus " + std::to_string(c.covering_degree) + " times"
                              : "the faces' areas sum to " + std::to_string(round_to_double(area)) +
                                    ", not to a whole number of tori";  // defensive: consistent shifts give an integer
  }
  c.valid = c.failure.empty();
  return c;
}

}  // namespace ism
