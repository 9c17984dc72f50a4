#include "algorithms/parameterization/star_kernel.h"

#include <algorithm>

#include "kernel/predicates.h"

namespace ism {
namespace {

using EPoint = Exact_point_2;
using EFT = Exact_kernel::FT;

EPoint exact(const Point_2& p) { return {p.x(), p.y()}; }

// Sutherland-Hodgman step: the part of `polygon` in the closed left half-plane of a -> b.
std::vector<EPoint> clip_left_of(const std::vector<EPoint>& polygon, const EPoint& a, const EPoint& b) {
  std::vector<EPoint> kept;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const EPoint& p = polygon[k];
    const EPoint& q = polygon[(k + 1) % n];
    const CGAL::Orientation sp = CGAL::orientation(a, b, p);
    const CGAL::Orientation sq = CGAL::orientation(a, b, q);
    if (sp != CGAL::RIGHT_TURN) kept.push_back(p);
    if ((sp == CGAL::LEFT_TURN && sq == CGAL::RIGHT_TURN) || (sp == CGAL::RIGHT_TURN && sq == CGAL::LEFT_TURN)) {
      // Signed distances (up to a common factor) give the exact crossing parameter.
      const EFT dp = CGAL::determinant(b.x() - a.x(), b.y() - a.y(), p.x() - a.x(), p.y() - a.y());
      const EFT dq = CGAL::determinant(b.x() - a.x(), b.y() - a.y(), q.x() - a.x(), q.y() - a.y());
      const EFT t = dp / (dp - dq);
      kept.emplace_back(p.x() + t * (q.x() - p.x()), p.y() + t * (q.y() - p.y()));
    }
  }
  return kept;
}

}  // namespace

bool is_inside_star_kernel(const Point_2& p, const std::vector<Point_2>& ring) {
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (orientation_2(p, ring[k], ring[(k + 1) % n]) != Orientation::positive) return false;
  }
  return n >= 3;
}

std::optional<Point_2> point_in_star_kernel(const std::vector<Point_2>& ring) {
  const std::size_t n = ring.size();
  if (n < 3) return std::nullopt;
  // Start from a box around the ring: the kernel lies inside the ring's convex hull.
  double x0 = ring[0].x(), x1 = x0, y0 = ring[0].y(), y1 = y0;
  for (const Point_2& p : ring) {
    x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
  }
  std::vector<EPoint> kernel{EPoint(x0, y0), EPoint(x1, y0), EPoint(x1, y1), EPoint(x0, y1)};
  for (std::size_t k = 0; k < n && !kernel.empty(); ++k) {
    kernel = clip_left_of(kernel, exact(ring[k]), exact(ring[(k + 1) % n]));
  }
  if (kernel.size() < 3) return std::nullopt;
  // The vertex average of a convex polygon with positive area is interior.
  EFT sx = 0, sy = 0;
  for (const EPoint& p : kernel) {
    sx += p.x();
    sy += p.y();
  }
  const EFT count(static_cast<int>(kernel.size()));
  const Point_2 candidate(round_to_double(sx / count), round_to_double(sy / count));
  if (is_inside_star_kernel(candidate, ring)) return candidate;
  return std::nullopt;  // empty (zero-area) kernel, or thinner than a double's spacing
}

}  // namespace ism
