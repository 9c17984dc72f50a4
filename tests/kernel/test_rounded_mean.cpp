// rounded_weighted_mean is the rational (sum w_k x_k) / (sum w_k) rounded to nearest,
// ties to even, bit for bit: on random inputs of every scale, on means that cancel to
// almost nothing, on exact midpoints between two doubles (ties), at binade boundaries,
// and beyond the range its error-free arithmetic covers (the rational path).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "kernel/error.h"
#include "kernel/rounded_mean.h"

namespace ism {
namespace {

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

void require_same(const std::array<double, 3>& w, const std::array<double, 3>& x, int n) {
  const double got = rounded_weighted_mean(w, x, n), want = rational_weighted_mean(w, x, n);
  INFO("n " << n << ", w " << w[0] << " " << w[1] << " " << w[2] << ", x " << x[0] << " " << x[1] << " " << x[2]
            << ": got " << got << ", want " << want);
  REQUIRE(bits(got) == bits(want));
}

}  // namespace

TEST_CASE("rounded weighted means equal the rounded rational on random inputs of every scale", "[kernel][numbers]") {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-60, 60), count(1, 3);
  for (int trial = 0; trial < 100000; ++trial) {
    const int n = count(rng);
    std::array<double, 3> w{}, x{};
    const int scale = exponent(rng);
    for (int k = 0; k < n; ++k) {
      w[k] = std::ldexp(unit(rng) + 1e-3, trial % 3 == 0 ? exponent(rng) : 0);
      x[k] = std::ldexp(sym(rng), scale + (trial % 5 == 0 ? exponent(rng) / 4 : 0));
    }
    require_same(w, x, n);
  }
}

TEST_CASE("rounded weighted means cancel, tie and cross binades like the rational", "[kernel][numbers]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.5, 1.0);
  for (int trial = 0; trial < 20000; ++trial) {
    // Cancellation: two large opposite values and a tiny third.
    const double big = std::ldexp(unit(rng), 40);
    const double w0 = unit(rng), w1 = std::nextafter(w0, 2.0 * (trial % 2) - 1.0);
    require_same({w0, w1, 1e-3}, {big, -big, std::ldexp(unit(rng), -30)}, 3);
    // Exact ties: the midpoint of two neighbouring doubles, with equal weights.
    const double r = std::ldexp(unit(rng), (trial % 200) - 100);
    const double s = std::nextafter(r, 10.0 * r);
    const double weight = std::ldexp(unit(rng), trial % 7);
    require_same({weight, weight, 0.0}, {r, s, 0.0}, 2);
    require_same({weight, weight, 0.0}, {-r, -s, 0.0}, 2);
    // Ties of three: weights 1, 1, 2 around a midpoint.
    require_same({1.0, 1.0, 2.0}, {r, s, std::nextafter(r, 0.0)}, 3);
    // Binade boundaries: values at and just below powers of two.
    const double p = std::ldexp(1.0, (trial % 100) - 50);
    require_same({unit(rng), unit(rng), unit(rng)}, {p, std::nextafter(p, 0.0), p}, 3);
  }
  // Exactly representable means, zeros and signs.
  require_same({1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}, 3);
  require_same({1.0, 3.0, 0.0}, {-3.0, 1.0, 0.0}, 2);  // exactly zero
  require_same({0.25, 0.25, 0.5}, {1.0, 3.0, 2.0}, 3);
  require_same({1.0, 0.0, 0.0}, {-0.0, 0.0, 0.0}, 1);
}

TEST_CASE("rounded weighted means beyond the error-free range take the rational path", "[kernel][numbers]") {
  const double tiny = std::numeric_limits<double>::denorm_min(), huge = std::numeric_limits<double>::max() / 4;
  require_same({1.0, 1.0, 1.0}, {huge, huge, -huge / 3}, 3);
  require_same({1e-310, 1.0, 1.0}, {1.0, 2.0, 3.0}, 3);
  require_same({1.0, 1.0, 0.0}, {tiny, 3 * tiny, 0.0}, 2);
  require_same({1.0, 1.0, 0.0}, {1e-200, -1e-200 * (1 + 1e-15), 0.0}, 2);  // cancels into the subnormals' range
  require_same({1e300, 1e-300, 1.0}, {1.0, 1e300, -1.0}, 3);
  CHECK_THROWS_AS(rounded_weighted_mean({0.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, 3), PreconditionError);
  CHECK_THROWS_AS(rounded_weighted_mean({1.0, 1.0, 1.0}, {1.0, std::nan(""), 1.0}, 3), PreconditionError);
  CHECK_THROWS_AS(rounded_weighted_mean({1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, 4), PreconditionError);
}

}  // namespace ism
