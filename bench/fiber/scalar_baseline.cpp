#include "scalar_baseline.hpp"

namespace muscle_emg::bench {

void scalar_coefficients(std::size_t F, std::size_t Z, double h, double c, double dt, double theta,
                         double* b_diag, double* b_off, double* a_off, double* inv, double* upper) {
  const double s = dt * c;
  for (std::size_t f = 0; f < F; ++f) {
    double previous_upper = 0, previous_off = 0;
    for (std::size_t k = 0; k < Z; ++k) {
      const std::size_t n = f + F * k;
      const double h_lo = k > 0 ? h : 0, h_hi = k + 1 < Z ? h : 0;
      const double md = (h_lo + h_hi) / 2, kd = (h_lo > 0 ? 1 / h_lo : 0) + (h_hi > 0 ? 1 / h_hi : 0);
      const double ko = h_hi > 0 ? -1 / h_hi : 0;
      const double a_diag = md + theta * s * kd;
      b_diag[n] = md - (1 - theta) * s * kd;
      b_off[n] = -(1 - theta) * s * ko;
      a_off[n] = theta * s * ko;
      const double pivot = a_diag - previous_off * previous_upper;
      inv[n] = 1 / pivot;
      upper[n] = a_off[n] / pivot;
      previous_upper = upper[n];
      previous_off = a_off[n];
    }
  }
}

void scalar_theta_step(std::size_t F, std::size_t Z, const double* b_diag, const double* b_off,
                       const double* a_off, const double* inv, const double* upper, double* work, double* v) {
  for (std::size_t f = 0; f < F; ++f) {
    for (std::size_t k = 0; k < Z; ++k) {
      const std::size_t n = f + F * k;
      double r = b_diag[n] * v[n];
      if (k + 1 < Z) r += b_off[n] * v[n + F];
      if (k > 0) r += b_off[n - F] * v[n - F];
      work[n] = r;
    }
    work[f] *= inv[f];
    for (std::size_t k = 1; k < Z; ++k) {
      const std::size_t n = f + F * k;
      work[n] = (work[n] - a_off[n - F] * work[n - F]) * inv[n];
    }
    v[f + F * (Z - 1)] = work[f + F * (Z - 1)];
    for (std::size_t k = Z - 1; k-- > 0;) {
      const std::size_t n = f + F * k;
      v[n] = work[n] - upper[n] * v[n + F];
    }
  }
}

}  // namespace muscle_emg::bench
