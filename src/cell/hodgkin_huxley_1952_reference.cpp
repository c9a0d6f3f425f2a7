// The Hodgkin-Huxley 1952 model in its reference form: six libm exp calls per rate evaluation,
// no sharing, no fast-math, the singularity by a branch (series or quotient). Compiled without vector flags
// (-fno-tree-vectorize): heun_step_reference() is the scalar baseline of bench/cell and the reference of the
// tests; rhs() is what the tests' CVODE solutions integrate.
#include <algorithm>
#include <cmath>

#include "exprel_inverse.hpp"
#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

double HodgkinHuxley1952::exprel_inverse(double x) {
  return std::abs(x) < exprel::series_limit ? exprel::series(x) : x / (std::exp(x) - 1.0);
}

GateRates HodgkinHuxley1952::rates(double vm) const {
  const double v = vm - parameters_.resting_potential;
  // Constant divisors as multiplications (no -ffast-math here to do it): a fair scalar baseline.
  return {phi_ * exprel_inverse((25.0 - v) * 0.1),       phi_ * 4.0 * std::exp(v * (-1.0 / 18.0)),
          phi_ * 0.07 * std::exp(v * (-1.0 / 20.0)),     phi_ / (std::exp((30.0 - v) * 0.1) + 1.0),
          phi_ * 0.1 * exprel_inverse((10.0 - v) * 0.1), phi_ * 0.125 * std::exp(v * (-1.0 / 80.0))};
}

double HodgkinHuxley1952::ionic_current(double vm, double m, double h, double n) const {
  const HodgkinHuxleyParameters& p = parameters_;
  return p.g_na * m * m * m * h * (vm - p.e_na()) + p.g_k * n * n * n * n * (vm - p.e_k()) +
         p.g_l * (vm - p.e_l());
}

void HodgkinHuxley1952::rhs(const double y[4], double i_stim, double dydt[4]) const {
  const GateRates r = rates(y[0]);
  dydt[0] = (i_stim - ionic_current(y[0], y[1], y[2], y[3])) * inv_cm_;
  dydt[1] = r.alpha_m * (1.0 - y[1]) - r.beta_m * y[1];
  dydt[2] = r.alpha_h * (1.0 - y[2]) - r.beta_h * y[2];
  dydt[3] = r.alpha_n * (1.0 - y[3]) - r.beta_n * y[3];
}

std::array<double, 3> HodgkinHuxley1952::gate_steady_state(double vm) const {
  const GateRates r = rates(vm);
  return {r.alpha_m / (r.alpha_m + r.beta_m), r.alpha_h / (r.alpha_h + r.beta_h),
          r.alpha_n / (r.alpha_n + r.beta_n)};
}

std::array<double, 4> HodgkinHuxley1952::rest_state() const {
  // Newton on f(V) = I_ion(V, gates at steady state) from E_R, with a central-difference slope
  // and steps limited to 1 mV; the root is where the membrane rests.
  const auto f = [this](double vm) {
    const auto g = gate_steady_state(vm);
    return ionic_current(vm, g[0], g[1], g[2]);
  };
  double vm = parameters_.resting_potential;
  bool converged = false;
  for (int iteration = 0; iteration < 100 && !converged; ++iteration) {
    const double delta = 1e-4;
    const double slope = (f(vm + delta) - f(vm - delta)) / (2.0 * delta);
    MUSCLE_EMG_VERIFY(slope != 0.0 && std::isfinite(slope),
                      "Hodgkin-Huxley rest state: the current-voltage curve is flat");
    const double step = std::clamp(-f(vm) / slope, -1.0, 1.0);
    vm += step;
    converged = std::abs(step) < 1e-13 * (1.0 + std::abs(vm));
  }
  MUSCLE_EMG_VERIFY(converged && std::abs(f(vm)) < 1e-10,
                    "Hodgkin-Huxley rest state: no potential with zero ionic current near E_R");
  const auto g = gate_steady_state(vm);
  return {vm, g[0], g[1], g[2]};
}

void HodgkinHuxley1952::heun_step_reference(double dt, std::size_t count, double* vm, double* m, double* h,
                                            double* n, const double* i_stim) const {
  for (std::size_t i = 0; i < count; ++i) {
    const double y0[4] = {vm[i], m[i], h[i], n[i]};
    const double s = i_stim != nullptr ? i_stim[i] : 0.0;
    double d0[4], y1[4], d1[4];
    rhs(y0, s, d0);
    for (int k = 0; k < 4; ++k) y1[k] = y0[k] + dt * d0[k];
    rhs(y1, s, d1);
    vm[i] = y0[0] + 0.5 * dt * (d0[0] + d1[0]);
    m[i] = y0[1] + 0.5 * dt * (d0[1] + d1[1]);
    h[i] = y0[2] + 0.5 * dt * (d0[2] + d1[2]);
    n[i] = y0[3] + 0.5 * dt * (d0[3] + d1[3]);
  }
}

}  // namespace muscle_emg
