// Shortening Steiner paths to locally shortest geodesics: on a flat mesh the result is
// the straight segment whatever the triangulation; around a hole it bends exactly at
// the reflex corner; on curved meshes it is never shorter than CGAL's exact geodesic
// (Xin and Wang) and, from one Steiner point per edge or the bare edge graph, within a
// hair of it. Paths are well formed and never longer than what they started from.
#include <catch2/catch.hpp>

#include <CGAL/Surface_mesh_shortest_path.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "algorithms/geodesic/path_shortening.h"
#include "kernel/error.h"
#include "kernel/io/read_mesh.h"
#include "tests/algorithms/geodesic/traced_paths.h"
#include "tests/test_paths.h"

namespace ism {
namespace {

// An n x n grid of [0, 1]^2 with interior vertices jittered in the plane (diagonals
// alternate by a hash), lifted by `height(x, y)`; cells inside `hole` are left out.
template <class Height, class Hole>
Mesh grid_mesh(int n, Height height, Hole hole, std::uint32_t seed = 7) {
  Mesh m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = double(i) / n, y = double(j) / n;
      const bool inner = i > 0 && j > 0 && i < n && j < n;
      const double dx = jitter(rng) / n, dy = jitter(rng) / n;
      if (inner && !hole(x - 0.5 / n, y - 0.5 / n) && !hole(x + 0.5 / n, y + 0.5 / n) &&
          !hole(x - 0.5 / n, y + 0.5 / n) && !hole(x + 0.5 / n, y - 0.5 / n))
        x += dx, y += dy;
      m.add_vertex(Point_3(x, y, height(x, y)));
    }
  const auto at = [n](int i, int j) { return Vertex_index(static_cast<std::uint32_t>(j * (n + 1) + i)); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (hole((i + 0.5) / n, (j + 0.5) / n)) continue;
      if ((i * 7 + j * 3) % 2 == 0) {
        m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        m.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        m.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  return m;
}

Mesh flat(int n) {
  return grid_mesh(n, [](double, double) { return 0.0; }, [](double, double) { return false; });
}

using test::position;

TracedPath steiner_path(const Mesh& m, int k, Vertex_index from, Vertex_index to) {
  auto path = test::trace(m, k, from, to);
  REQUIRE(path.has_value());
  return *path;
}

bool on_face(const SurfacePoint& p, Face_index f, const Mesh& m) {
  if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) {
    for (Vertex_index c : CGAL::vertices_around_face(m.halfedge(f), m))
      if (c == v->vertex) return true;
    return false;
  }
  const Halfedge_index h = std::get<SurfacePoint::OnEdge>(p.where).halfedge;
  return m.face(h) == f || m.face(m.opposite(h)) == f;
}

// Well formed: from `from` to `to`, each segment inside its face or along its edge, and
// its length the sum of its segments.
void check_well_formed(const TracedPath& path, const Mesh& m, Vertex_index from, Vertex_index to) {
  REQUIRE(path.points.size() >= 2);
  REQUIRE(path.faces.size() + 1 == path.points.size());
  REQUIRE(path.along.size() == path.faces.size());
  CHECK(std::get<SurfacePoint::OnVertex>(path.points.front().where).vertex == from);
  CHECK(std::get<SurfacePoint::OnVertex>(path.points.back().where).vertex == to);
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    if (path.faces[i] != Face_index()) {
      CHECK(on_face(path.points[i], path.faces[i], m));
      CHECK(on_face(path.points[i + 1], path.faces[i], m));
    } else {
      const Halfedge_index h = path.along[i];
      CHECK(position(path.points[i], m) == m.point(m.source(h)));
      CHECK(position(path.points[i + 1], m) == m.point(m.target(h)));
    }
    if (const auto* e = std::get_if<SurfacePoint::OnEdge>(&path.points[i].where)) {
      CHECK(e->t >= 0.0);
      CHECK(e->t <= 1.0);
    }
    sum += std::sqrt(CGAL::squared_distance(position(path.points[i], m), position(path.points[i + 1], m)));
  }
  CHECK(sum == Approx(path.length).epsilon(1e-9));
}

using ShortestPaths = CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>>;

}  // namespace

TEST_CASE("a shortened path on a flat mesh is the straight segment, from any Steiner path", "[geodesic]") {
  const Mesh m = flat(12);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(m.number_of_vertices() - 1));
  for (int trial = 0; trial < 30; ++trial) {
    const Vertex_index a(pick(rng)), b(pick(rng));
    if (a == b) continue;
    const double straight = std::sqrt(CGAL::squared_distance(m.point(a), m.point(b)));
    for (int k : {0, 1, 3}) {
      const TracedPath steiner = steiner_path(m, k, a, b);
      const ShortenedPath shortened = shorten_path(m, steiner);
      INFO("trial " << trial << ", k = " << k << ", Steiner " << steiner.length);
      CHECK(shortened.path.length == Approx(straight).epsilon(1e-12));
      CHECK(shortened.path.length <= steiner.length * (1 + 1e-12));
      check_well_formed(shortened.path, m, a, b);
      // Straight: no vertex between the ends unless it lies on the segment.
      for (std::size_t i = 1; i + 1 < shortened.path.points.size(); ++i)
        if (shortened.path.points[i].is_vertex())
          CHECK(CGAL::squared_distance(Kernel::Segment_3(m.point(a), m.point(b)), position(shortened.path.points[i], m)) <
                1e-20);
    }
  }
}

