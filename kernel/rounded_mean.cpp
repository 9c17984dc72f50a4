#include "kernel/rounded_mean.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "kernel/error.h"
#include "kernel/error_free.h"
#include "kernel/kernels.h"

namespace ism {
namespace {

// A sum of doubles held exactly: components nonoverlapping, in increasing magnitude,
// zeros dropped (Shewchuk 1997), so its sign is the sign of the last component.
struct Expansion {
  std::array<double, 24> e;  // at most 6 + 12 are used below
  int n = 0;

  // Adds b exactly (Grow-Expansion with zero elimination).
  void add(double b) {
    double q = b;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      double s, h;
      two_sum(q, e[i], s, h);
      q = s;
      if (h != 0.0) e[m++] = h;
    }
    if (q != 0.0) e[m++] = q;
    n = m;
  }
  // Adds a * b exactly: the product and its remainder (exact when no overflow or
  // underflow occurs, see in_error_free_range()).
  void add_product(double a, double b) {
    double p, r;
    two_product(a, b, p, r);
    add(r);
    add(p);
  }
  int sign() const { return n == 0 ? 0 : (e[n - 1] > 0.0 ? 1 : -1); }
  // The components summed in doubles, smallest first: within (n - 1) u magnitude()
  // of the value (recursive summation), however much the components cancel.
  double approximate() const {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += e[i];
    return sum;
  }
  // The sum of the components' magnitudes (rounded down by at most n u).
  double magnitude() const {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += std::abs(e[i]);
    return sum;
  }
};

bool is_even(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return (bits & 1) == 0;
}

}  // namespace

double rational_weighted_mean(const std::array<double, 3>& w, const std::array<double, 3>& x, int n) {
  Exact_rational sum = 0, numerator = 0;
  for (int k = 0; k < n; ++k) {
    sum += Exact_rational(w[k]);
    numerator += Exact_rational(w[k]) * Exact_rational(x[k]);
  }
  return round_to_double(Exact_rational(numerator / sum));
}

double rounded_weighted_mean(const std::array<double, 3>& w, const std::array<double, 3>& x, int n) {
  if (n < 1 || n > 3) throw PreconditionError("rounded_weighted_mean: 1 to 3 terms");
  for (int k = 0; k < n; ++k)
    if (!(w[k] > 0.0) || !std::isfinite(w[k]) || !std::isfinite(x[k]))
      throw PreconditionError("rounded_weighted_mean: weights must be finite and positive, values finite");
  bool all_zero = true;
  for (int k = 0; k < n; ++k) {
    if (!in_error_free_range(w[k]) || !in_error_free_range(x[k])) return rational_weighted_mean(w, x, n);
    all_zero = all_zero && x[k] == 0.0;
  }
  if (all_zero) return 0.0;
  Expansion numerator, denominator;
  for (int k = 0; k < n; ++k) {
    numerator.add_product(w[k], x[k]);
    denominator.add(w[k]);
  }
  if (numerator.sign() == 0) return 0.0;  // the rational zero rounds to +0
  // Proposal: q1 = N / D in doubles, corrected by c ~ (N - q1 D) / D, the residual
  // taken exactly and then rounded: v = N / D = q1 + (N - q1 D) / D exactly.
  const double q1 = numerator.approximate() / denominator.approximate();
  Expansion residual = numerator;
  for (int i = 0; i < denominator.n; ++i) residual.add_product(-q1, denominator.e[i]);
  const double ad = denominator.approximate(), c = residual.approximate() / ad;
  // r + tail = q1 + c exactly, and |v - (r + tail)| = |R / D - c| is bounded from the
  // summation errors of R and D (below 2 n u times their magnitudes: recursive
  // summation, with room for the magnitudes' own rounding) and the division's u. When
  // r + tail is farther than twice that from both midpoints around r, r is the correctly
  // rounded v; otherwise (ties, and a chance of about 1e-14) the midpoints are compared
  // with v exactly below. D is a sum of positive weights, so ad is accurate.
  double r, tail;
  two_sum(q1, c, r, tail);
  {
    constexpr double u = 0x1p-53;
    const double error_r = 2.0 * residual.n * u * residual.magnitude() * (1 + 0x1p-40);
    const double error_d = 2.0 * denominator.n * u * denominator.magnitude() * (1 + 0x1p-40);
    if (in_error_free_range(r) && r != 0.0 && ad > 0.0 && error_d <= 0.01 * ad) {
      const double bound = 2.0 * ((error_r + std::abs(c) * error_d) / (ad - error_d) + 2.0 * u * std::abs(c));
      const double up = next_up(r), down = next_down(r);
      if (tail + bound < 0.5 * (up - r) && tail - bound > -0.5 * (r - down)) return r;
    }
  }
  // sign(N / D - (r + s) / 2) = sign(2 N - (r + s) D), since D > 0.
  const auto side_of_midpoint = [&](double s) {
    Expansion e;
    for (int i = 0; i < numerator.n; ++i) e.add(2.0 * numerator.e[i]);
    for (int i = 0; i < denominator.n; ++i) {
      e.add_product(-r, denominator.e[i]);
      e.add_product(-s, denominator.e[i]);
    }
    return e.sign();
  };
  for (int step = 0; step < 4; ++step) {
    if (!in_error_free_range(r) || r == 0.0) break;
    const double up = next_up(r), down = next_down(r);
    const int above = side_of_midpoint(up);
    if (above > 0) {
      r = up;
      continue;
    }
    const int below = side_of_midpoint(down);
    if (below < 0) {
      r = down;
      continue;
    }
    if (above == 0) return is_even(r) ? r : up;  // a tie: to even
    if (below == 0) return is_even(r) ? r : down;
    return r;
  }
  return rational_weighted_mean(w, x, n);
}

}  // namespace ism
