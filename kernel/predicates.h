// Exact geometric predicates on double input, with a documented sign convention.
//
// Every function here is exact: the answer is the sign of the determinant computed
// in exact arithmetic on the given doubles (CGAL Epick: interval filter first, exact
// rational fallback). No tolerance is involved anywhere, so results are consistent
// across calls and never contradict each other.
#pragma once

#include "kernel/kernels.h"

namespace ism {

// Sign of a determinant. The underlying values are CGAL's (-1, 0, +1).
enum class Orientation : int { negative = -1, zero = 0, positive = 1 };

// Sign of det[b - a, c - a]: positive when a, b, c turn counterclockwise
// (c lies to the left of the directed line a -> b), zero when collinear.
Orientation orientation_2(const Point_2& a, const Point_2& b, const Point_2& c);

// Same on exact (lazy) points, for constructed points such as crossings.
Orientation orientation_2(const Exact_point_2& a, const Exact_point_2& b,
                          const Exact_point_2& c);

// Sign of det[b - a, c - a, d - a] = ((b - a) x (c - a)) . (d - a): positive when d
// lies on the side of the plane abc that the normal (b - a) x (c - a) points to.
Orientation orientation_3(const Point_3& a, const Point_3& b, const Point_3& c,
                          const Point_3& d);

// True when the three points lie exactly on one line (including coincident points).
bool are_collinear_3(const Point_3& a, const Point_3& b, const Point_3& c);

// The half-open quadrant of the direction from -> to: 0 for angles in [0, pi/2), 1 for
// [pi/2, pi), 2 for [pi, 3 pi/2), 3 for [3 pi/2, 2 pi). Exact (coordinate comparisons).
// With orientation_2 inside one quadrant it orders directions by angle exactly.
int direction_quadrant(const Point_2& from, const Point_2& to);

// Sign of the 3x3 determinant det[u, v, w] of three vectors given as points
// relative to the origin; for unit-sphere points this is the orientation of the
// spherical triangle u, v, w (positive = counterclockwise seen from outside).
Orientation orientation_3_origin(const Point_3& u, const Point_3& v, const Point_3& w);

// Sign of ((b - a) x (c - a)) . ((e - d) x (f - d)): positive when the normals of the
// triangles abc and def point into the same open half-space, zero when they are
// perpendicular or a triangle is degenerate. A collapse "flips" a face when the sign
// between its normal before and after is not positive (Hoppe 1996).
Orientation normal_agreement_3(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& d,
                               const Point_3& e, const Point_3& f);

}  // namespace ism
