#include "algorithms/parameterization/boundary_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "kernel/boundary_loops.h"
#include "kernel/error.h"
#include "kernel/predicates.h"

namespace ism {
namespace {

constexpr double pi = 3.14159265358979323846;

// Cumulative arc length at each loop vertex (0 at loop[0]) and the total.
std::vector<double> arc_lengths(const Mesh& mesh, const std::vector<Vertex_index>& loop, double& total) {
  std::vector<double> s(loop.size());
  total = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    s[k] = total;
    const Vertex_index next = loop[(k + 1) % loop.size()];
    total += std::sqrt(CGAL::squared_distance(mesh.point(loop[k]), mesh.point(next)));
  }
  return s;
}

std::vector<Point_2> polygon_for(const BoundarySpec& spec, std::size_t corners) {
  switch (spec.shape) {
    case BoundaryShape::square: return {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    case BoundaryShape::regular_polygon: {
      std::vector<Point_2> p;
      for (std::size_t k = 0; k < corners; ++k) {
        const double a = 2 * pi * static_cast<double>(k) / static_cast<double>(corners);
        p.emplace_back(std::cos(a), std::sin(a));
      }
      return p;
    }
    case BoundaryShape::convex_polygon: return spec.polygon;
    case BoundaryShape::circle:
    case BoundaryShape::fixed: break;
  }
  return {};
}

void require_strictly_convex(const std::vector<Point_2>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) throw PreconditionError("boundary polygon needs at least 3 corners");
  for (std::size_t k = 0; k < n; ++k) {
    if (orientation_2(polygon[k], polygon[(k + 1) % n], polygon[(k + 2) % n]) != Orientation::positive) {
      throw PreconditionError("boundary polygon is not strictly convex and counterclockwise at corner " +
                              std::to_string((k + 1) % n));
    }
  }
  // Turning left at every corner is not enough (a pentagram does): a convex polygon
  // also has every corner strictly left of every side it is not on.
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t j = 0; j < n; ++j) {
      if (j == k || j == (k + 1) % n) continue;
      if (orientation_2(polygon[k], polygon[(k + 1) % n], polygon[j]) != Orientation::positive) {
        throw PreconditionError("boundary polygon is not simple (it winds more than once)");
      }
    }
  }
}

// Loop positions of the corners, with the loop rotated so that corner 0 comes first.
std::vector<std::size_t> corner_positions(const std::vector<Vertex_index>& loop,
                                          const std::vector<Vertex_index>& corners) {
  std::vector<std::size_t> at;
  for (Vertex_index c : corners) {
    const auto it = std::find(loop.begin(), loop.end(), c);
    if (it == loop.end()) throw PreconditionError("corner vertex " + std::to_string(c.idx()) + " is not on the boundary");
    at.push_back(static_cast<std::size_t>(it - loop.begin()));
  }
  for (std::size_t k = 1; k < at.size(); ++k) {
    if (at[k] <= at[k - 1]) {
      throw PreconditionError("corner vertices must be distinct and listed in counterclockwise boundary order "
                              "(corner " + std::to_string(corners[k].idx()) + " is out of order)");
    }
  }
  return at;
}

// Four corners for a square boundary. A boundary vertex with a single face (an ear
// tip) must be a corner, or that face would have three corners on one straight side
// and be degenerate; the remaining corners split the longest arcs between chosen ones.
std::vector<Vertex_index> default_square_corners(const Mesh& mesh, const std::vector<Vertex_index>& loop) {
  if (loop.size() < 4) throw PreconditionError("boundary loop has fewer than 4 vertices for square corners");
  double total = 0;
  const std::vector<double> s = arc_lengths(mesh, loop, total);
  std::vector<std::size_t> chosen;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    if (mesh.degree(loop[k]) == 2) chosen.push_back(k);  // two edges: one face
  }
  if (chosen.size() > 4) chosen.resize(4);  // more ears than corners: some face will degenerate
  if (chosen.empty()) chosen.push_back(0);
  while (chosen.size() < 4) {
    // The longest arc between consecutive chosen corners, split at its middle vertex.
    std::size_t best = 0;
    double best_length = -1;
    for (std::size_t c = 0; c < chosen.size(); ++c) {
      const std::size_t from = chosen[c], to = chosen[(c + 1) % chosen.size()];
      const double length = (to > from) ? s[to] - s[from] : total - s[from] + s[to];
      if (length > best_length) {
        best_length = length;
        best = c;
      }
    }
    const std::size_t from = chosen[best];
    const double target = s[from] + best_length / 2;
    std::size_t pick = (from + 1) % loop.size();
    double pick_error = std::numeric_limits<double>::infinity();
    for (std::size_t k = (from + 1) % loop.size(); k != chosen[(best + 1) % chosen.size()]; k = (k + 1) % loop.size()) {
      const double along = (k > from) ? s[k] : s[k] + total;
      if (std::abs(along - target) < pick_error) {
        pick_error = std::abs(along - target);
        pick = k;
      }
    }
    chosen.push_back(pick);
    std::sort(chosen.begin(), chosen.end());
  }
  std::vector<Vertex_index> corners;
  for (std::size_t k : chosen) corners.push_back(loop[k]);
  return corners;
}

}  // namespace

