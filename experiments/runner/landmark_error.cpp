#include "experiments/runner/landmark_error.h"

#include <algorithm>
#include <cmath>

#include "experiments/runner/vertex_images.h"
#include "kernel/error.h"

namespace ism::experiments {
namespace {

double distance(const Point_3& p, const Point_3& q) { return std::sqrt(CGAL::squared_distance(p, q)); }

struct Box {
  Point_3 centre;
  double diagonal = 0;
};

// The centre of the points' bounding box and its diagonal (vertex_images.h).
Box box_of(const std::vector<Point_3>& points) {
  const CGAL::Bbox_3 b = CGAL::bbox_3(points.begin(), points.end());
  return {Point_3((b.xmin() + b.xmax()) / 2, (b.ymin() + b.ymax()) / 2, (b.zmin() + b.zmax()) / 2),
          bounding_box_diagonal(points)};
}

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5).
Point_3 closest_on_triangle(const Point_3& p, const Point_3& a, const Point_3& b, const Point_3& c) {
  const Vector_3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab * ap, d2 = ac * ap;
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector_3 bp = p - b;
  const double d3 = ab * bp, d4 = ac * bp;
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vector_3 cp = p - c;
  const double d5 = ab * cp, d6 = ac * cp;
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denominator = 1 / (va + vb + vc);
  return a + (vb * denominator) * ab + (vc * denominator) * ac;
}

Point_3 closest_on_mesh(const Point_3& p, const std::vector<Point_3>& points, const std::vector<Triangle>& triangles) {
  Point_3 best = points.front();
  double best_distance = HUGE_VAL;
  for (const Triangle& t : triangles) {
    const Point_3 q = closest_on_triangle(p, points[t[0]], points[t[1]], points[t[2]]);
    const double d = CGAL::squared_distance(p, q);
    if (d < best_distance) best_distance = d, best = q;
  }
  return best;
}

void add(double value, double& sum, double& max) {
  sum += value;
  max = std::max(max, value);
}

}  // namespace

GivenAndHeldOut split_landmarks(const FeaturePairs& all, const Mesh& a, std::size_t given) {
  GivenAndHeldOut out;
  if (all.empty()) return out;
  given = std::min(given, all.size());
  std::vector<double> nearest(all.size(), HUGE_VAL);
  std::vector<char> chosen(all.size(), 0);
  std::size_t next = 0;
  for (std::size_t k = 0; k < given; ++k) {
    chosen[next] = 1;
    out.given.push_back(all[next]);
    const Point_3& p = a.point(Vertex_index(all[next].first));
    for (std::size_t i = 0; i < all.size(); ++i)
      nearest[i] = std::min(nearest[i], distance(p, a.point(Vertex_index(all[i].first))));
    double farthest = -1;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (!chosen[i] && nearest[i] > farthest) farthest = nearest[i], next = i;
  }
  for (std::size_t i = 0; i < all.size(); ++i)
    if (!chosen[i]) out.held_out.push_back(all[i]);
  return out;
}

LandmarkError map_landmark_error(const InterSurfaceMap& map, const FeaturePairs& held_out) {
  LandmarkError e;
  if (held_out.empty()) return e;
  const VertexImages images = vertex_images(map);
  const double diagonal_a = bounding_box_diagonal(map.mesh_a.points), diagonal_b = bounding_box_diagonal(map.mesh_b.points);
  for (const auto& [ia, ib] : held_out) {
    add(100 * distance(images.of_a_on_b[ia], map.mesh_b.points[ib]) / diagonal_b, e.mean_ab, e.max_ab);
    add(100 * distance(images.of_b_on_a[ib], map.mesh_a.points[ia]) / diagonal_a, e.mean_ba, e.max_ba);
  }
  e.mean_ab /= static_cast<double>(held_out.size());
  e.mean_ba /= static_cast<double>(held_out.size());
  return e;
}

LandmarkError nearest_point_error(const Mesh& a, const Mesh& b, const FeaturePairs& held_out) {
  LandmarkError e;
  if (held_out.empty()) return e;
  const std::vector<Point_3> pa = mesh_points(a), pb = mesh_points(b);
  const std::vector<Triangle> ta = mesh_triangles(a), tb = mesh_triangles(b);
  const Box box_a = box_of(pa), box_b = box_of(pb);
  // p of `from` in the frame of `to`: centred and scaled to its bounding-box diagonal.
  auto moved = [](const Point_3& p, const Box& from, const Box& to) {
    const double s = to.diagonal / from.diagonal;
    return Point_3(to.centre.x() + s * (p.x() - from.centre.x()), to.centre.y() + s * (p.y() - from.centre.y()),
                   to.centre.z() + s * (p.z() - from.centre.z()));
  };
  for (const auto& [ia, ib] : held_out) {
    const Point_3 on_b = closest_on_mesh(moved(pa[ia], box_a, box_b), pb, tb);
    const Point_3 on_a = closest_on_mesh(moved(pb[ib], box_b, box_a), pa, ta);
    add(100 * distance(on_b, pb[ib]) / box_b.diagonal, e.mean_ab, e.max_ab);
    add(100 * distance(on_a, pa[ia]) / box_a.diagonal, e.mean_ba, e.max_ba);
  }
  e.mean_ab /= static_cast<double>(held_out.size());
  e.mean_ba /= static_cast<double>(held_out.size());
  return e;
}

}  // namespace ism::experiments
