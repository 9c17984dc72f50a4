// What a morph frame does to its shape, for comparing vertex paths (Alexa 2002,
// section 5: linear paths shrink rotated parts and make them pass through each other).
#pragma once

#include <cstddef>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/triangle_soup.h"

namespace ism {

struct FrameMeasures {
  double area = 0;    // surface area
  double volume = 0;  // enclosed signed volume (divergence theorem); meaningful when closed
  bool closed = false;  // every edge has exactly two triangles
  // Pairs of triangles that intersect other than in a shared edge or vertex (CGAL's
  // Polygon_mesh_processing::self_intersections, exact predicates on the frame's
  // doubles), over the triangles that are not exactly degenerate; those are counted
  // apart, since the overlay's slivers round to collinear corners.
  std::size_t self_intersections = 0;
  std::size_t degenerate_triangles = 0;
};

// \param intersections whether to count self-intersections (the costly part).
FrameMeasures measure_frame(const std::vector<Point_3>& points, const std::vector<Triangle>& triangles,
                            bool intersections);

}  // namespace ism