std::vector<Point_2> place_boundary(const Mesh& mesh, const std::vector<Vertex_index>& loop_in,
                                    const BoundarySpec& spec) {
  if (loop_in.size() < 3) throw PreconditionError("boundary loop has fewer than 3 vertices");
  if (spec.shape == BoundaryShape::fixed) {
    if (spec.positions.size() < loop_in.size()) throw PreconditionError("fixed boundary: positions are missing");
    std::vector<Point_2> given;
    for (Vertex_index v : loop_in) {
      if (v.idx() >= spec.positions.size()) throw PreconditionError("fixed boundary: a vertex has no position");
      given.push_back(spec.positions[v.idx()]);
    }
    return given;
  }
  std::vector<Vertex_index> corners = spec.corners;
  std::vector<Vertex_index> loop = loop_in;
  if (spec.shape == BoundaryShape::circle) {
    if (spec.start) loop = rotate_loop_to(loop, *spec.start);
  } else {
    if (corners.empty() && spec.shape == BoundaryShape::square) corners = default_square_corners(mesh, loop);
    if (corners.empty()) throw PreconditionError("this boundary shape needs corner vertices");
    if (spec.shape == BoundaryShape::square && corners.size() != 4) throw PreconditionError("a square boundary needs 4 corners");
    if (spec.shape == BoundaryShape::convex_polygon && spec.polygon.size() != corners.size()) {
      throw PreconditionError("convex polygon has " + std::to_string(spec.polygon.size()) + " corners but " +
                              std::to_string(corners.size()) + " corner vertices are given");
    }
    loop = rotate_loop_to(loop, corners[0]);
  }

  double total = 0;
  const std::vector<double> s = arc_lengths(mesh, loop, total);
  if (!(total > 0)) throw PreconditionError("boundary loop has zero length");

  std::vector<Point_2> placed(loop.size());
  if (spec.shape == BoundaryShape::circle) {
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const double angle = 2 * pi * s[k] / total;
      placed[k] = Point_2(std::cos(angle), std::sin(angle));
    }
  } else {
    const std::vector<Point_2> polygon = polygon_for(spec, corners.size());
    require_strictly_convex(polygon);
    const std::vector<std::size_t> at = corner_positions(loop, corners);
    for (std::size_t c = 0; c < at.size(); ++c) {
      const std::size_t begin = at[c];
      const std::size_t end = (c + 1 < at.size()) ? at[c + 1] : loop.size();
      const double s_begin = s[begin];
      const double s_end = (c + 1 < at.size()) ? s[end] : total;
      const Point_2& a = polygon[c];
      const Point_2& b = polygon[(c + 1) % polygon.size()];
      placed[begin] = a;  // corners are exactly the polygon's corners
      for (std::size_t k = begin + 1; k < end; ++k) {
        const double t = (s_end > s_begin) ? (s[k] - s_begin) / (s_end - s_begin) : 0.5;
        placed[k] = Point_2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
      }
    }
  }
  // Back to the caller's loop order.
  const std::size_t shift = static_cast<std::size_t>(std::find(loop_in.begin(), loop_in.end(), loop[0]) - loop_in.begin());
  std::vector<Point_2> result(loop.size());
  for (std::size_t k = 0; k < loop.size(); ++k) result[(k + shift) % loop.size()] = placed[k];
  return result;
}

}  // namespace ism
