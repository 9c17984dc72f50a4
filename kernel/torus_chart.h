// TorusChart: a piecewise-linear map of a closed mesh onto the flat torus R^2 / Z^2
// (the unit square with opposite sides glued), the base domain of toroidal remeshing
// and geometry images.
//
// Vertex v sits at uv[v], a point of [0, 1)^2 in doubles. Halfedge h from s to t carries
// an integer lattice shift: the lift of t next to s is uv[t] + shift[h], so an edge
// that crosses a side of the square has a nonzero shift. Invariants of a chart (the
// certificate, validation/embedding_certificate.h, checks them): shift[opposite(h)] =
// -shift[h], and the shifts around every face sum to zero, so the three corners of a
// face lift to one triangle of the plane wherever one starts.
#pragma once

#include <array>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/mesh.h"

namespace ism {

using Lattice_shift = std::array<int, 2>;

struct TorusChart {
  std::vector<Point_2> uv;           // per vertex index
  std::vector<Lattice_shift> shift;  // per halfedge index
};

// Face f's corners in face_corners order, lifted together: the first at its uv, the
// next two shifted along the face's halfedges. Exact: integers added to doubles.
std::array<Exact_point_2, 3> lifted_face(const Mesh& mesh, const TorusChart& chart, Face_index f);

}  // namespace ism
