// Every mesh in ../shared/data/meshes/MANIFEST.md: ISM's counts, genus, boundary
// loops, components, Euler characteristic and manifoldness equal the manifest's.
// The test reads the manifest itself, so a mesh added there is covered here.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>

#include "kernel/io/read_mesh.h"
#include "kernel/topology.h"
#include "tests/test_paths.h"

namespace {

struct ManifestRow {
  std::string file;
  std::size_t vertices = 0, faces = 0;
  std::string genus;  // a number, or "n/a ..." for non-manifold meshes
  std::size_t boundary_loops = 0, components = 0;
  long long euler = 0;
  bool manifold = false;
  std::string notes;
};

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, '|')) {
    const auto begin = cell.find_first_not_of(' ');
    const auto end = cell.find_last_not_of(' ');
    cells.push_back(begin == std::string::npos ? "" : cell.substr(begin, end - begin + 1));
  }
  return cells;  // cells[0] is the empty text before the first '|'
}

// The rows of the "## Meshes" table.
std::vector<ManifestRow> read_manifest() {
  std::ifstream in(ism::test::shared_mesh("MANIFEST.md"));
  REQUIRE(in);
  std::vector<ManifestRow> rows;
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) in_table = (line == "## Meshes");
    if (!in_table || line.rfind("| ", 0) != 0 || line.rfind("| file", 0) == 0) continue;
    const std::vector<std::string> c = split_cells(line);
    REQUIRE(c.size() >= 12);
    ManifestRow row;
    row.file = c[1];
    row.vertices = std::stoul(c[4]);
    row.faces = std::stoul(c[5]);
    row.genus = c[6];
    row.boundary_loops = std::stoul(c[7]);
    row.components = std::stoul(c[8]);
    row.euler = std::stoll(c[9]);
    row.manifold = (c[10] == "yes");
    row.notes = c.size() > 11 ? c[11] : "";
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("ism agrees with the manifest on every shared mesh", "[kernel][topology][shared]") {
  const std::vector<ManifestRow> rows = read_manifest();
  REQUIRE(rows.size() >= 50);
  const std::regex per_component("per-component genus ([0-9, ]+)");
  for (const ManifestRow& row : rows) {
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
