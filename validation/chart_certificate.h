// Exact certificate of a region of a planar chart: every triangle strictly
// counterclockwise. ISM's coarse-to-fine optimization keeps each patch of each mesh
// embedded in a chart with a fixed convex boundary; a region whose triangles are all
// strictly positive has no foldover, and a vertex whose star passes lies strictly
// inside the kernel of its one-ring. With the boundary fixed and convex, positive
// triangles everywhere make the patch's embedding a bijection onto the chart's
// polygon, so both meshes' embeddings, and the map they compose, stay bijective.
//
// Independent of the code that moves the vertices: only the kernel's exact
// orientation predicate, on exactly the given doubles.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "kernel/kernels.h"

namespace ism {

struct ChartRegionCertificate {
  bool valid = false;
  std::size_t triangles = 0;
  std::size_t negative = 0, degenerate = 0;
  std::optional<std::size_t> first_failure;  // index of the first triangle that is not positive
};

ChartRegionCertificate certify_chart_region(const std::vector<std::array<Point_2, 3>>& triangles);

}  // namespace ism
