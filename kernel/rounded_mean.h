// The correctly rounded weighted mean of a few doubles, without rational arithmetic.
//
// A point of a map is written as weights over the corners of a face or an edge, and
// its coordinates, (sum_k w_k x_k) / (sum_k w_k), are rounded once to the nearest double
// (ties to even) for output: morph frames, interpolation meshes, pictures. Computing
// the rational and rounding it with MPFR costs microseconds per coordinate, most of the
// time of writing a morph mesh of a million cells. Here the numerator and denominator
// are exact expansions of doubles (Shewchuk's error-free sums and fma products), a
// double-double quotient proposes the result, and the exact signs of
// 2N - (r + r') D at the two midpoints r' around the proposal prove it is the
// correctly rounded one (or move it by an ulp). The result is the same double as
// rounding the exact rational (tested against it bit for bit, ties and cancellation
// included); inputs whose magnitudes are near the overflow or underflow range, where
// the error-free transformations are not exact, take the rational path.
#pragma once

#include <array>

namespace ism {

// \pre the rounding mode is to nearest (the default, which CGAL's filters restore);
// 1 <= n <= 3, every w[k] finite and > 0, every x[k] finite; \throw
// PreconditionError otherwise.
double rounded_weighted_mean(const std::array<double, 3>& w, const std::array<double, 3>& x, int n);

// The same value through GMP rationals rounded by MPFR: the path taken outside the
// error-free range, and the reference the tests and ism_bench_morph compare with.
// \pre as above, unchecked.
double rational_weighted_mean(const std::array<double, 3>& w, const std::array<double, 3>& x, int n);

}  // namespace ism
