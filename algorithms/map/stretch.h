// The symmetric L2 stretch of an inter-surface map (Schreiner et al. 2004, "Stretch
// metric", slides 20-21, built on Sander et al. 2001's L2 stretch). The transcript's
// formula is garbled; this is the paper's definition as we reconstruct it:
//
// Both surfaces are scaled to unit area. On every pair of corresponding triangles
// (the fans of the map's cells, on A and on B) the map is affine with singular values
// G >= g; its L2 stretch is (G^2 + g^2) / 2 and that of the inverse (1/G^2 + 1/g^2) / 2.
// The symmetric energy is
//     E = sum_t area_A(t) (G^2 + g^2) / 2 + sum_t area_B(t) (1/G^2 + 1/g^2) / 2,
// which is 2 for an isometry and grows with distortion either way; we report
// sqrt(E / 2) (1 = isometric) and both one-sided L2 norms. Evaluated in doubles on
// the rounded morph geometry: it measures quality, it decides nothing.
#pragma once

#include <cstddef>
#include <vector>

#include "kernel/triangle_soup.h"

namespace ism {

struct MapStretch {
  double symmetric = 0;  // sqrt((E_ab + E_ba) / 2), 1 for an isometry
  double a_to_b = 0;     // sqrt(E_ab)
  double b_to_a = 0;     // sqrt(E_ba)
  std::size_t triangles = 0;
  std::size_t skipped = 0;  // triangles flat in double precision on A or B (rounding slivers)
};

// The stretch of the piecewise-linear map that sends triangle t of (on_a, triangles)
// to triangle t of (on_b, triangles), e.g. a morph mesh's two geometries
// (algorithms/morph/morph.h).
MapStretch map_stretch(const std::vector<Point_3>& on_a, const std::vector<Point_3>& on_b,
                       const std::vector<Triangle>& triangles);

}  // namespace ism
