// Where a map sends the vertices of its meshes: every vertex of A and of B is a node of
// the map, whose other place is the vertex's image.
#pragma once

#include <vector>

#include "kernel/inter_surface_map.h"

namespace ism::experiments {

struct VertexImages {
  std::vector<Point_3> of_a_on_b;  // per vertex of A
  std::vector<Point_3> of_b_on_a;  // per vertex of B
};

// \throw PreconditionError when a vertex of either mesh is not a node of the map.
VertexImages vertex_images(const InterSurfaceMap& map);

// The diagonal of the points' axis-aligned bounding box.
double bounding_box_diagonal(const std::vector<Point_3>& points);

}  // namespace ism::experiments
