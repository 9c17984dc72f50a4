#include "algorithms/geodesic/shortest_path.h"

#include <cmath>
#include <limits>
#include <queue>

namespace ism {
namespace {

constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

// The face an arc uses at a vertex endpoint: its own face, or a face beside the edge it
// runs along (both faces beside a non-network edge lie in the same sector).
Face_index arc_face_at(const Mesh& m, const SteinerArc& arc) {
  if (arc.face != Face_index()) return arc.face;
  const Face_index f = m.face(arc.along);
  return f != Face_index() ? f : m.face(m.opposite(arc.along));
}

bool allowed(const std::vector<char>* faces, Face_index f) {
  return faces == nullptr || (f != Face_index() && (*faces)[f.idx()]);
}

}  // namespace

std::vector<std::optional<TracedPath>> trace_shortest_paths(const SteinerGraph& g, const PathQuery& q) {
  const Mesh& m = *g.mesh;
  const std::size_t n = g.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> pred(n, none);
  std::vector<SteinerArc> pred_arc(n);
  std::vector<char> done(n, 0), is_target(m.number_of_vertices(), 0);
  for (Vertex_index t : q.targets) is_target[t.idx()] = 1;
  std::size_t remaining = q.targets.size();
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  const std::uint32_t s = q.source.idx();
  dist[s] = 0.0;
  heap.push({0.0, s});
  while (!heap.empty() && remaining > 0) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (done[u]) continue;
    done[u] = 1;
    if (u != s && g.is_vertex(u) && is_target[u]) {
      --remaining;
      if (q.stop_at_first_target) break;
      continue;  // targets are endpoints, never passed through
    }
    for_each_arc(g, u, [&](const SteinerArc& arc) {
      const std::uint32_t w = arc.to;
      if (done[w]) return;
      if (u == s && !allowed(q.source_faces, arc_face_at(m, arc))) return;
      if (g.is_vertex(w)) {
        const bool target = is_target[w] != 0;
        if (!target && w == s) return;
        if (!target && q.blocked_vertex != nullptr && (*q.blocked_vertex)[w]) return;
        if (target && !allowed(q.target_faces, arc_face_at(m, arc))) return;
      }
      const double nd = d + std::sqrt(CGAL::squared_distance(g.node_position[u], g.node_position[w]));
      if (nd < dist[w]) {
        dist[w] = nd;
        pred[w] = u;
        pred_arc[w] = arc;
        heap.push({nd, w});
      }
    });
  }
  std::vector<std::optional<TracedPath>> result;
  for (Vertex_index t : q.targets) {
    const std::uint32_t ti = t.idx();
    if (!done[ti] || ti == s) {
      result.emplace_back();
      continue;
    }
    std::vector<std::uint32_t> nodes;
    for (std::uint32_t x = ti; x != none; x = pred[x]) nodes.push_back(x);
    TracedPath path;
    path.length = dist[ti];
    for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {
      const std::uint32_t x = *it;
      if (g.is_vertex(x)) {
        path.points.push_back(SurfacePoint::on_vertex(Vertex_index(x)));
      } else {
        const std::size_t k = x - m.number_of_vertices();
        path.points.push_back(SurfacePoint::on_edge(m.halfedge(Edge_index(g.node_edge[k])), g.node_t[k]));
      }
      if (it != nodes.rbegin()) {
        path.faces.push_back(pred_arc[x].face);
        path.along.push_back(pred_arc[x].along);
      }
    }
    result.push_back(std::move(path));
  }
  return result;
}

}  // namespace ism
