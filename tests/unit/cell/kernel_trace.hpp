#pragma once
/// @file
/// Test support: one cell of any compiled cell model (a CellKernelTable), started from the
/// table's initial states and stimulated by one rectangular pulse, integrated either by SUNDIALS
/// CVODE (BDF, dense Newton, on the table's scalar reference rhs: the independent oracle) or by
/// the table's vectorized Heun kernel on a single cell.

#include <cstddef>
#include <limits>
#include <vector>

#include "muscle_emg/cell/cell_kernel_abi.h"

namespace muscle_emg::test {

struct KernelPulse {
  double start = 0.0;        ///< [ms]
  double duration = 0.5;     ///< [ms]
  double amplitude = 150.0;  ///< [uA/cm^2], positive depolarizes
};

struct KernelTrace {
  std::vector<double> times;                                    ///< [ms], every sample interval from 0
  std::vector<std::vector<double>> states;                      ///< all states at `times`
  double peak_time = std::numeric_limits<double>::quiet_NaN();  ///< the largest maximum of Vm above 0 mV [ms]
  double peak_vm = std::numeric_limits<double>::quiet_NaN();    ///< [mV]
};

/// CVODE at relative tolerance rtol (absolute rtol * max(|y0|, 1e-3) per state), restarted at the
/// pulse's edges, the peak (the largest maximum) by root finding on dVm/dt.
KernelTrace kernel_cvode(const CellKernelTable& kernel, const KernelPulse& pulse, double end_time,
                         double sample_interval, double rtol);

/// Heun steps of dt (pulse edges, sample interval and end time multiples of dt); the peak by a
/// parabola through the largest sample and its neighbours. Stops early (returning what it has)
/// when a state is no longer finite.
KernelTrace kernel_heun(const CellKernelTable& kernel, const KernelPulse& pulse, double end_time,
                        double sample_interval, double dt);

/// max over samples of |a - b| of state s (same sample times), up to the shorter trace's end.
double max_state_difference(const KernelTrace& a, const KernelTrace& b, int s);

}  // namespace muscle_emg::test
