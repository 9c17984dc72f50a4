// Helpers of the geodesic tests: one Steiner path between two vertices, and the
// position of a path point.
#pragma once

#include <optional>

#include "algorithms/geodesic/shortest_path.h"

namespace ism::test {

inline std::optional<TracedPath> trace(const Mesh& m, int k, Vertex_index from, Vertex_index to,
                                       const std::vector<char>* blocked = nullptr) {
  SteinerGraphOptions options;
  options.max_points_per_edge = k;
  const SteinerGraph graph = build_steiner_graph(m, {}, options);
  PathQuery query;
  query.source = from;
  query.targets = {to};
  query.blocked_vertex = blocked;
  return trace_shortest_paths(graph, query).at(0);
}

// \pre p is a vertex or an edge point.
inline Point_3 position(const SurfacePoint& p, const Mesh& m) {
  if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) return m.point(v->vertex);
  const auto& e = std::get<SurfacePoint::OnEdge>(p.where);
  const Point_3 &a = m.point(m.source(e.halfedge)), &b = m.point(m.target(e.halfedge));
  return {a.x() + e.t * (b.x() - a.x()), a.y() + e.t * (b.y() - a.y()), a.z() + e.t * (b.z() - a.z())};
}

}  // namespace ism::test
