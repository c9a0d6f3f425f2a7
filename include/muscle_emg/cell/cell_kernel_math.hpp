#pragma once
/// @file
/// The inline math of the generated cell kernels (included by every source that
/// muscle-emg-cellml-codegen writes, shipped or a user's plugin): e^x for the vectorized loops,
/// x / (e^x - 1) continued at 0, branch-free min/max. Header-only, no project dependencies beyond
/// the C++ standard library; tested in tests/unit/cell/test_cellml_kernels.cpp.

#include <cmath>
#include <cstdint>
#include <cstring>

namespace muscle_emg::cell_kernel_math {

// x / (e^x - 1) from x and ex = e^x, continued by its limit 1 at x = 0: the Bernoulli series
// (through x^10, truncation < 3e-17) where |x| < 0.25, the quotient elsewhere, selected without
// a branch; where the series is taken the quotient's denominator is 1, so no lane divides 0 by 0.
[[gnu::always_inline]] inline double exprel(double x, double ex) {
  const bool near_zero = std::fabs(x) < 0.25;
  const double quotient = x / (near_zero ? 1.0 : ex - 1.0);
  const double x2 = x * x;
  const double series =
      1.0 - 0.5 * x +
      x2 * (1.0 / 12.0 +
            x2 * (-1.0 / 720.0 + x2 * (1.0 / 30240.0 + x2 * (-1.0 / 1209600.0 + x2 * (1.0 / 47900160.0)))));
  return near_zero ? series : quotient;
}
// e^x for the vectorized kernels, inline so that the loop vectorizes it with FMAs (about 1.5x
// faster than glibc's libmvec _ZGVeN8v_exp here): x = n ln2 + r, |r| <= ln2/2 (Cody-Waite, ln2
// in two parts), e^r by its Taylor polynomial through r^13 (truncation < 2e-16), times 2^n from
// the exponent bits. Within 1 ulp of libm for -708 <= x <= 709 (tests/unit/cell); x is clamped
// to that range (no infinities or subnormals: the kernels run with -ffinite-math-only).
[[gnu::always_inline]] inline double kernel_exp(double x) {
  x = x < -708.0 ? -708.0 : (x > 709.0 ? 709.0 : x);
  const double n = std::floor(x * 1.4426950408889634 + 0.5);
  double r = std::fma(-n, 0x1.62e42fee00000p-1, x);
  r = std::fma(-n, 0x1.a39ef35793c76p-33, r);
  double p = 1.0 / 6227020800.0;
  p = std::fma(p, r, 1.0 / 479001600.0);
  p = std::fma(p, r, 1.0 / 39916800.0);
  p = std::fma(p, r, 1.0 / 3628800.0);
  p = std::fma(p, r, 1.0 / 362880.0);
  p = std::fma(p, r, 1.0 / 40320.0);
  p = std::fma(p, r, 1.0 / 5040.0);
  p = std::fma(p, r, 1.0 / 720.0);
  p = std::fma(p, r, 1.0 / 120.0);
  p = std::fma(p, r, 1.0 / 24.0);
  p = std::fma(p, r, 1.0 / 6.0);
  p = std::fma(p, r, 0.5);
  p = std::fma(p, r, 1.0);
  p = std::fma(p, r, 1.0);
  const std::int64_t bits = (static_cast<std::int64_t>(n) + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}
[[gnu::always_inline]] inline double select_min(double a, double b) { return b < a ? b : a; }
[[gnu::always_inline]] inline double select_max(double a, double b) { return b > a ? b : a; }

}  // namespace muscle_emg::cell_kernel_math
