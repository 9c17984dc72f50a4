#include "tests/manifest.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "tests/test_paths.h"

namespace ism::test {
namespace {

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

}  // namespace

std::vector<ManifestRow> read_manifest() {
  std::ifstream in(shared_mesh("MANIFEST.md"));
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
  REQUIRE(rows.size() >= 50);
  return rows;
}

}  // namespace ism::test
