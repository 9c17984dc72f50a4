// Error-free transformations of doubles (Dekker 1971, Knuth; Shewchuk 1997): a sum or a
// product of two doubles as a rounded result plus the exact remainder, both doubles.
// Exact when nothing overflows or lands among the subnormals; callers keep their
// operands inside a safe range and take an exact path outside it.
#pragma once

namespace ism {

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

// p + e == a * b exactly, p = fl(a * b): Dekker's product with Veltkamp splits, inline
// where std::fma would be a library call unless the build targets FMA.
inline void two_product(double a, double b, double& p, double& e) {
  p = a * b;
  const auto split = [](double v, double& hi, double& lo) {
    const double t = 134217729.0 * v;  // 2^27 + 1
    hi = t - (t - v);
    lo = v - hi;
  };
  double ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  e = al * bl - (((p - ah * bh) - al * bh) - ah * bl);
}

}  // namespace ism
