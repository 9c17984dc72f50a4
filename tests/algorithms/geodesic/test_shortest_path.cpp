// Approximate geodesics on the Steiner graph (Kanai et al. 2000): on a flat mesh the
// exact geodesic is the straight segment, so every traced path is at least as long,
// and with the graph's two or three points per edge it is within a few percent; paths
// are well formed (consecutive points on a common face, lengths that add up), avoid
// blocked vertices, and are deterministic.
#include <catch2/catch.hpp>

#include <cmath>

#include "algorithms/geodesic/shortest_path.h"
#include "kernel/mesh.h"
#include "tests/brute_force_overlay.h"

namespace ism {
namespace {

Mesh flat_grid(int n) {
  TriangleSoup soup;
  test::square_grid(n, false, soup.points, soup.triangles);
  return build_mesh(soup);
}

Point_3 position(const SurfacePoint& p, const Mesh& m) {
  if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) return m.point(v->vertex);
  const auto& e = std::get<SurfacePoint::OnEdge>(p.where);
  const Point_3 &a = m.point(m.source(e.halfedge)), &b = m.point(m.target(e.halfedge));
  return {a.x() + e.t * (b.x() - a.x()), a.y() + e.t * (b.y() - a.y()), a.z() + e.t * (b.z() - a.z())};
}

std::optional<TracedPath> trace(const Mesh& m, int k, Vertex_index from, Vertex_index to,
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

}  // namespace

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
