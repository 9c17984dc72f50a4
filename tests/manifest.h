// The "## Meshes" table of ../shared/data/meshes/MANIFEST.md, for tests that cover
// every shared mesh of a kind.
#pragma once

#include <string>
#include <vector>

namespace ism::test {

struct ManifestRow {
  std::string file;  // relative to data/meshes
  std::size_t vertices = 0, faces = 0;
  std::string genus;  // a number, or "n/a ..." for non-manifold meshes
  std::size_t boundary_loops = 0, components = 0;
  long long euler = 0;
  bool manifold = false;
  std::string notes;

  bool is_closed_genus_0() const { return manifold && components == 1 && boundary_loops == 0 && genus == "0"; }
  bool is_disk() const { return manifold && components == 1 && boundary_loops == 1 && genus == "0"; }
};

std::vector<ManifestRow> read_manifest();

}  // namespace ism::test
