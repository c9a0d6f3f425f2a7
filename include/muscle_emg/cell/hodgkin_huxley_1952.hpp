#pragma once
/// @file
/// The Hodgkin-Huxley (1952) membrane model: 4 states (Vm, m, h, n), in the CellML convention
/// (rest E_R = -75 mV), with a temperature factor phi = Q10^((T - T_ref)/10) on all six gating
/// rates. All functions are serial (no MPI) and thread-safe (the model is immutable).
///
/// Equations (v = Vm - E_R [mV], the depolarization from rest; rates in [1/ms]):
///   Cm dVm/dt = i_stim - I_ion,
///   I_ion = g_Na m^3 h (Vm - E_Na) + g_K n^4 (Vm - E_K) + g_L (Vm - E_L)      [uA/cm^2]
///   dx/dt = alpha_x (1 - x) - beta_x x,  x in {m, h, n}
///   alpha_m = phi (25 - v) / 10 / (exp((25 - v)/10) - 1)   removable singularity at v = 25 (Vm = -50)
///   beta_m  = phi 4 exp(-v/18)
///   alpha_h = phi 0.07 exp(-v/20)
///   beta_h  = phi / (exp((30 - v)/10) + 1)
///   alpha_n = phi 0.01 (10 - v) / (exp((10 - v)/10) - 1)  removable singularity at v = 10 (Vm = -65)
///   beta_n  = phi 0.125 exp(-v/80)
/// Written in v, the rates move with the resting potential E_R; with the default E_R = -75 mV
/// they are exactly the CellML model's (alpha_m = 0.1 (Vm+50)/(1 - exp(-(Vm+50)/10)), ...).
///
/// Two kernels advance many cells by explicit Heun steps in struct-of-arrays storage:
/// - heun_step(): the production kernel, compiled with ${MUSCLE_EMG_KERNEL_FLAGS}
///   (-O3 -ffast-math -fopenmp-simd -march=native). Two exponentials per rate evaluation
///   instead of six: with a = exp((25 - v)/10), exp((30 - v)/10) = a e^0.5 and
///   exp((10 - v)/10) = a e^-1.5; with b = exp(-v/720), exp(-v/18) = b^40, exp(-v/20) = b^36,
///   exp(-v/80) = b^9 (720 = lcm(18, 20, 80)), formed by 7 multiplications. x/(e^x - 1) is
///   evaluated branch-free: both its Bernoulli series (|x| < 0.25, through x^10, truncation
///   < 1e-16) and the quotient (with the denominator replaced by 1 where the series is taken,
///   so no lane ever divides 0 by 0) are computed and one is selected (a vector blend).
///   Evidence (g++ 12.2, -march=native on the AMD EPYC of these machines, -fopt-info-vec):
///   "loop vectorized using 64 byte vectors" for both loop variants (with and without a
///   stimulus array), plus an epilogue "using 32 byte vectors"; the object calls glibc 2.36's
///   libmvec _ZGVeN8v_exp (AVX-512, 8 doubles) in the main loop, _ZGVdN4v_exp in the epilogue
///   and scalar exp only for the last < 4 cells; the main loop body's only branch is its back
///   edge (selects are vcmppd masks). kernel_build() says how a binary was built.
/// - heun_step_reference(): the plain scalar loop, the benchmark baseline and the test
///   reference: six libm exp calls per rate evaluation, no sharing, compiled without vector
///   flags (-fno-tree-vectorize, no -ffast-math); x/(e^x - 1) by a branch between the same
///   series and the quotient.
/// Both agree to about 1e-13 relative (tests/unit/cell).

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "muscle_emg/cell/cell_kernel_abi.h"
#include "muscle_emg/cell/cell_model.hpp"

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

/// The constants of the model; scenario keys under `cell.` (defaults: Hodgkin and Huxley 1952).
struct HodgkinHuxleyParameters {
  double temperature = 6.3;            ///< T [degC]
  double q10 = 3.0;                    ///< rate factor per 10 degC [1]
  double reference_temperature = 6.3;  ///< T_ref, where phi = 1 [degC]
  double capacitance = 1.0;            ///< Cm [uF/cm^2]
  double g_na = 120.0;                 ///< maximal sodium conductance [mS/cm^2]
  double g_k = 36.0;                   ///< maximal potassium conductance [mS/cm^2]
  double g_l = 0.3;                    ///< leak conductance [mS/cm^2]
  double resting_potential = -75.0;    ///< E_R [mV]
  double e_na_offset = 115.0;          ///< E_Na - E_R [mV]
  double e_k_offset = -12.0;           ///< E_K - E_R [mV]
  double e_l_offset = 10.613;          ///< E_L - E_R [mV]

  /// phi = q10^((temperature - reference_temperature)/10) [1].
  double rate_factor() const;
  double e_na() const { return resting_potential + e_na_offset; }  ///< [mV]
  double e_k() const { return resting_potential + e_k_offset; }    ///< [mV]
  double e_l() const { return resting_potential + e_l_offset; }    ///< [mV]

