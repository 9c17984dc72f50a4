// How far a resampled surface is from its input: the symmetric Hausdorff distance by
// CGAL's Polygon_mesh_processing (approximate_symmetric_Hausdorff_distance), both
// surfaces sampled on a grid of the given spacing, so the value is deterministic.
// The one translation unit that compiles CGAL's AABB tree for it.
#pragma once

#include <vector>

#include "kernel/mesh.h"

namespace ism {

// Polygons are split into fans from their first corner.
// \pre points and faces form a triangulable surface mesh; spacing > 0.
double symmetric_hausdorff_distance(const Mesh& input, const std::vector<Point_3>& points,
                                    const std::vector<std::vector<Index>>& faces, double spacing);

// The length of the diagonal of the mesh's axis-aligned bounding box.
double bounding_box_diagonal(const Mesh& mesh);

}  // namespace ism
