// InterSurfaceMap: a bijective piecewise-linear map between two triangle meshes A and
// B, stored as their mutual tessellation (Schreiner et al. 2004, slide 9) expressed on
// the ORIGINAL meshes, in numbers that are exact by definition.
//
// A node is one point known on both surfaces: on each mesh it is a vertex, a point on
// an edge or a point inside a face, given by homogeneous weights in doubles over the
// element's corners: the point IS (sum w_i p_i) / (sum w_i), evaluated exactly. So the
// stored doubles define the map; nothing is rounded after writing, and the
// certificate (validation/map_certificate.h) reasons about exactly these numbers.
//
// A cell is a polygon inside one face of A and one face of B, its nodes listed
// counterclockwise (in both faces, since both meshes are oriented and the map keeps
// orientation). The map sends each triangle of the cell's fan from its first node,
// (n0, n_i, n_{i+1}), linearly from its A-face coordinates to its B-face coordinates.
// Cells of a true mutual tessellation are the intersections of an A-face with a
// B-face; a cell that cannot be fanned from any corner (straight angles) is split at an
// inner node, so two cells may name the same pair of faces.
//
// Invariants of a valid map (what the certificate proves): every fan triangle is
// strictly counterclockwise in both faces; the cells tile every face of A and every
// face of B; every vertex of A and of B is exactly one node.
//
// The file format is docs/map-format.md (kernel/io/map_file.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/map_place.h"
#include "kernel/triangle_soup.h"

namespace ism {

struct MapNode {
  MapPlace on_a, on_b;
};

// The consistent partition a tile-based map was built from (Kanai et al. 2000;
// Schreiner et al. 2004, slides 11-12), expressed in the map's own nodes and cells:
// paths are chains of cell edges, patches are sets of cells.
struct MapPartition {
  std::vector<std::uint32_t> feature_nodes;  // per feature: its node
  struct Path {
    std::uint32_t from = 0, to = 0;    // feature ids
    std::vector<std::uint32_t> nodes;  // from's node ... to's node
  };
  std::vector<Path> paths;
  std::vector<std::uint32_t> cell_patch;  // per cell
  std::size_t patches = 0;
};

// One of the two meshes, embedded so a map file is self-contained: the morph and the
// transfer need no other file, and `ism certify` checks the given meshes against the
// hash. Face corners are in the file's order.
struct MapMesh {
  std::vector<Point_3> points;
  std::vector<Triangle> triangles;
  std::uint64_t hash = 0;  // mesh_hash(points, triangles)
};

struct InterSurfaceMap {
  MapMesh mesh_a, mesh_b;
  std::string options_json;  // how the map was made, one line of JSON (informative only)
  std::vector<MapNode> nodes;
  // Cells in compressed rows: cell c has nodes cell_nodes[cell_offsets[c] ..
  // cell_offsets[c + 1]), and lies in face cell_face_a[c] of A and cell_face_b[c] of B.
  std::vector<std::uint32_t> cell_offsets{0};
  std::vector<std::uint32_t> cell_nodes;
  std::vector<std::uint32_t> cell_face_a, cell_face_b;
  bool has_partition = false;
  MapPartition partition;

  std::size_t cell_count() const { return cell_face_a.size(); }
  void add_cell(std::uint32_t face_a, std::uint32_t face_b, const std::vector<std::uint32_t>& nodes_ccw) {
    cell_nodes.insert(cell_nodes.end(), nodes_ccw.begin(), nodes_ccw.end());
    cell_offsets.push_back(static_cast<std::uint32_t>(cell_nodes.size()));
    cell_face_a.push_back(face_a);
    cell_face_b.push_back(face_b);
  }
};

}  // namespace ism
