// The kernel of a star in the plane: where a vertex may sit so that every triangle
// (p, ring[k], ring[k+1]) is strictly positively oriented. It is the intersection of
// the open left half-planes of the ring's directed edges ring[k] -> ring[k+1].
// Schreiner et al. 2004 optimize each vertex by a line search inside this kernel;
// untangling moves a vertex into it.
#pragma once

#include <optional>
#include <vector>

#include "kernel/kernels.h"

namespace ism {

// A double-valued point strictly inside the kernel of the closed ring (the ring's
// vertices in counterclockwise order around the star's centre), or nothing when the
// kernel is empty or too thin to contain a double point. The kernel polygon is built
// with exact constructions (Epeck); the returned point is verified exactly:
// orientation_2(p, ring[k], ring[k+1]) is positive for every k.
std::optional<Point_2> point_in_star_kernel(const std::vector<Point_2>& ring);

// Whether every triangle (p, ring[k], ring[k+1]) is strictly positive (exact).
bool is_inside_star_kernel(const Point_2& p, const std::vector<Point_2>& ring);

}  // namespace ism
