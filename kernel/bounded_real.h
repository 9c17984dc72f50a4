// BoundedReal: an exact real known to lie within `error` of the double-double hi + lo.
//
// The map builder needs, for every node of an overlay, the correctly rounded doubles of
// exact weights that are ratios and products of determinants of the embeddings'
// doubles. GMP rationals give them at microseconds per weight. Here the same
// expressions are evaluated in double-double arithmetic (about 106 bits) while a
// rigorous bound on the distance to the exact value is carried along; when the bound
// proves a weight's sign and its rounding (the whole interval on one side of zero, and
// strictly between the two midpoints around the rounded double), the result is the
// exact path's, bit for bit. When it does not (a tie, a weight that may be zero, heavy
// cancellation, magnitudes outside [2^-300, 2^300]) the caller takes the exact path.
// This is the interval filter of CGAL's lazy kernels, with an interval narrow enough
// to decide a rounding and not only a sign.
//
// Invariant: |lo| <= ulp(hi) / 2, |hi| is zero or in [2^-300, 2^300]; an `error` that is
// not finite means nothing is known, and every query then answers "not proven".
#pragma once

#include <optional>

#include "kernel/kernels.h"

namespace ism {

struct BoundedReal {
  double hi = 0.0, lo = 0.0;
  double error = 0.0;

  // v exactly.
  static BoundedReal exact(double v);
  // a - b exactly (a double-double, no error).
  static BoundedReal difference(double a, double b);
  // The rational within a few units of 2^-106 of its magnitude (exactly, with no error,
  // when it is a double-double: zero, one, 1 - t for a double t...).
  static BoundedReal of(const Exact_rational& q);

  // Proven: exactly zero (nothing was ever added to it) / strictly positive.
  bool is_exact_zero() const { return hi == 0.0 && lo == 0.0 && error == 0.0; }
  bool certainly_positive() const;
  // The exact value rounded to the nearest double (ties to even), when the bound proves
  // which double that is (a value with no error is its centre, whose rounding IEEE
  // addition decides, ties included) and it is in the safe range; nothing otherwise.
  std::optional<double> rounded() const;
};

BoundedReal operator+(const BoundedReal& x, const BoundedReal& y);
BoundedReal operator-(const BoundedReal& x, const BoundedReal& y);
BoundedReal operator*(const BoundedReal& x, const BoundedReal& y);
// Nothing known (error infinite) when y may be zero.
BoundedReal operator/(const BoundedReal& x, const BoundedReal& y);

// det[b - a, c - a], the exact 2D determinant of three points of doubles.
BoundedReal bounded_det_2(const Point_2& a, const Point_2& b, const Point_2& c);

}  // namespace ism
