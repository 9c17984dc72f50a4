// Sampling a mesh through a certified flat torus chart (kernel/torus_chart.h) on the
// regular grid of the torus: the point (i / m, j / m) for 0 <= i, j < m.
//
// Each face is rasterized in its lift: the grid points (shifted by whole periods) in
// its bounding box are tested against its three sides exactly (Epeck: the grid points
// i / m are rationals, the lifted corners doubles plus integers). A grid point on a side
// or a corner belongs to the first face in face order that holds it, so the result is
// deterministic. A certified chart covers the torus once, so every grid point is
// found; one that is not means the chart was not certified, and is an internal error.
#pragma once

#include <cstddef>
#include <vector>

#include "algorithms/remesh/surface_sample.h"
#include "kernel/mesh.h"
#include "kernel/torus_chart.h"

namespace ism {

// \pre m >= 1; the chart certifies (validation/embedding_certificate.h).
// \return m * m samples, sample j * m + i at (i / m, j / m).
std::vector<SurfaceSample> sample_flat_torus(const Mesh& mesh, const TorusChart& chart, std::size_t m);

}  // namespace ism
