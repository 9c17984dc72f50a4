#include "kernel/mutual_tessellation.h"

#include <string>

#include "kernel/error.h"
#include "kernel/exact_det.h"

namespace ism {
namespace {

using Q = Exact_rational;

Q det(const Point_2& a, const Point_2& b, const Point_2& c) { return exact_det_2(a, b, c); }

const std::vector<Point_2>& uv_of(const MutualTessellation& m, int side) { return side == 0 ? m.uv_a : m.uv_b; }
const MeshPlace& place_on(const TessellationNode& node, int side) { return side == 0 ? node.on_a : node.on_b; }

// The points that decide where a planar node lies on its edge p0 p1 of `side`: the
// other mesh's edge q0 q1 that crosses it, or the other mesh's vertex c on it (q0).
struct EdgeNodePoints {
  const Point_2 *p0, *p1, *q0, *q1;  // q1 null: a vertex
};

EdgeNodePoints edge_node_points(const MutualTessellation& m, const TessellationNode& node, int side, const char* caller) {
  const MeshPlace& here = place_on(node, side);
  if (here.kind != MeshPlace::Kind::edge) throw PreconditionError(std::string(caller) + ": the node is not on an edge there");
  const MeshPlace& there = place_on(node, 1 - side);
  const std::vector<Point_2>& uv = uv_of(m, side);
  const std::vector<Point_2>& other = uv_of(m, 1 - side);
  return {&uv[here.corners[0]], &uv[here.corners[1]], &other[there.corners[0]],
          there.kind == MeshPlace::Kind::edge ? &other[there.corners[1]] : nullptr};
}

using Q3 = std::array<Q, 3>;
Q3 rational(const Point_3& p) { return {Q(p.x()), Q(p.y()), Q(p.z())}; }
Q3 cross(const Q3& a, const Q3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Q dot(const Q3& a, const Q3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Q3 minus(const Q3& a, const Q3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

}  // namespace

std::array<Exact_rational, 3> exact_direction(const MutualTessellation& m, const TessellationNode& node) {
  if (node.on_a.kind == MeshPlace::Kind::vertex) return rational(m.sphere_a[node.on_a.corners[0]]);
  if (node.on_b.kind == MeshPlace::Kind::vertex) return rational(m.sphere_b[node.on_b.corners[0]]);
  const Q3 a0 = rational(m.sphere_a[node.on_a.corners[0]]), a1 = rational(m.sphere_a[node.on_a.corners[1]]);
  const Q3 b0 = rational(m.sphere_b[node.on_b.corners[0]]), b1 = rational(m.sphere_b[node.on_b.corners[1]]);
  Q3 d = cross(cross(a0, a1), cross(b0, b1));
  // Of the two antipodal intersections, the one on the minor arc a0-a1.
  const Q3 mid{a0[0] + a1[0], a0[1] + a1[1], a0[2] + a1[2]};
  if (dot(d, mid) < 0) d = {-d[0], -d[1], -d[2]};
  return d;
}

Exact_rational exact_edge_parameter(const MutualTessellation& m, const TessellationNode& node, int side) {
  const EdgeNodePoints e = edge_node_points(m, node, side, "exact_edge_parameter");
  const Point_2 &p0 = *e.p0, &p1 = *e.p1;
  if (e.q1) {
    // A crossing: where the other edge's line cuts this one.
    const Q d0 = det(*e.q0, *e.q1, p0), d1 = det(*e.q0, *e.q1, p1);
    return d0 / (d0 - d1);
  }
  // A vertex of the other mesh on this edge: its projection parameter.
  const Point_2& c = *e.q0;
  const Q dx = Q(p1.x()) - Q(p0.x()), dy = Q(p1.y()) - Q(p0.y());
  return ((Q(c.x()) - Q(p0.x())) * dx + (Q(c.y()) - Q(p0.y())) * dy) / (dx * dx + dy * dy);
}

std::array<BoundedReal, 2> bounded_edge_weights(const MutualTessellation& m, const TessellationNode& node, int side) {
  const EdgeNodePoints e = edge_node_points(m, node, side, "bounded_edge_weights");
  const Point_2 &p0 = *e.p0, &p1 = *e.p1;
  if (e.q1) {
    // t = d0 / (d0 - d1) and 1 - t = -d1 / (d0 - d1), as exact_edge_parameter.
    const BoundedReal d0 = bounded_det_2(*e.q0, *e.q1, p0), d1 = bounded_det_2(*e.q0, *e.q1, p1);
    const BoundedReal whole = d0 - d1;
    return {BoundedReal{-d1.hi, -d1.lo, d1.error} / whole, d0 / whole};
  }
  // t = (c - p0).d / d.d and 1 - t = (p1 - c).d / d.d, d = p1 - p0.
  const Point_2& c = *e.q0;
  const BoundedReal dx = BoundedReal::difference(p1.x(), p0.x()), dy = BoundedReal::difference(p1.y(), p0.y());
  const BoundedReal length = dx * dx + dy * dy;
  const BoundedReal from_p0 =
      BoundedReal::difference(c.x(), p0.x()) * dx + BoundedReal::difference(c.y(), p0.y()) * dy;
  const BoundedReal to_p1 = BoundedReal::difference(p1.x(), c.x()) * dx + BoundedReal::difference(p1.y(), c.y()) * dy;
  return {to_p1 / length, from_p0 / length};
}

Exact_rational exact_sphere_edge_parameter(const MutualTessellation& m, const TessellationNode& node, int side) {
  const MeshPlace& here = place_on(node, side);
  if (here.kind != MeshPlace::Kind::edge)
    throw PreconditionError("exact_sphere_edge_parameter: the node is not on an edge there");
  const std::vector<Point_3>& sphere = side == 0 ? m.sphere_a : m.sphere_b;
  const Q3 r = exact_direction(m, node);
  // (s0 + t (s1 - s0)) x r = 0; dotted with n = s0 x s1: t = -det[s0, r, n] / det[s1 - s0, r, n].
  const Q3 s0 = rational(sphere[here.corners[0]]), s1 = rational(sphere[here.corners[1]]);
  const Q3 n = cross(s0, s1);
  return -dot(cross(s0, r), n) / dot(cross(minus(s1, s0), r), n);
}

std::pair<Exact_rational, Exact_rational> exact_position(const MutualTessellation& m, const TessellationNode& node) {
  if (node.on_a.kind == MeshPlace::Kind::vertex) {
    const Point_2& p = m.uv_a[node.on_a.corners[0]];
    return {Q(p.x()), Q(p.y())};
  }
  if (node.on_b.kind == MeshPlace::Kind::vertex) {
    const Point_2& p = m.uv_b[node.on_b.corners[0]];
    return {Q(p.x()), Q(p.y())};
  }
  const Q t = exact_edge_parameter(m, node, 0);
  const Point_2& a0 = m.uv_a[node.on_a.corners[0]];
  const Point_2& a1 = m.uv_a[node.on_a.corners[1]];
  return {Q(a0.x()) + t * (Q(a1.x()) - Q(a0.x())), Q(a0.y()) + t * (Q(a1.y()) - Q(a0.y()))};
}

// A planar point's barycentric weights in a face of `side`, as ratios of determinants
// evaluated by `det` (exact rationals or bounded double-doubles: the same expression).
template <class Det>
auto planar_face_weights(const MutualTessellation& m, const MeshPlace& place, int side, const Point_2& point, Det det,
                         const char* caller) {
  if (place.kind != MeshPlace::Kind::face) throw PreconditionError(std::string(caller) + ": the place is not a face");
  const std::vector<Point_2>& uv = uv_of(m, side);
  const Point_2 &p0 = uv[place.corners[0]], &p1 = uv[place.corners[1]], &p2 = uv[place.corners[2]];
  using Weight = decltype(det(p0, p1, p2));
  const Weight whole = det(p0, p1, p2);
  return std::array<Weight, 3>{det(p1, p2, point) / whole, det(p2, p0, point) / whole,
                                        det(p0, p1, point) / whole};
}

std::array<Exact_rational, 3> exact_face_weights(const MutualTessellation& m, const MeshPlace& place, int side,
                                                const Point_2& point) {
  return planar_face_weights(m, place, side, point, det, "exact_face_weights");
}

std::array<BoundedReal, 3> bounded_face_weights(const MutualTessellation& m, const MeshPlace& place, int side,
                                                const Point_2& point) {
  return planar_face_weights(m, place, side, point, bounded_det_2, "bounded_face_weights");
}

std::array<Exact_rational, 3> exact_sphere_face_weights(const MutualTessellation& m, const MeshPlace& place, int side,
                                                       const std::array<Exact_rational, 3>& r) {
  if (place.kind != MeshPlace::Kind::face) throw PreconditionError("exact_sphere_face_weights: the place is not a face");
  const std::vector<Point_3>& sphere = side == 0 ? m.sphere_a : m.sphere_b;
  const Q3 s0 = rational(sphere[place.corners[0]]), s1 = rational(sphere[place.corners[1]]), s2 = rational(sphere[place.corners[2]]);
  const Q w0 = dot(r, cross(s1, s2)), w1 = dot(s0, cross(r, s2)), w2 = dot(s0, cross(s1, r));
  const Q sum = w0 + w1 + w2;
  return {w0 / sum, w1 / sum, w2 / sum};
}

}  // namespace ism
