#include "algorithms/geodesic/shortest_path.h"

#include <cmath>
#include <limits>
#include <algorithm>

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


// Dijkstra's per-node state, kept between queries of a thread: the partition tracer
// asks thousands of queries that each settle a small part of a graph of tens of
// thousands of nodes, and allocating and clearing the arrays per query (fresh pages,
// 14 us each on the machine this was measured on) cost more than the searches. A node's
// entries are valid only when its stamp is the current query's.
//
// The queue is a 4-ary min-heap of nodes on (distance, node id) with decrease-key. It
// pops nodes in the order the former binary heap of (distance, node) entries with lazy
// deletion did (that order is the lexicographic one, ties broken by node id, and a
// stale entry never came before its node's current one), so every path is the same;
// it holds each node once and is half as deep.
struct DijkstraState {
  std::uint32_t query = 0;
  std::vector<std::uint32_t> reached, settled;  // stamps: dist/pred set, node done
  std::vector<double> dist;
  std::vector<std::uint32_t> pred, slot;  // slot: a queued node's index in `heap`
  std::vector<SteinerArc> pred_arc;
  std::vector<char> is_target;  // by vertex; cleared after each query
  std::vector<std::uint32_t> heap;

  void start(std::size_t nodes, std::size_t vertices) {
    if (reached.size() < nodes) {
      reached.resize(nodes, 0), settled.resize(nodes, 0);
      dist.resize(nodes), pred.resize(nodes), slot.resize(nodes), pred_arc.resize(nodes);
    }
    if (is_target.size() < vertices) is_target.resize(vertices, 0);
    heap.clear();
    if (++query == 0) {  // the stamps wrapped around: forget every old one
      std::fill(reached.begin(), reached.end(), 0);
      std::fill(settled.begin(), settled.end(), 0);
      query = 1;
    }
  }
  double distance(std::uint32_t node) const {
    return reached[node] == query ? dist[node] : std::numeric_limits<double>::infinity();
  }
  bool done(std::uint32_t node) const { return settled[node] == query; }

  // Sets the node's distance and predecessor, queueing it or moving it up the queue.
  void relax(std::uint32_t node, double d, std::uint32_t from, const SteinerArc& arc) {
    const bool queued = reached[node] == query;
    reached[node] = query;
    dist[node] = d;
    pred[node] = from;
    pred_arc[node] = arc;
    if (!queued) {
      slot[node] = static_cast<std::uint32_t>(heap.size());
      heap.push_back(node);
    }
    sift_up(slot[node]);
  }
  std::uint32_t pop() {
    const std::uint32_t top = heap.front();
    settled[top] = query;
    const std::uint32_t last = heap.back();
    heap.pop_back();
    if (!heap.empty()) {
      place(0, last);
      sift_down(0);
    }
    return top;
  }

 private:
  bool before(std::uint32_t a, std::uint32_t b) const { return dist[a] < dist[b] || (dist[a] == dist[b] && a < b); }
  void place(std::size_t i, std::uint32_t node) {
    heap[i] = node;
    slot[node] = static_cast<std::uint32_t>(i);
  }
  void sift_up(std::size_t i) {
    const std::uint32_t node = heap[i];
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!before(node, heap[parent])) break;
      place(i, heap[parent]);
      i = parent;
    }
    place(i, node);
  }
  void sift_down(std::size_t i) {
    const std::uint32_t node = heap[i];
    const std::size_t size = heap.size();
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= size) break;
      std::size_t best = first;
      for (std::size_t c = first + 1; c < std::min(first + 4, size); ++c)
        if (before(heap[c], heap[best])) best = c;
      if (!before(heap[best], node)) break;
      place(i, heap[best]);
      i = best;
    }
    place(i, node);
  }
};

}  // namespace

std::vector<std::optional<TracedPath>> trace_shortest_paths(const SteinerGraph& g, const PathQuery& q) {
  const Mesh& m = *g.mesh;
  const std::size_t n = g.size();
  static thread_local DijkstraState per_thread;
  DijkstraState& state = per_thread;
  state.start(n, m.number_of_vertices());
  for (Vertex_index t : q.targets) state.is_target[t.idx()] = 1;
  const std::vector<char>& is_target = state.is_target;
  std::size_t remaining = q.targets.size();
  const std::uint32_t s = q.source.idx();
  state.relax(s, 0.0, none, SteinerArc{});
  while (!state.heap.empty() && remaining > 0) {
    const std::uint32_t u = state.pop();
    const double d = state.dist[u];
    if (u != s && g.is_vertex(u) && is_target[u]) {
      --remaining;
      if (q.stop_at_first_target) break;
      continue;  // targets are endpoints, never passed through
    }
    for_each_arc(g, u, [&](const SteinerArc& arc) {
      const std::uint32_t w = arc.to;
      if (state.done(w)) return;
      if (u == s && !allowed(q.source_faces, arc_face_at(m, arc))) return;
      if (g.is_vertex(w)) {
        const bool target = is_target[w] != 0;
        if (!target && w == s) return;
        if (!target && q.blocked_vertex != nullptr && (*q.blocked_vertex)[w]) return;
        if (target && !allowed(q.target_faces, arc_face_at(m, arc))) return;
      }
      const double nd = d + std::sqrt(CGAL::squared_distance(g.node_position[u], g.node_position[w]));
      if (nd < state.distance(w)) state.relax(w, nd, u, arc);
    });
  }
  for (Vertex_index t : q.targets) state.is_target[t.idx()] = 0;
  std::vector<std::optional<TracedPath>> result;
  for (Vertex_index t : q.targets) {
    const std::uint32_t ti = t.idx();
    if (!state.done(ti) || ti == s) {
      result.emplace_back();
      continue;
    }
    std::vector<std::uint32_t> nodes;
    for (std::uint32_t x = ti; x != none; x = state.pred[x]) nodes.push_back(x);
    TracedPath path;
    path.length = state.dist[ti];
    for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {
      const std::uint32_t x = *it;
      if (g.is_vertex(x)) {
        path.points.push_back(SurfacePoint::on_vertex(Vertex_index(x)));
      } else {
        const std::size_t k = x - m.number_of_vertices();
        path.points.push_back(SurfacePoint::on_edge(m.halfedge(Edge_index(g.node_edge[k])), g.node_t[k]));
      }
      if (it != nodes.rbegin()) {
        path.faces.push_back(state.pred_arc[x].face);
        path.along.push_back(state.pred_arc[x].along);
      }
    }
    result.push_back(std::move(path));
  }
  return result;
}

}  // namespace ism
