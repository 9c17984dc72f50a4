// TriangleSoup: a mesh exactly as read from a file, before any topology is assumed.
//
// Invariants (established by the readers in kernel/io/):
//  - `points` are in the file's vertex order (landmark files name 0-based indices
//    into this order) and every coordinate is finite;
//  - every triangle names three distinct, in-range point indices;
//  - polygon faces were split into a fan from their first corner, so a k-gon
//    becomes triangles (c0 c1 c2), (c0 c2 c3), ...; `source_face[t]` names the
//    file face triangle t came from.
// Nothing about manifoldness or orientation is assumed: kernel/topology.h
// reports those facts, and kernel/mesh.h builds a halfedge mesh when they hold.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/kernels.h"

namespace ism {

using Index = std::uint32_t;
using Triangle = std::array<Index, 3>;

struct TriangleSoup {
  std::vector<Point_3> points;
  std::vector<Triangle> triangles;
  std::vector<Index> source_face;  // per triangle: index of the face in the file
  std::size_t file_faces = 0;      // faces as the file lists them (polygons count once)
  std::size_t polygons_triangulated = 0;  // file faces with more than three corners
  std::vector<std::string> warnings;       // one line each, e.g. about triangulation
};

}  // namespace ism
