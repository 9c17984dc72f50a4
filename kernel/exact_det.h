// The exact 2D determinant of three points given in doubles, as a rational, without
// rational arithmetic on the way: every double is an integer times a power of two, so
// over the smallest of those powers the determinant is an integer polynomial (GMP
// integers, no gcd), turned into a rational once at the end. Equal, bit for bit, to
// evaluating (b - a) x (c - a) in Exact_rational; several times faster (the overlay's
// nodes and the embedding certificate evaluate millions of them).
#pragma once

#include "kernel/kernels.h"

namespace ism {

// det[b - a, c - a] = (b.x - a.x)(c.y - a.y) - (b.y - a.y)(c.x - a.x), exactly: twice
// the signed area of triangle abc. \pre finite coordinates.
Exact_rational exact_det_2(const Point_2& a, const Point_2& b, const Point_2& c);

}  // namespace ism
