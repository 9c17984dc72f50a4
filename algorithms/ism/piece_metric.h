// The metric of a piece of ISM's chart drawings (algorithms/ism/coarse_to_fine.h): the
// first fundamental form, in chart coordinates, of the affine map from a chart
// triangle to a triangle in space, and the quotient of two such forms that the
// symmetric stretch of a cell is made of. Doubles: energies only, no decision. Inline,
// for the optimizer's inner loop.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "kernel/kernels.h"

namespace ism {

using ChartTriangle = std::array<Point_2, 3>;  // counterclockwise when the piece is positive

// The first fundamental form, in chart coordinates, of the affine map from a chart
// triangle to its 3D triangle: G = E^-T (P^T P) E^-1, E and P the edge matrices.
struct Metric {
  double g11 = 0, g12 = 0, g22 = 0;
  double det() const { return g11 * g22 - g12 * g12; }
};

inline std::optional<Metric> metric(const ChartTriangle& chart, const std::array<Point_3, 3>& space) {
  const double e11 = chart[1].x() - chart[0].x(), e21 = chart[1].y() - chart[0].y();
  const double e12 = chart[2].x() - chart[0].x(), e22 = chart[2].y() - chart[0].y();
  const double det_e = e11 * e22 - e12 * e21;
  if (!(det_e > 0)) return std::nullopt;
  const Vector_3 a = space[1] - space[0], b = space[2] - space[0];
  const double m11 = a * a, m12 = a * b, m22 = b * b;
  // E^-1 = [e22 -e12; -e21 e11] / det_e.
  const double i11 = e22 / det_e, i12 = -e12 / det_e, i21 = -e21 / det_e, i22 = e11 / det_e;
  // G = I^T M I.
  const double t11 = m11 * i11 + m12 * i21, t12 = m11 * i12 + m12 * i22;
  const double t21 = m12 * i11 + m22 * i21, t22 = m12 * i12 + m22 * i22;
  return Metric{i11 * t11 + i21 * t21, i11 * t12 + i21 * t22, i12 * t12 + i22 * t22};
}

// The metric of a piece that can carry energy: positive in the chart and in space.
inline std::optional<Metric> metric_of(const ChartTriangle& chart, const std::array<Point_3, 3>& space) {
  const std::optional<Metric> g = metric(chart, space);
  if (!g || !(g->det() > 0)) return std::nullopt;
  return g;
}

// tr(G^-1 H), for positive definite G and H: positive.
inline double trace_of_quotient(const Metric& g, const Metric& h) {
  const double d = g.det();
  const double direct = (g.g22 * h.g11 - 2 * g.g12 * h.g12 + g.g11 * h.g22) / d;
  if (std::isfinite(direct) && direct > 0) return direct;
  // Only in wildly distorted drawings (fertility / pyramid frame's level stretch passed
  // 10^5 and its energy printed nan); every other drawing's energies are unchanged bit
  // for bit. Two failures of the direct form there:
  //  - products of two metrics of very different scales overflow, inf - inf: the same
  //    quotient with each metric scaled to entries at most one, then scaled back;
  //  - on nearly singular metrics cancellation makes it zero or negative, which no
  //    positive definite pair has, and a minimizer would seek: then its AM-GM lower
  //    bound 2 sqrt(det H / det G) when it is larger, which still grows as G degenerates.
  const double sg = std::max(g.g11, g.g22), sh = std::max(h.g11, h.g22);
  constexpr double infinity = std::numeric_limits<double>::infinity();
  if (!(std::isfinite(sg) && std::isfinite(sh) && sg > 0 && sh > 0)) return infinity;
  const Metric a{g.g11 / sg, g.g12 / sg, g.g22 / sg}, b{h.g11 / sh, h.g12 / sh, h.g22 / sh};
  const double ratio = sh / sg;
  const double scaled = (a.g22 * b.g11 - 2 * a.g12 * b.g12 + a.g11 * b.g22) / a.det() * ratio;
  const double bound = 2 * std::sqrt(b.det() / a.det()) * ratio;
  // The larger (the true value is at least the bound); NaN counts as nothing, and
  // nothing at all as infinite.
  const double best = std::max(scaled > 0 ? scaled : 0.0, bound > 0 ? bound : 0.0);
  return best > 0 ? best : infinity;
}

}  // namespace ism
