// The map builder's filtered rounding (kernel/bounded_real.h, MapBuilder's
// rounded_canonical_place) against its exact path: the same map, byte for byte, on
// shared tile-map pairs and on planar overlays built to defeat the filter (vertices a
// few ulps off the other mesh's edges, shared lines, crossings next to endpoints),
// where the exact path must take over.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "algorithms/map/map_from_overlay.h"
#include "algorithms/map/tile_map.h"
#include "algorithms/overlay/overlay.h"
#include "algorithms/partition/consistent_partition.h"
#include "algorithms/partition/feature_input.h"
#include "kernel/io/map_file.h"
#include "kernel/io/read_mesh.h"
#include "tests/test_paths.h"
#include "validation/map_certificate.h"
#include "validation/partition_certificate.h"

namespace ism {
namespace {

struct Embedded {
  Mesh mesh;
  std::vector<Point_2> uv;
};

// An n x n grid of the unit square, each quad split along its diagonal; `move` places
// each interior vertex (i, j) given its regular position.
Embedded square_grid(int n, const std::function<Point_2(int, int, const Point_2&)>& move) {
  Embedded out;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      Point_2 p(double(i) / n, double(j) / n);
      if (i > 0 && j > 0 && i < n && j < n) p = move(i, j, p);
      out.uv.push_back(p);
      out.mesh.add_vertex(Point_3(p.x(), p.y(), 0.05 * std::sin(3.0 * i + j)));
    }
  const auto at = [n](int i, int j) { return Vertex_index(static_cast<std::uint32_t>(j * (n + 1) + i)); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      out.mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      out.mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return out;
}

struct Built {
  InterSurfaceMap map;
  std::size_t exact = 0;
};

Built build(const Embedded& a, const Embedded& b, bool filtered) {
  const MutualTessellation m = overlay_planar({a.mesh, a.uv}, {b.mesh, b.uv});
  MapBuilder builder(mesh_points(a.mesh), mesh_triangles(a.mesh), mesh_points(b.mesh), mesh_triangles(b.mesh));
  add_overlay(builder, m, OverlayDomain::planar, a.mesh, identity_refinement(a.mesh), b.mesh,
              identity_refinement(b.mesh), 0, filtered);
  Built out;
  out.exact = builder.nodes_exact();
  out.map = builder.finish("{}");
  return out;
}

// Returns the node evaluations the exact path took with the filter on.
std::size_t require_same_map(const Embedded& a, const Embedded& b) {
  const Built exact = build(a, b, false), filtered = build(a, b, true);
  REQUIRE(exact.exact == exact.map.nodes.size());  // every node rounded from rationals
  REQUIRE(format_map(filtered.map) == format_map(exact.map));
  REQUIRE(certify_map(filtered.map).valid);
  return filtered.exact;
}

}  // namespace

TEST_CASE("filtered places: generic planar overlays round every node without rationals", "[map][filtered]") {
  const Embedded a = square_grid(9, [](int, int, const Point_2& p) { return p; });
  const Embedded b = square_grid(13, [](int i, int j, const Point_2& p) {
    return Point_2(p.x() + 0.011 * std::sin(1.7 * i + 0.3 * j), p.y() + 0.013 * std::cos(0.4 * i + 2.1 * j));
  });
  CHECK(require_same_map(a, b) == 0);
}

TEST_CASE("filtered places: vertices ulps off the other mesh's edges take the exact path, same bytes",
          "[map][filtered][degenerate]") {
  // B's interior vertices on A's grid lines and diagonals, moved by 0 to 3 ulps: edge
  // parameters and face weights of a few units of 2^-53, crossings at the ends of edges.
  const Embedded a = square_grid(6, [](int, int, const Point_2& p) { return p; });
  const Embedded b = square_grid(12, [](int i, int j, const Point_2& p) {
    double x = p.x(), y = p.y();
    for (int k = 0; k < (i + 2 * j) % 4; ++k) x = std::nextafter(x, 1.0);
    for (int k = 0; k < (2 * i + j) % 3; ++k) y = std::nextafter(y, 0.0);
    return Point_2(x, y);
  });
  const std::size_t exact = require_same_map(a, b);
  INFO(exact << " node evaluations took the exact path");
  CHECK(exact > 0);  // the exact path was needed and agreed
  // Shared lines and vertices: every coarse edge overlaps fine edges.
  require_same_map(a, square_grid(12, [](int, int, const Point_2& p) { return p; }));
}

TEST_CASE("filtered places: tile maps of shared pairs are the exact path's, byte for byte", "[map][filtered][tile_map]") {
  const std::string h = "HomologyInference/";
  const auto check = [](const std::string& file_a, const std::string& file_b, const FeaturePairs& pairs) {
    INFO(file_a << " <-> " << file_b);
    const Mesh a = read_mesh(file_a), b = read_mesh(file_b);
    PartitionOptions partition_options;
    partition_options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
    const MeshPartition partition = partition_consistently(a, b, pairs, partition_options);
    REQUIRE(partition.legal());
    TileMapOptions options;
    options.filtered_places = false;
    const TileMapResult exact = map_tiles(partition, a, b, "{}", options);
    options.filtered_places = true;
    const TileMapResult filtered = map_tiles(partition, a, b, "{}", options);
    REQUIRE(format_map(filtered.map) == format_map(exact.map));
    // Left to the exact path: the partition's features and path samples (exact by
    // construction) and what the filter could not prove, a small part of the nodes.
    INFO(filtered.nodes_exact << " of " << exact.nodes_exact << " node evaluations exact");
    CHECK(filtered.nodes_filtered > 0.9 * exact.nodes_exact);
  };
  SECTION("bob and donut (genus 1)") {
    check(test::shared_mesh(h + "bob_tri.obj"), test::shared_mesh(h + "donut.obj"),
          pair_landmarks(read_landmarks(test::shared_mesh(h + "bob_tri_donut.pinned")),
                         read_landmarks(test::shared_mesh(h + "donut_bob.pinned")), h + "donut_bob.pinned"));
  }
  SECTION("nefertiti and blob (boundary)") {
    check(test::shared_mesh("cgal/nefertiti.off"), test::shared_mesh("cgal/blob.off"),
          read_feature_pairs(test::fixture("partition/nefertiti_blob.pairs")));
  }
}

}  // namespace ism