  static void declare(ParameterRegistry& registry);
  static HodgkinHuxleyParameters from(const ScenarioView& scenario);
};

/// The six gating rates at one potential [1/ms], temperature factor included.
struct GateRates {
  double alpha_m, beta_m, alpha_h, beta_h, alpha_n, beta_n;
};

class HodgkinHuxley1952 {
 public:
  static constexpr int state_count = 4;  // Vm, m, h, n

  explicit HodgkinHuxley1952(const HodgkinHuxleyParameters& p);
  const HodgkinHuxleyParameters& parameters() const { return parameters_; }

  /// The model's steady state {Vm [mV], m, h, n}: the gates at their steady values and Vm the
  /// root of I_ion(Vm, m_inf, h_inf, n_inf) = 0 next to E_R. With the default constants that
  /// root lies 0.0036 mV above E_R, because E_L - E_R = 10.613 mV is rounded; there rhs() is
  /// zero to rounding, whereas at Vm = E_R exactly dVm/dt would be 0.0042 mV/ms.
  std::array<double, 4> rest_state() const;
  /// {m, h, n} in steady state at the potential vm [mV]: alpha / (alpha + beta).
  std::array<double, 3> gate_steady_state(double vm) const;

  /// dy/dt for one cell, y = {Vm [mV], m, h, n}, with applied (stimulus) current density
  /// i_stim [uA/cm^2] (positive depolarizes); dydt in [mV/ms] and [1/ms]. Reference accuracy
  /// (libm, no fast-math): the right-hand side the CVODE references of the tests integrate.
  void rhs(const double y[4], double i_stim, double dydt[4]) const;

  /// One explicit Heun step of dt [ms] for `count` cells in struct-of-arrays storage, in place;
  /// vm [mV], gates [1]; i_stim [uA/cm^2] per cell, held constant over the step, may be
  /// nullptr (no stimulus). Vectorized (no branches in the loop), see the file comment.
  /// The arrays must not overlap.
  void heun_step(double dt, std::size_t count, double* vm, double* m, double* h, double* n,
                 const double* i_stim) const;
  /// The same vectorized step with six exponentials per rate evaluation instead of two (the
  /// textbook form); it exists to measure what sharing exponentials gains (bench/cell).
  void heun_step_unshared(double dt, std::size_t count, double* vm, double* m, double* h, double* n,
                          const double* i_stim) const;
  /// The same step by the plain scalar reference kernel (libm exp, six exponentials).
  void heun_step_reference(double dt, std::size_t count, double* vm, double* m, double* h, double* n,
                           const double* i_stim) const;

  /// Ionic current density I_ion [uA/cm^2] (positive outward) at vm [mV].
  double ionic_current(double vm, double m, double h, double n) const;

  /// The rates at vm [mV], reference form (six libm exp calls).
  GateRates rates(double vm) const;
  /// The rates as the vectorized kernel computes them (shared exponentials, branch-free
  /// singularity treatment), for `count` potentials; compiled with the kernel's flags.
  void rates_vectorized(std::size_t count, const double* vm, GateRates* out) const;

  /// Compiler, instruction set and exp implementation the vectorized kernel was built with.
  static std::string kernel_build();

  /// x / (exp(x) - 1), continued by its limit 1 at x = 0 (reference form: the Bernoulli series
  /// for |x| < 0.25, the quotient with libm exp elsewhere; accurate to a few ulp).
  static double exprel_inverse(double x);

 private:
  HodgkinHuxleyParameters parameters_;
  double phi_;     // rate factor [1]
  double inv_cm_;  // 1 / Cm [cm^2/uF]
};

/// This model behind the cell-kernel ABI (hodgkin_huxley_1952_kernel.cpp): name
/// "hodgkin_huxley_1952", states by their CellML names (membrane/V, sodium_channel_m_gate/m,
/// sodium_channel_h_gate/h, potassium_channel_n_gate/n), stimulus membrane/i_Stim, parameters
/// membrane/Cm, membrane/E_R, sodium_channel/g_Na, potassium_channel/g_K, leakage_current/g_L,
/// the reversal offsets sodium_channel/E_Na_offset, potassium_channel/E_K_offset,
/// leakage_current/E_L_offset, and the project's temperature factor temperature/T, temperature/Q10,
/// temperature/T_ref. Its initial state is the default constants' rest_state(). Static, immutable.
const CellKernelTable& hodgkin_huxley_1952_kernel();
/// The kernel's parameter array of `p` (in the table's order), and back.
std::vector<double> hodgkin_huxley_parameter_array(const HodgkinHuxleyParameters& p);
HodgkinHuxleyParameters hodgkin_huxley_parameters(const std::vector<double>& parameters);
/// The CellModel of the shipped hodgkin_huxley_1952 (the kernel generated from its CellML file,
/// which the runs use) with the constants `p`, set by parameter name.
CellModel hodgkin_huxley_cell_model(const HodgkinHuxleyParameters& p = {});

}  // namespace muscle_emg
