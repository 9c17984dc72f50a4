// The symmetric L2 stretch of an inter-surface map (Schreiner et al. 2004, "Stretch
// metric", slides 20-21, built on Sander et al. 2001's L2 stretch). The transcript's
// formula is garbled; this is the paper's definition as we reconstruct it:
//
// Both surfaces are scaled to unit area. On every pair of corresponding triangles (the
// fans of the map's cells, on A and on B) the map A -> B is affine with singular values
// G >= g. Sander et al. define the L2 stretch of a map S: domain -> surface as the
// root of the mean of (G^2 + g^2) / 2 weighted by the area of the IMAGE, A'(T) (the
// surface area). For A -> B the image is on B, for B -> A (singular values 1/g, 1/G)
// on A:
//     E_ab = sum_t area_B(t) (G^2 + g^2) / 2,   E_ba = sum_t area_A(t) (1/G^2 + 1/g^2) / 2,
// and the symmetric stretch is sqrt((E_ab + E_ba) / 2). An isometry gives exactly 1;
// any area distortion gives more, also for a conformal map (G = g = s: E_ab = sum area_A
// s^4 >= (sum area_A s^2)^2 = 1, equality iff s is constant). Weighting by the source
// area instead would score every conformal map 1, however much it shrinks a head into
// a neck. Evaluated in doubles on the rounded geometry: it measures, it decides nothing.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "kernel/inter_surface_map.h"
#include "kernel/triangle_soup.h"

namespace ism {

struct MapStretch {
  double symmetric = 0;  // sqrt((E_ab + E_ba) / 2), 1 for an isometry
  double a_to_b = 0;     // sqrt(E_ab)
  double b_to_a = 0;     // sqrt(E_ba)
  std::size_t triangles = 0;
  std::size_t skipped = 0;  // triangles flat in double precision on A or B (rounding slivers)
};

// One pair of corresponding triangles' shares of E_ab and E_ba above, with the
// surfaces' total areas (before scaling to unit area) given: map_stretch sums these,
// and a local change of a map (algorithms/ism/map_relaxation.h) compares their sums
// over the triangles it replaces. `skipped`: flat in double precision on A or B.
struct StretchTerms {
  double a_to_b = 0, b_to_a = 0;
  bool skipped = false;
};
// The total area of a mesh, as the terms above take it.
double surface_area(const std::vector<Point_3>& points, const std::vector<Triangle>& triangles);

StretchTerms stretch_terms(const std::array<Point_3, 3>& on_a, const std::array<Point_3, 3>& on_b, double total_a,
                           double total_b);

// The stretch of the piecewise-linear map that sends triangle t of (on_a, triangles)
// to triangle t of (on_b, triangles), e.g. a morph mesh's two geometries
// (algorithms/morph/morph.h).
MapStretch map_stretch(const std::vector<Point_3>& on_a, const std::vector<Point_3>& on_b,
                       const std::vector<Triangle>& triangles);

// The stretch of an inter-surface map: the above over the fans of its cells, each
// node at its place on A and on B (its morph mesh, algorithms/morph/morph.h).
MapStretch map_stretch(const InterSurfaceMap& map);

}  // namespace ism
