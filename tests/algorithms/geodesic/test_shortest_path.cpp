// Approximate geodesics on the Steiner graph (Kanai et al. 2000): on a flat mesh the
// exact geodesic is the straight segment, so every traced path is at least as long,
// and with the graph's two or three points per edge it is within a few percent; paths
// are well formed (consecutive points on a common face, lengths that add up), avoid
// blocked vertices, are deterministic, and are the paths of a textbook Dijkstra (a
// binary heap of (distance, node) entries with lazy deletion) bit for bit.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <queue>

#include "algorithms/geodesic/shortest_path.h"
#include "kernel/io/read_mesh.h"
#include "kernel/mesh.h"
#include "tests/brute_force_overlay.h"
#include "tests/algorithms/geodesic/traced_paths.h"
#include "tests/test_paths.h"

namespace ism {
namespace {

Mesh flat_grid(int n) {
  TriangleSoup soup;
  test::square_grid(n, false, soup.points, soup.triangles);
  return build_mesh(soup);
}

using test::position;
using test::trace;

// The reference: settles nodes in (distance, node id) order from a lazy binary heap,
// with the tracer's rules for targets (reached, never passed) and blocked vertices.
// The node sequence of the shortest path to each target, or empty when unreached.
std::vector<std::pair<double, std::vector<std::uint32_t>>> textbook_paths(const SteinerGraph& g, std::uint32_t source,
                                                                          const std::vector<std::uint32_t>& targets,
                                                                          const std::vector<char>& blocked, bool first_only) {
  const std::size_t n = g.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> pred(n, std::numeric_limits<std::uint32_t>::max());
  std::vector<char> done(n, 0), is_target(n, 0);
  for (std::uint32_t t : targets) is_target[t] = 1;
  std::size_t remaining = targets.size();
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  dist[source] = 0;
  heap.push({0.0, source});
  while (!heap.empty() && remaining > 0) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (done[u]) continue;
    done[u] = 1;
    if (u != source && is_target[u]) {
      --remaining;
      if (first_only) break;
      continue;
    }
    for_each_arc(g, u, [&](const SteinerArc& arc) {
      const std::uint32_t w = arc.to;
      if (done[w] || (!is_target[w] && (w == source || (g.is_vertex(w) && blocked[w])))) return;
      const double nd = d + std::sqrt(CGAL::squared_distance(g.node_position[u], g.node_position[w]));
      if (nd < dist[w]) dist[w] = nd, pred[w] = u, heap.push({nd, w});
    });
  }
  std::vector<std::pair<double, std::vector<std::uint32_t>>> out;
  for (std::uint32_t t : targets) {
    std::vector<std::uint32_t> nodes;
    if (done[t])
      for (std::uint32_t x = t; x != std::numeric_limits<std::uint32_t>::max(); x = pred[x]) nodes.insert(nodes.begin(), x);
    out.emplace_back(dist[t], nodes);
  }
  return out;
}

// The graph node a path point is.
std::uint32_t node_of(const SurfacePoint& p, const SteinerGraph& g) {
  if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) return v->vertex.idx();
  const auto& e = std::get<SurfacePoint::OnEdge>(p.where);
  const Edge_index edge = g.mesh->edge(e.halfedge);
  const std::uint32_t k = g.points[edge.idx()];
  return g.first_node[edge.idx()] + static_cast<std::uint32_t>(std::lround(e.t * (k + 1))) - 1;
}

void require_textbook_paths(const Mesh& m, int points_per_edge, int queries) {
  SteinerGraphOptions options;
  options.max_points_per_edge = points_per_edge;
  const SteinerGraph g = build_steiner_graph(m, {}, options);
  const std::uint32_t nv = static_cast<std::uint32_t>(m.number_of_vertices());
  std::vector<char> blocked(nv, 0);
  for (std::uint32_t v = 0; v < nv; v += 7) blocked[v] = 1;  // a sprinkle of blocked vertices
  for (int q = 0; q < queries; ++q) {
    // Deterministic spread of sources and targets; some queries stop at the first target.
    const std::uint32_t source = (q * 2654435761u) % nv | 1;
    std::vector<std::uint32_t> targets;
    for (int t = 1; t <= 1 + q % 4; ++t) {
      const std::uint32_t target = (source + t * 40503u * (q + 1)) % nv;
      if (target != source && std::find(targets.begin(), targets.end(), target) == targets.end()) targets.push_back(target);
    }
    const bool first_only = q % 2 == 0;
    PathQuery query;
    query.source = Vertex_index(source);
    for (std::uint32_t t : targets) query.targets.push_back(Vertex_index(t));
    query.blocked_vertex = &blocked;
    query.stop_at_first_target = first_only;
    const auto traced = trace_shortest_paths(g, query);
    const auto reference = textbook_paths(g, source, targets, blocked, first_only);
    REQUIRE(traced.size() == reference.size());
    for (std::size_t t = 0; t < traced.size(); ++t) {
      INFO("query " << q << ", target " << targets[t]);
      REQUIRE(traced[t].has_value() == !reference[t].second.empty());
      if (!traced[t]) continue;
      CHECK(traced[t]->length == reference[t].first);  // bit for bit
      std::vector<std::uint32_t> nodes;
      for (const SurfacePoint& p : traced[t]->points) nodes.push_back(node_of(p, g));
      CHECK(nodes == reference[t].second);
    }
  }
}

}  // namespace

