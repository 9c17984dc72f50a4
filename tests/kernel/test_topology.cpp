// Topology facts on hand-built meshes whose answers are known by construction.
#include <catch2/catch.hpp>

#include "kernel/io/read_mesh.h"
#include "kernel/topology.h"
#include "tests/test_paths.h"

namespace {

ism::TopologyReport topology_of(const std::string& fixture) {
  return ism::analyze_topology(ism::read_triangle_soup(ism::test::fixture("topology/" + fixture)));
}

}  // namespace

TEST_CASE("a closed cube is a consistently oriented sphere", "[kernel][topology]") {
  const auto t = topology_of("cube_relative_quads.obj");
  CHECK(t.vertices == 8);
  CHECK(t.edges == 18);
  CHECK(t.euler_characteristic == 2);
  CHECK(t.genus() == 0);
  CHECK(t.boundary_loops == 0);
  CHECK(t.components.size() == 1);
  CHECK(t.manifold());
  CHECK(t.consistently_oriented());
  CHECK(t.mapping_problems().empty());
}

TEST_CASE("a non-manifold edge is found and leaves the genus undefined", "[kernel][topology]") {
  const auto t = topology_of("non_manifold_edge.obj");
  REQUIRE(t.non_manifold_edges.size() == 1);
  CHECK(t.non_manifold_edges[0] == std::pair<ism::Index, ism::Index>{0, 1});
  CHECK_FALSE(t.manifold());
  CHECK_FALSE(t.genus().has_value());
  CHECK_FALSE(t.mapping_problems().empty());
}

TEST_CASE("a bowtie vertex is non-manifold", "[kernel][topology]") {
  const auto t = topology_of("non_manifold_vertex.obj");
  CHECK(t.non_manifold_edges.empty());
  CHECK(t.non_manifold_vertices == std::vector<ism::Index>{0});
  CHECK_FALSE(t.manifold());
}

TEST_CASE("an inconsistently oriented pair is orientable but not oriented", "[kernel][topology]") {
  const auto t = topology_of("inconsistent_orientation.obj");
  CHECK(t.manifold());
  CHECK(t.orientable());
  CHECK(t.inconsistently_oriented_edges == 1);
  CHECK_FALSE(t.consistently_oriented());
  CHECK(t.genus() == 0);
}

TEST_CASE("a Moebius strip is not orientable", "[kernel][topology]") {
  const auto t = topology_of("moebius.obj");
  CHECK(t.manifold());
  CHECK(t.boundary_loops == 1);  // its boundary is one loop twice around
  CHECK(t.euler_characteristic == 0);
  CHECK_FALSE(t.orientable());
  CHECK_FALSE(t.genus().has_value());
}

TEST_CASE("duplicate, degenerate and unreferenced elements are listed", "[kernel][topology]") {
  const auto dup = topology_of("duplicate_face.obj");
  CHECK(dup.duplicate_faces == std::vector<std::size_t>{4});
  CHECK(dup.non_manifold_edges.size() == 3);  // the copy puts a third face on each edge
  const auto degenerate = topology_of("degenerate_face.obj");
  CHECK(degenerate.degenerate_faces == std::vector<std::size_t>{2});
  CHECK(degenerate.manifold());
  const auto unreferenced = topology_of("unreferenced_vertex.obj");
  CHECK(unreferenced.unreferenced_vertices == std::vector<ism::Index>{3});
  CHECK(unreferenced.vertices == 5);
  CHECK(unreferenced.components.size() == 1);
  CHECK(unreferenced.euler_characteristic == 2);
}

TEST_CASE("degeneracy is decided exactly, not by a tolerance", "[kernel][topology]") {
  // A sliver whose apex is one unit in the last place off the line: not degenerate;
  // the same triangle with the apex exactly on the line: degenerate.
  ism::TriangleSoup soup;
  const double off_line = std::nextafter(0.5, 1.0);
  soup.points = {{0, 0, 0}, {1, 1, 1}, {0.5, 0.5, off_line}, {0.5, 0.5, 0.5}};
  soup.triangles = {{0, 1, 2}, {0, 3, 1}};
  soup.source_face = {0, 1};
  soup.file_faces = 2;
  const auto t = ism::analyze_topology(soup);
  CHECK(t.degenerate_faces == std::vector<std::size_t>{1});
}

TEST_CASE("two disjoint tori have per-component genus", "[kernel][topology][shared]") {
  const auto t = ism::analyze_topology(ism::read_triangle_soup(ism::test::shared_mesh("cgal/knot2.off")));
  REQUIRE(t.components.size() == 2);
  CHECK(t.components[0].genus == 1);
  CHECK(t.components[1].genus == 1);
  CHECK(t.genus() == 2);
  CHECK_FALSE(t.mapping_problems().empty());
}
