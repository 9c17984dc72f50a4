// The simple base domains of ISM's remeshing applications (Schreiner et al. 2004,
// slides 25-28): a mesh is parameterized over one of them and resampled by regular
// subdivision of the domain.
//  - tetrahedron, octahedron (genus 0): convex polyhedra around the origin, faces
//    counterclockwise seen from outside. A sphere embedding becomes a map onto them by
//    central projection, a bijection because they are star-shaped from the origin.
//  - torus (genus 1): the flat torus R^2 / Z^2 cut into 3 x 3 squares, each split by
//    its diagonal from (i, j) to (i + 1, j + 1): 9 vertices and 18 right isosceles
//    triangles, every vertex of valence 6 (slide 28).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/triangle_soup.h"

namespace ism {

enum class BaseDomain { tetrahedron, octahedron, torus };

const char* to_string(BaseDomain domain);
// \throw PreconditionError naming the known domains.
BaseDomain base_domain_from_string(const std::string& name);
long long domain_genus(BaseDomain domain);

struct PolyhedronDomain {
  std::vector<Point_3> points;
  std::vector<Triangle> triangles;
};

// \pre domain is the tetrahedron or the octahedron.
PolyhedronDomain base_polyhedron(BaseDomain domain);

// `level` rounds of 1-to-4 subdivision: each triangle is cut at its edges' midpoints,
// which lie on the domain's faces, so the result is the same polyhedron with 4^level
// times as many faces (a midpoint is made once per edge).
PolyhedronDomain subdivide(const PolyhedronDomain& domain, int level);

// The torus domain subdivided to a grid of m x m points (m = 3 * 2^level): point
// j * m + i at (i / m, j / m), each grid square split by its rising diagonal into two
// counterclockwise triangles.
std::vector<Triangle> torus_grid_triangles(std::size_t m);

}  // namespace ism
