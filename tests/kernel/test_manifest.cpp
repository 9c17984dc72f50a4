// Every mesh in ../shared/data/meshes/MANIFEST.md: ISM's counts, genus, boundary
// loops, components, Euler characteristic and manifoldness equal the manifest's.
// The test reads the manifest itself, so a mesh added there is covered here.
#include <catch2/catch.hpp>

#include <regex>
#include <sstream>

#include "kernel/io/read_mesh.h"
#include "kernel/topology.h"
#include "tests/manifest.h"
#include "tests/test_paths.h"

TEST_CASE("ism agrees with the manifest on every shared mesh", "[kernel][topology][shared]") {
  const std::vector<ism::test::ManifestRow> rows = ism::test::read_manifest();
  const std::regex per_component("per-component genus ([0-9, ]+)");
  for (const ism::test::ManifestRow& row : rows) {
    INFO(row.file);
    const ism::TriangleSoup soup = ism::read_triangle_soup(ism::test::shared_mesh(row.file));
    const ism::TopologyReport t = ism::analyze_topology(soup);
    CHECK(t.vertices == row.vertices);
    CHECK(soup.file_faces == row.faces);  // the manifest counts polygons as the file has them
    CHECK(t.boundary_loops == row.boundary_loops);
    CHECK(t.components.size() == row.components);
    CHECK(t.euler_characteristic == row.euler);
    CHECK(t.manifold() == row.manifold);
    if (row.genus.rfind("n/a", 0) == 0) {
      CHECK_FALSE(t.genus().has_value());
    } else {
      CHECK(t.genus() == std::stoll(row.genus));
    }
    std::smatch m;
    if (std::regex_search(row.notes, m, per_component)) {
      std::stringstream list(m[1].str());
      std::string g;
      std::size_t c = 0;
      while (std::getline(list, g, ',')) {
        REQUIRE(c < t.components.size());
        CHECK(t.components[c++].genus == std::stoll(g));
      }
    }
    const bool polygonal = row.notes.find("polygon faces") != std::string::npos;
    CHECK((soup.polygons_triangulated > 0) == polygonal);
  }
}
