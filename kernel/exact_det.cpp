#include "kernel/exact_det.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <gmp.h>

namespace ism {
namespace {

// GMP integers reused by one thread (each call would otherwise allocate a dozen).
struct Scratch {
  std::array<mpz_t, 6> m;
  mpz_t u, v, w;
  Scratch() {
    for (mpz_t& x : m) mpz_init2(x, 128);
    mpz_init2(u, 256), mpz_init2(v, 256), mpz_init2(w, 256);
  }
  ~Scratch() {
    for (mpz_t& x : m) mpz_clear(x);
    mpz_clear(u), mpz_clear(v), mpz_clear(w);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

}  // namespace

Exact_rational exact_det_2(const Point_2& a, const Point_2& b, const Point_2& c) {
  static thread_local Scratch s;
  const std::array<double, 6> value{a.x(), a.y(), b.x(), b.y(), c.x(), c.y()};
  // value[i] = mantissa[i] * 2^exponent[i], mantissa an integer of at most 53 bits.
  std::array<long long, 6> mantissa{};
  std::array<int, 6> exponent{};
  int least = INT_MAX;
  for (int i = 0; i < 6; ++i) {
    if (value[i] == 0) continue;
    int e = 0;
    const double fraction = std::frexp(value[i], &e);  // value = fraction 2^e, 0.5 <= |fraction| < 1
    mantissa[i] = static_cast<long long>(std::ldexp(fraction, 53));
    exponent[i] = e - 53;
    least = std::min(least, exponent[i]);
  }
  Exact_rational out;
  if (least == INT_MAX) return out;  // all six are zero
  for (int i = 0; i < 6; ++i) {
    mpz_set_si(s.m[i], mantissa[i]);
    if (mantissa[i] != 0) mpz_mul_2exp(s.m[i], s.m[i], static_cast<mp_bitcnt_t>(exponent[i] - least));
  }
  // Integers over 2^least: (bx - ax)(cy - ay) - (by - ay)(cx - ax), over 2^(2 least).
  mpz_sub(s.u, s.m[2], s.m[0]);
  mpz_sub(s.v, s.m[5], s.m[1]);
  mpz_mul(s.w, s.u, s.v);
  mpz_sub(s.u, s.m[3], s.m[1]);
  mpz_sub(s.v, s.m[4], s.m[0]);
  mpz_submul(s.w, s.u, s.v);
  if (mpz_sgn(s.w) == 0) return out;
  mpq_ptr q = out.get_mpq_t();
  const long long power = 2LL * least;
  if (power >= 0) {
    mpz_mul_2exp(mpq_numref(q), s.w, static_cast<mp_bitcnt_t>(power));
    mpz_set_ui(mpq_denref(q), 1);
    return out;
  }
  // Canonical form: the only common factors of w and 2^-power are twos.
  const mp_bitcnt_t twos = std::min<mp_bitcnt_t>(mpz_scan1(s.w, 0), static_cast<mp_bitcnt_t>(-power));
  mpz_tdiv_q_2exp(mpq_numref(q), s.w, twos);
  mpz_set_ui(mpq_denref(q), 1);
  mpz_mul_2exp(mpq_denref(q), mpq_denref(q), static_cast<mp_bitcnt_t>(-power) - twos);
  return out;
}

}  // namespace ism
