// Semi-regular remeshing over a base domain (Schreiner et al. 2004, slides 25-27;
// the resampling of Eck et al. 1995 and Lee et al. 1998): the domain is subdivided
// regularly and every vertex of the subdivision is sent to the input surface through
// a certified parameterization, so the result has the domain's subdivision
// connectivity (valence 6 except at the domain's vertices) and the input's shape.
#pragma once

#include <vector>

#include "algorithms/remesh/base_domain.h"
#include "kernel/mesh.h"
#include "kernel/torus_chart.h"

namespace ism {

struct Remesh {
  std::vector<Point_3> points;
  std::vector<Triangle> triangles;
};

// A genus-0 mesh over the tetrahedron or the octahedron, `level` times subdivided,
// through its sphere embedding: each domain point is projected centrally onto the
// sphere and located in the embedding. Faces keep the input's orientation.
// \pre sphere_xyz certifies (certify_sphere_embedding); domain is not the torus.
Remesh remesh_over_polyhedron(const Mesh& mesh, const std::vector<Point_3>& sphere_xyz, BaseDomain domain, int level);

// A genus-1 mesh over the 9-vertex torus, `level` times subdivided (3 * 2^level grid
// points per side), through its flat torus chart. \pre the chart certifies.
Remesh remesh_over_torus(const Mesh& mesh, const TorusChart& chart, int level);

}  // namespace ism
