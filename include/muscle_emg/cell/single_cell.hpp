#pragma once
/// @file
/// One cell of a model on its own, as OpenCOR and Myokit users explore a model before a tissue
/// run (`muscle-emg SCENARIO --single-cell`): started at the model's initial (rest) state, one
/// stimulus pulse, integrated by the fibers' Heun kernel at a fixed step or by SUNDIALS CVODE
/// (BDF, dense Newton, adaptive steps: the accurate reference).
///
/// Heun treats the stimulus as the fiber solver's 0D part does (Stimulation): a current pulse
/// enters each step as its mean over the step; a clamp sets Vm after every step it overlaps.
/// CVODE (CvodeCellIntegrator) restarts at every sample and at the pulse's edges; during a clamp Vm
/// is set to the clamp value at each interval's ends, as Heun's steps do.
/// Serial, no MPI.

#include <vector>

#include "muscle_emg/cell/cell_model.hpp"
#include "muscle_emg/cell/cell_model_keys.hpp"

namespace muscle_emg {

/// A rectangular pulse on [start, start + duration).
struct CellPulse {
  bool clamp = false;      ///< a voltage clamp, else a current pulse
  double start = 0.0;      ///< [ms]
  double duration = 0.25;  ///< [ms]
  double amplitude = 0.0;  ///< current density [uA/cm^2] (positive depolarizes) or clamp Vm [mV]
};

/// Samples of every state.
struct CellTrace {
  std::vector<double> times;                ///< [ms]
  std::vector<std::vector<double>> states;  ///< per sample, state_count values (the model's units)
};

/// Integrates from t = 0 to `end_time` [ms], sampling every `sample_interval` [ms] (and at 0 and
/// at the end). Heun: steps of `dt` [ms], samples on the nearest step. Throws RuntimeError when
/// CVODE fails or a state turns NaN (naming the time and the state).
CellTrace solve_single_cell(const CellModel& model, const CellIntegratorParameters& integrator,
                            const CellPulse& pulse, double end_time, double dt, double sample_interval);

}  // namespace muscle_emg
