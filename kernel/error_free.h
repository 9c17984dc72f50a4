// Error-free transformations of doubles (Dekker 1971, Knuth; Shewchuk 1997): a sum or a
// product of two doubles as a rounded result plus the exact remainder, both doubles.
// Exact when nothing overflows or lands among the subnormals; callers keep their
// operands inside a safe range and take an exact path outside it.
//
// WARNING: exact only if the compiler does not contract a * b + c into one fused
// operation (GCC does by default in C++ when the target has FMA, and then Veltkamp's
// split below is wrong). Every file using these is compiled with -ffp-contract=off
// (kernel/CMakeLists.txt); where the target has a fast FMA the product uses it.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace ism {

// Zero, or a magnitude inside which every transformation below is exact and the error
// bounds their callers compute stay far above the subnormals (no overflow either).
inline bool in_error_free_range(double v) {
  const double a = std::abs(v);
  return a == 0.0 || (a >= 0x1p-300 && a <= 0x1p300);
}

// The neighbouring doubles of a finite nonzero v (towards +infinity, -infinity).
inline double next_up(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  bits = v > 0.0 ? bits + 1 : bits - 1;
  std::memcpy(&v, &bits, sizeof bits);
  return v;
}
inline double next_down(double v) { return -next_up(-v); }

// s + e == a + b exactly, s = fl(a + b).
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  e = (a - (s - bv)) + (b - bv);
}

// The same when |a| >= |b| (or a is zero), in three operations.
inline void fast_two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  e = b - (s - a);
}

// p + e == a * b exactly, p = fl(a * b): with a hardware FMA its remainder, otherwise
// Dekker's product with Veltkamp splits (std::fma would be a slow library call).
inline void two_product(double a, double b, double& p, double& e) {
  p = a * b;
#if defined(__FP_FAST_FMA)
  e = std::fma(a, b, -p);
#else
  const auto split = [](double v, double& hi, double& lo) {
    const double t = 134217729.0 * v;  // 2^27 + 1
    hi = t - (t - v);
    lo = v - hi;
  };
  double ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  e = al * bl - (((p - ah * bh) - al * bh) - ah * bl);
#endif
}

}  // namespace ism