TEST_CASE("Steiner paths are a textbook Dijkstra's, bit for bit, ties included", "[algorithms][geodesic]") {
  // A uniform grid has many paths of exactly equal length: the order ties are broken
  // in (node id) decides which one is returned.
  require_textbook_paths(flat_grid(12), 2, 40);
  require_textbook_paths(read_mesh(test::shared_mesh("cgal/elephant.off")), 3, 24);
}

TEST_CASE("with no Steiner point the graph is the mesh's edge graph", "[algorithms][geodesic]") {
  const Mesh m = read_mesh(test::shared_mesh("cgal/elephant.off"));
  SteinerGraphOptions options;
  options.max_points_per_edge = 0;
  const SteinerGraph g = build_steiner_graph(m, {}, options);
  REQUIRE(g.size() == m.number_of_vertices());
  for (Vertex_index v : m.vertices()) {
    std::vector<std::uint32_t> reached, neighbours;
    for_each_arc(g, v.idx(), [&](const SteinerArc& arc) {
      CHECK(arc.face == Face_index());
      CHECK(m.source(arc.along) == v);
      reached.push_back(arc.to);
    });
    for (Vertex_index w : CGAL::vertices_around_target(m.halfedge(v), m)) neighbours.push_back(w.idx());
    std::sort(reached.begin(), reached.end());
    std::sort(neighbours.begin(), neighbours.end());
    CHECK(reached == neighbours);
  }
  require_textbook_paths(m, 0, 24);
  const auto path = trace(m, 0, Vertex_index(0), Vertex_index(100));
  REQUIRE(path.has_value());
  for (const SurfacePoint& p : path->points) CHECK(p.is_vertex());
  for (Halfedge_index h : path->along) CHECK(h != Halfedge_index());
}

TEST_CASE("Steiner paths on a flat square: never shorter than the segment, within a few percent of it",
          "[algorithms][geodesic]") {
  const int n = 8;
  const Mesh m = flat_grid(n);
  // From corner (1, 0) to corner (0, 1): against the grid's diagonals, so no chain of
  // edges is straight.
  const Vertex_index from(n), to(n * (n + 1));
  const double exact = std::sqrt(2.0);
  // The points per edge follow the edge's length against the mean, capped by k; on this
  // uniform grid k >= 3 changes nothing, and k = 1 puts the midpoints exactly on the
  // segment (it crosses each diagonal at its middle).
  for (const int k : {1, 2, 4}) {
    const std::optional<TracedPath> path = trace(m, k, from, to);
    REQUIRE(path);
    INFO(k << " Steiner points per edge: " << path->length);
    CHECK(path->length >= exact * (1 - 1e-12));
    CHECK(path->length <= exact * 1.06);
    if (k == 1) CHECK(path->length == Approx(exact).epsilon(1e-12));
    // Well formed: ends, consecutive points on the face (or edge) it says, lengths add up.
    REQUIRE(path->points.size() == path->faces.size() + 1);
    CHECK(std::get<SurfacePoint::OnVertex>(path->points.front().where).vertex == from);
    CHECK(std::get<SurfacePoint::OnVertex>(path->points.back().where).vertex == to);
    double sum = 0;
    for (std::size_t i = 0; i + 1 < path->points.size(); ++i)
      sum += std::sqrt(CGAL::squared_distance(position(path->points[i], m), position(path->points[i + 1], m)));
    CHECK(sum == Approx(path->length).epsilon(1e-12));
  }
  // Deterministic.
  CHECK(trace(m, 4, from, to)->length == trace(m, 4, from, to)->length);
}

TEST_CASE("Steiner paths never pass a blocked vertex", "[algorithms][geodesic]") {
  const int n = 4;
  const Mesh m = flat_grid(n);
  // Block the middle column except its ends: the path from left to right must go round.
  std::vector<char> blocked(m.number_of_vertices(), 0);
  for (int j = 1; j < n; ++j) blocked[static_cast<std::size_t>(j * (n + 1) + n / 2)] = 1;
  const Vertex_index from((n / 2) * (n + 1)), to((n / 2) * (n + 1) + n);
  const std::optional<TracedPath> free = trace(m, 2, from, to), detour = trace(m, 2, from, to, &blocked);
  REQUIRE(free);
  REQUIRE(detour);
  for (const SurfacePoint& p : detour->points)
    if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) CHECK_FALSE(blocked[v->vertex.idx()]);
  CHECK(free->length == Approx(1.0).epsilon(1e-12));  // straight along the middle row
  CHECK(detour->length > free->length);
}

}  // namespace ism
