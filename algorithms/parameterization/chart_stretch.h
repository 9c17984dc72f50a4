// Sander et al. 2001's L2 stretch of one triangle's affine map from a planar chart to
// the surface: with S_s, S_t the partial derivatives, (|S_s|^2 + |S_t|^2) / 2. The
// measure of the torus map's stretch reweighting (torus_map.h) and of the sphere map's
// stretch optimization (sphere_stretch.h); it runs in doubles and decides nothing.
#pragma once

#include <array>

#include "kernel/kernels.h"

namespace ism {

// The squared L2 stretch of chart triangle p -> surface triangle q; infinity when the
// chart triangle is not counterclockwise in doubles.
double l2_stretch_squared(const std::array<Point_2, 3>& p, const std::array<Point_3, 3>& q);

// The L2 stretch of a whole map from the sum over faces of surface area times squared
// stretch, scaled by the chart's and the surface's areas so that an isometry up to a
// uniform scale gives 1.
double normalized_l2_stretch(double weighted_sum, double surface_area, double chart_area);

}  // namespace ism
