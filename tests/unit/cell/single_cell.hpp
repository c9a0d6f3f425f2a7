#pragma once
/// @file
/// Test support: one Hodgkin-Huxley cell, started at rest and stimulated by one current pulse,
/// integrated either by SUNDIALS CVODE (BDF, dense Newton; the independent reference) or by
/// the model's own Heun kernels. Both report samples and the action potential's landmarks.

#include <array>
#include <limits>
#include <vector>

#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"

namespace muscle_emg::test {

/// A rectangular current pulse on [start, start + duration).
struct Pulse {
  double start = 0.3;       ///< [ms]
  double duration = 0.6;    ///< [ms]
  double amplitude = 20.0;  ///< [uA/cm^2], positive depolarizes
};

/// Landmarks of the first action potential; NaN where there was none.
struct ActionPotential {
  double peak_time =
      std::numeric_limits<double>::quiet_NaN();               ///< first maximum of Vm above -25 mV rel. [ms]
  double peak_vm = std::numeric_limits<double>::quiet_NaN();  ///< Vm there [mV]
  double rise_time = std::numeric_limits<double>::quiet_NaN();  ///< Vm crosses E_R + 50 mV upwards [ms]
  double fall_time = std::numeric_limits<double>::quiet_NaN();  ///< ... and downwards again [ms]
  int peaks = 0;                                                ///< maxima above E_R + 50 mV
  double duration() const { return fall_time - rise_time; }     ///< [ms]
};

struct Trace {
  std::vector<double> times;                  ///< [ms], every sample interval from 0
  std::vector<std::array<double, 4>> states;  ///< {Vm [mV], m, h, n} at `times`
  ActionPotential ap;
};

/// CVODE at relative tolerance `rtol` (absolute 1e-3 rtol), stopping and restarting at the
/// pulse's edges; landmarks by CVODE's root finding.
Trace solve_cvode(const HodgkinHuxley1952& model, const Pulse& pulse, double end_time, double sample_interval,
                  double rtol);

enum class Kernel { vectorized, reference };

/// Heun steps of dt (the pulse edges, the sample interval and end_time must be multiples of
/// dt); peak by a parabola through the largest sample and its neighbours, crossings linear.
Trace solve_heun(const HodgkinHuxley1952& model, const Pulse& pulse, double end_time, double sample_interval,
                 double dt, Kernel kernel);

/// max over samples of |Vm_a - Vm_b| [mV] (same sample times required).
double max_vm_difference(const Trace& a, const Trace& b);

}  // namespace muscle_emg::test
