// Boundary mappings of a disk parameterization (Kanai et al. 2000, "Harmonic
// mapping"; Alexa 2002, section 3.1): the boundary loop is laid on a convex curve
// with arc lengths proportional to the mesh's edge lengths.
#pragma once

#include <vector>

#include "kernel/kernels.h"
#include "kernel/mesh.h"

namespace ism {

enum class BoundaryShape {
  circle,           // the unit circle around the origin, by arc length
  square,           // the unit square [0,1]^2; four corner vertices
  regular_polygon,  // the regular n-gon inscribed in the unit circle, corner k at angle 2 pi k / n
  convex_polygon,   // a caller-given strictly convex polygon, counterclockwise
  fixed,            // caller-given positions, one per boundary vertex (tiles of a partition)
};

struct BoundarySpec {
  BoundaryShape shape = BoundaryShape::circle;
  // Boundary vertices placed at the polygon's corners, in counterclockwise boundary
  // order (any rotation). Required for regular_polygon (Kanai's corresponding
  // vertices) and convex_polygon; for square, empty means four vertices chosen at
  // quarter arc lengths from the loop's first vertex. Ignored for circle.
  std::vector<Vertex_index> corners;
  // convex_polygon only: the corners' positions, counterclockwise, one per corner.
  std::vector<Point_2> polygon;
  // fixed only: per mesh vertex (indexed by vertex), the position of every boundary
  // vertex; the caller guarantees they form a strictly convex polygon in loop order.
  std::vector<Point_2> positions;
  // circle only: the vertex placed at angle 0 (default: the loop's first vertex).
  std::optional<Vertex_index> start;
};

// Positions of `loop`'s vertices (a counterclockwise boundary loop) on the shape.
// Between two corners, vertices sit on the polygon side at the ratio of their arc
// length along the boundary. \throw PreconditionError when corners are missing,
// repeated, off the loop or out of boundary order, or the polygon is not strictly
// convex and counterclockwise (decided exactly).
std::vector<Point_2> place_boundary(const Mesh& mesh, const std::vector<Vertex_index>& loop,
                                    const BoundarySpec& spec);

}  // namespace ism
