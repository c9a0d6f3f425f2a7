#pragma once
/// @file
/// x / (e^x - 1), the shape of the Hodgkin-Huxley rates alpha_m and alpha_n, whose removable
/// singularity at x = 0 (limit 1) both kernels treat the same way: near 0 its Bernoulli series,
/// elsewhere the quotient. Private to src/cell (included by the kernel and the reference).

#include <cmath>

namespace muscle_emg::exprel {

/// Below this |x| the series is used. There the quotient would lose about eps / |x| to the
/// cancellation in e^x - 1 (at most 4.4e-16 / 0.25, a few ulp); the series' first omitted term
/// is B_12 x^12 / 12! < 3e-17.
constexpr double series_limit = 0.25;

/// 1 - x/2 + x^2/12 - x^4/720 + x^6/30240 - x^8/1209600 + x^10/47900160 (B_n x^n / n!).
[[gnu::always_inline]] inline double series(double x) {
  const double x2 = x * x;
  return 1.0 - 0.5 * x +
         x2 * (1.0 / 12.0 + x2 * (-1.0 / 720.0 +
                                  x2 * (1.0 / 30240.0 + x2 * (-1.0 / 1209600.0 + x2 * (1.0 / 47900160.0)))));
}

/// Branch-free from x and ex = e^x: both candidates are computed and one is selected (a vector
/// blend); where the series is taken the quotient's denominator is 1, so no lane divides 0 by 0.
[[gnu::always_inline]] inline double blend(double x, double ex) {
  const bool near_zero = std::abs(x) < series_limit;
  const double denominator = near_zero ? 1.0 : ex - 1.0;
  const double quotient = x / denominator;
  return near_zero ? series(x) : quotient;
}

}  // namespace muscle_emg::exprel
