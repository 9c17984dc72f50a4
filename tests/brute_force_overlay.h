// Maps built by brute force for the map certificate's tests and benchmark,
// independently of ISM's overlay code: the identity map of a mesh, and the exact
// overlay of two triangulations of the unit square, where every A-triangle is clipped
// against every nearby B-triangle in exact rationals and each node's exact barycentric
// coordinates are rounded to doubles once.
#pragma once

#include <algorithm>
#include <map>
#include <vector>

#include "kernel/inter_surface_map.h"
#include "kernel/kernels.h"
#include "kernel/mesh_hash.h"

namespace ism::test {

using ism::Exact_rational;
using ism::MapPlace;
using ism::Point_3;
using ism::Triangle;

inline void embed(ism::MapMesh& into, std::vector<Point_3> points, std::vector<Triangle> tris) {
  into.hash = ism::mesh_hash(points, tris);
  into.points = std::move(points);
  into.triangles = std::move(tris);
}

// The map of a mesh to itself: nodes are the vertices, cells the faces.
inline ism::InterSurfaceMap identity_map(const std::vector<Point_3>& points, const std::vector<Triangle>& tris) {
  ism::InterSurfaceMap map;
  embed(map.mesh_a, points, tris);
  embed(map.mesh_b, points, tris);
  for (std::uint32_t v = 0; v < points.size(); ++v) map.nodes.push_back({MapPlace::vertex(v), MapPlace::vertex(v)});
  for (std::uint32_t f = 0; f < tris.size(); ++f) map.add_cell(f, f, {tris[f][0], tris[f][1], tris[f][2]});
  return map;
}

// An n x n grid of the unit square in the plane z = 0, each quad split along its
// diagonal (anti: along the other diagonal).
inline void square_grid(int n, bool anti, std::vector<Point_3>& points, std::vector<Triangle>& tris) {
  points.clear();
  tris.clear();
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) points.emplace_back(double(i) / n, double(j) / n, 0.0);
  const auto at = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (!anti) {
        tris.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        tris.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      } else {
        tris.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        tris.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  }
}

struct Q2 {
  Exact_rational x, y;
  bool operator<(const Q2& o) const { return x < o.x || (x == o.x && y < o.y); }
  bool operator==(const Q2& o) const { return x == o.x && y == o.y; }
};

inline Exact_rational cross(const Q2& a, const Q2& b, const Q2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

inline Q2 exact(const Point_3& p) { return {Exact_rational(p.x()), Exact_rational(p.y())}; }

// Sutherland-Hodgman: the part of `poly` left of (or on) the directed line p -> q.
inline std::vector<Q2> clip(const std::vector<Q2>& poly, const Q2& p, const Q2& q) {
  std::vector<Q2> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Q2 &a = poly[i], &b = poly[(i + 1) % poly.size()];
    const Exact_rational sa = cross(p, q, a), sb = cross(p, q, b);
    if (sa >= 0) out.push_back(a);
    if ((sa > 0 && sb < 0) || (sa < 0 && sb > 0)) {
      const Exact_rational t = sa / (sa - sb);
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  return out;
}

// Drops repeated and straight-angle vertices of a convex polygon.
inline void simplify(std::vector<Q2>& poly) {
  bool changed = true;
  while (changed && poly.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < poly.size() && poly.size() >= 3; ++i) {
      const Q2 &prev = poly[(i + poly.size() - 1) % poly.size()], &next = poly[(i + 1) % poly.size()];
      if (poly[i] == next || cross(prev, poly[i], next) == 0) {
        poly.erase(poly.begin() + long(i));
        changed = true;
      }
    }
  }
}

// The canonical place of exact point p in triangle f of a mesh: barycentric
// coordinates, rounded once; zero coordinates select the edge or vertex.
inline MapPlace place_in(const Q2& p, std::uint32_t f, const std::vector<Point_3>& points, const Triangle& t) {
  const Q2 c[3] = {exact(points[t[0]]), exact(points[t[1]]), exact(points[t[2]])};
  const Exact_rational area = cross(c[0], c[1], c[2]);
  Exact_rational l[3];
  for (int k = 0; k < 3; ++k) l[k] = cross(p, c[(k + 1) % 3], c[(k + 2) % 3]) / area;
  int zeros = 0, zero_slot = -1, one_slot = -1;
  for (int k = 0; k < 3; ++k) {
    if (l[k] == 0) ++zeros, zero_slot = k;
    if (l[k] == 1) one_slot = k;
  }
  if (zeros == 2) return MapPlace::vertex(t[one_slot]);
  if (zeros == 1) {
    const int i = (zero_slot + 1) % 3, j = (zero_slot + 2) % 3;
    return MapPlace::edge(t[i], t[j], ism::round_to_double(l[i]), ism::round_to_double(l[j]));
  }
  return MapPlace::face(f, ism::round_to_double(l[0]), ism::round_to_double(l[1]), ism::round_to_double(l[2]));
}

// The exact overlay of two triangulations of the unit square (brute force over
// nearby triangle pairs), as a map with shared nodes.
inline ism::InterSurfaceMap overlay_map(int n, int m) {
  ism::InterSurfaceMap map;
  std::vector<Point_3> pa, pb;
  std::vector<Triangle> ta, tb;
  square_grid(n, false, pa, ta);
  square_grid(m, true, pb, tb);
  embed(map.mesh_a, pa, ta);
  embed(map.mesh_b, pb, tb);
  std::map<Q2, std::uint32_t> node_of;
  std::vector<std::uint32_t> cell;
  for (std::uint32_t fa = 0; fa < ta.size(); ++fa) {
    const int qi = int(fa / 2) % n, qj = int(fa / 2) / n;  // A's quad
    // B quads that can overlap quad (qi, qj): a conservative index range.
    const int i0 = std::max(0, qi * m / n - 1), i1 = std::min(m - 1, (qi + 1) * m / n + 1);
    const int j0 = std::max(0, qj * m / n - 1), j1 = std::min(m - 1, (qj + 1) * m / n + 1);
    for (int bj = j0; bj <= j1; ++bj) {
      for (int bi = i0; bi <= i1; ++bi) {
        for (int half = 0; half < 2; ++half) {
          const std::uint32_t fb = std::uint32_t(2 * (bj * m + bi) + half);
          std::vector<Q2> poly{exact(pa[ta[fa][0]]), exact(pa[ta[fa][1]]), exact(pa[ta[fa][2]])};
          for (int k = 0; k < 3 && poly.size() >= 3; ++k) poly = clip(poly, exact(pb[tb[fb][k]]), exact(pb[tb[fb][(k + 1) % 3]]));
          simplify(poly);
          if (poly.size() < 3) continue;
          cell.clear();
          for (const Q2& p : poly) {
            auto it = node_of.find(p);
            if (it == node_of.end()) {
              it = node_of.emplace(p, std::uint32_t(map.nodes.size())).first;
              map.nodes.push_back({place_in(p, fa, pa, ta[fa]), place_in(p, fb, pb, tb[fb])});
            }
            cell.push_back(it->second);
          }
          map.add_cell(fa, fb, cell);
        }
      }
    }
  }
  return map;
}

}  // namespace ism::test
