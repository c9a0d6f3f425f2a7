#pragma once
// The plain scalar baseline of the 1D theta step (same slice-major layout and the same LU
// factors as Monodomain1D's batched Thomas sweep), compiled without vectorization.
#include <cstddef>

namespace muscle_emg::bench {

// Lumped-mass theta-scheme coefficients for `fibers` straight fibers of `nodes` nodes, spacing h
// [cm], diffusivity c [cm^2/ms], step dt [ms]: fills b_diag, b_off, a_off, inv, upper (F Z each).
void scalar_coefficients(std::size_t fibers, std::size_t nodes, double h, double c, double dt, double theta,
                         double* b_diag, double* b_off, double* a_off, double* inv, double* upper);

// One theta step in place: v <- A^-1 B v, scalar loops (fiber by fiber).
void scalar_theta_step(std::size_t fibers, std::size_t nodes, const double* b_diag, const double* b_off,
                       const double* a_off, const double* inv, const double* upper, double* work, double* v);

}  // namespace muscle_emg::bench
