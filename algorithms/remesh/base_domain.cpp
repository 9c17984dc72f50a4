#include "algorithms/remesh/base_domain.h"

#include <map>
#include <utility>

#include "kernel/error.h"

namespace ism {

const char* to_string(BaseDomain domain) {
  switch (domain) {
    case BaseDomain::tetrahedron: return "tetrahedron";
    case BaseDomain::octahedron: return "octahedron";
    case BaseDomain::torus: return "torus";
  }
  return "?";
}

BaseDomain base_domain_from_string(const std::string& name) {
  for (const BaseDomain d : {BaseDomain::tetrahedron, BaseDomain::octahedron, BaseDomain::torus})
    if (name == to_string(d)) return d;
  throw PreconditionError("unknown base domain '" + name + "' (tetrahedron, octahedron, torus)");
}

long long domain_genus(BaseDomain domain) { return domain == BaseDomain::torus ? 1 : 0; }

PolyhedronDomain base_polyhedron(BaseDomain domain) {
  PolyhedronDomain d;
  if (domain == BaseDomain::tetrahedron) {
    // Alternate corners of the cube [-1, 1]^3: a regular tetrahedron around the origin.
    d.points = {Point_3(1, 1, 1), Point_3(1, -1, -1), Point_3(-1, 1, -1), Point_3(-1, -1, 1)};
    d.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  } else if (domain == BaseDomain::octahedron) {
    d.points = {Point_3(1, 0, 0), Point_3(-1, 0, 0), Point_3(0, 1, 0),
                Point_3(0, -1, 0), Point_3(0, 0, 1), Point_3(0, 0, -1)};
    d.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  } else {
    throw PreconditionError("the torus is not a polyhedron domain");
  }
  return d;
}

PolyhedronDomain subdivide(const PolyhedronDomain& domain, int level) {
  PolyhedronDomain d = domain;
  for (int round = 0; round < level; ++round) {
    PolyhedronDomain next;
    next.points = d.points;
    std::map<std::pair<Index, Index>, Index> midpoint;
    const auto middle = [&](Index a, Index b) {
      const std::pair<Index, Index> key = std::minmax(a, b);
      const auto [it, inserted] = midpoint.emplace(key, static_cast<Index>(next.points.size()));
      if (inserted) next.points.push_back(CGAL::midpoint(next.points[key.first], next.points[key.second]));
      return it->second;
    };
    for (const Triangle& t : d.triangles) {
      const Index ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
      next.triangles.push_back({t[0], ab, ca});
      next.triangles.push_back({ab, t[1], bc});
      next.triangles.push_back({ca, bc, t[2]});
      next.triangles.push_back({ab, bc, ca});
    }
    d = std::move(next);
  }
  return d;
}

std::vector<Triangle> torus_grid_triangles(std::size_t m) {
  std::vector<Triangle> triangles;
  triangles.reserve(2 * m * m);
  const auto at = [m](std::size_t i, std::size_t j) { return static_cast<Index>((j % m) * m + (i % m)); };
  for (std::size_t j = 0; j < m; ++j) {
    for (std::size_t i = 0; i < m; ++i) {
      triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return triangles;
}

}  // namespace ism
