#include "kernel/mutual_tessellation.h"

#include "kernel/error.h"

namespace ism {
namespace {

using Q = Exact_rational;

Q det(const Point_2& a, const Point_2& b, const Point_2& c) {
  const Q ax(a.x()), ay(a.y());
  return (Q(b.x()) - ax) * (Q(c.y()) - ay) - (Q(b.y()) - ay) * (Q(c.x()) - ax);
}

const std::vector<Point_2>& uv_of(const MutualTessellation& m, int side) { return side == 0 ? m.uv_a : m.uv_b; }
const MeshPlace& place_on(const TessellationNode& node, int side) { return side == 0 ? node.on_a : node.on_b; }

}  // namespace

Exact_rational exact_edge_parameter(const MutualTessellation& m, const TessellationNode& node, int side) {
  const MeshPlace& here = place_on(node, side);
  if (here.kind != MeshPlace::Kind::edge) throw PreconditionError("exact_edge_parameter: the node is not on an edge there");
  const Point_2& p0 = uv_of(m, side)[here.corners[0]];
  const Point_2& p1 = uv_of(m, side)[here.corners[1]];
  const MeshPlace& there = place_on(node, 1 - side);
  if (there.kind == MeshPlace::Kind::edge) {
    // A crossing: where the other edge's line cuts this one.
    const Point_2& q0 = uv_of(m, 1 - side)[there.corners[0]];
    const Point_2& q1 = uv_of(m, 1 - side)[there.corners[1]];
    const Q d0 = det(q0, q1, p0), d1 = det(q0, q1, p1);
    return d0 / (d0 - d1);
  }
  // A vertex of the other mesh on this edge: its projection parameter.
  const Point_2& c = uv_of(m, 1 - side)[there.corners[0]];
  const Q dx = Q(p1.x()) - Q(p0.x()), dy = Q(p1.y()) - Q(p0.y());
  return ((Q(c.x()) - Q(p0.x())) * dx + (Q(c.y()) - Q(p0.y())) * dy) / (dx * dx + dy * dy);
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

std::array<Exact_rational, 3> exact_face_weights(const MutualTessellation& m, const MeshPlace& place, int side,
                                                const Point_2& point) {
  if (place.kind != MeshPlace::Kind::face) throw PreconditionError("exact_face_weights: the place is not a face");
  const std::vector<Point_2>& uv = uv_of(m, side);
  const Point_2 &p0 = uv[place.corners[0]], &p1 = uv[place.corners[1]], &p2 = uv[place.corners[2]];
  const Q whole = det(p0, p1, p2);
  return {det(p1, p2, point) / whole, det(p2, p0, point) / whole, det(p0, p1, point) / whole};
}

}  // namespace ism