TEST_CASE("around a hole a shortened path bends exactly at the reflex corner", "[geodesic]") {
  // The L-shaped domain [0, 1]^2 without the quadrant x, y > 1/2.
  const int n = 8;
  const Mesh m = grid_mesh(n, [](double, double) { return 0.0; }, [](double x, double y) { return x > 0.5 && y > 0.5; });
  const auto at = [n](int i, int j) { return Vertex_index(static_cast<std::uint32_t>(j * (n + 1) + i)); };
  const Vertex_index from = at(n, 2), to = at(2, n), corner = at(n / 2, n / 2);
  const double expected = std::sqrt(CGAL::squared_distance(m.point(from), m.point(corner))) +
                          std::sqrt(CGAL::squared_distance(m.point(corner), m.point(to)));
  for (int k : {0, 1, 2}) {
    const ShortenedPath shortened = shorten_path(m, steiner_path(m, k, from, to));
    INFO("k = " << k);
    CHECK(shortened.path.length == Approx(expected).epsilon(1e-12));
    check_well_formed(shortened.path, m, from, to);
    bool through_corner = false;
    for (const SurfacePoint& p : shortened.path.points)
      through_corner = through_corner || (p.is_vertex() && std::get<SurfacePoint::OnVertex>(p.where).vertex == corner);
    CHECK(through_corner);
  }
}

TEST_CASE("shortened paths are never shorter than CGAL's exact geodesics, and hardly longer", "[geodesic]") {
  // Bumps of both signs of curvature: geodesics must go around the hills' tops and
  // across saddles, so reroutes around vertices are needed (checked below).
  const Mesh bumpy = grid_mesh(
      24,
      [](double x, double y) {
        return 0.15 * std::exp(-40 * ((x - 0.35) * (x - 0.35) + (y - 0.4) * (y - 0.4))) -
               0.1 * std::exp(-30 * ((x - 0.7) * (x - 0.7) + (y - 0.65) * (y - 0.65))) + 0.05 * std::sin(6 * x * y);
      },
      [](double, double) { return false; });
  const Mesh bunny = read_mesh(test::shared_mesh("libigl-tutorial-data/bunny.off"));
  for (const Mesh* mesh : {&bumpy, &bunny}) {
    const Mesh& m = *mesh;
    const Vertex_index source(0);
    ShortestPaths exact(m);
    exact.add_source_point(source);
    exact.build_sequence_tree();
    std::mt19937 rng(11);
    std::uniform_int_distribution<std::uint32_t> pick(1, static_cast<std::uint32_t>(m.number_of_vertices() - 1));
    for (int k : {0, 1}) {
      double mean = 0.0, worst = 0.0;
      int flips = 0;
      const int trials = 20;
      for (int trial = 0; trial < trials; ++trial) {
        const Vertex_index target(pick(rng));
        const double reference = exact.shortest_distance_to_source_points(target).first;
        const TracedPath steiner = steiner_path(m, k, source, target);
        const ShortenedPath shortened = shorten_path(m, steiner);
        flips += shortened.flips;
        check_well_formed(shortened.path, m, source, target);
        const double error = shortened.path.length / reference - 1.0;
        INFO("mesh " << m.number_of_faces() << " faces, k = " << k << ", target " << target.idx());
        CHECK(error > -1e-9);  // no path on the surface is shorter than the geodesic
        CHECK(shortened.path.length <= steiner.length * (1 + 1e-12));
        mean += error / trials;
        worst = std::max(worst, error);
      }
      INFO("mesh " << m.number_of_faces() << " faces, k = " << k << ": mean " << mean << ", max " << worst);
      CHECK(flips > 0);
      CHECK(mean < 2e-3);
      CHECK(worst < 2e-2);
    }
  }
}

TEST_CASE("shortened paths are well formed and never longer on a mesh with boundary and on genus 4",
          "[geodesic]") {
  for (const char* file : {"cgal/nefertiti.off", "libigl-tutorial-data/fertility.off"}) {
    const Mesh m = read_mesh(test::shared_mesh(file));
    std::mt19937 rng(5);
    std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(m.number_of_vertices() - 1));
    for (int k : {0, 1}) {
      SteinerGraphOptions options;
      options.max_points_per_edge = k;
      const SteinerGraph graph = build_steiner_graph(m, {}, options);
      PathQuery query;
      query.source = Vertex_index(pick(rng));
      query.stop_at_first_target = false;
      while (query.targets.size() < 30) {
        const Vertex_index v(pick(rng));
        if (v != query.source && std::find(query.targets.begin(), query.targets.end(), v) == query.targets.end())
          query.targets.push_back(v);
      }
      const auto paths = trace_shortest_paths(graph, query);
      for (std::size_t t = 0; t < paths.size(); ++t) {
        INFO(file << ", k = " << k << ", target " << query.targets[t].idx());
        REQUIRE(paths[t].has_value());
        const ShortenedPath shortened = shorten_path(m, *paths[t]);
        CHECK(shortened.path.length <= paths[t]->length * (1 + 1e-12));
        check_well_formed(shortened.path, m, query.source, query.targets[t]);
      }
    }
  }
}

TEST_CASE("a path that does not start at a vertex is refused", "[geodesic]") {
  const Mesh m = flat(4);
  TracedPath path = steiner_path(m, 1, Vertex_index(0), Vertex_index(24));
  path.points.front() = SurfacePoint::on_edge(m.halfedge(Edge_index(0)), 0.5);
  CHECK_THROWS_AS(shorten_path(m, path), PreconditionError);
}

}  // namespace ism
