#pragma once
/// @file
/// All scenario keys of the application: each component declares its own; this collects them,
/// and checks what involves keys of several components.

#include "muscle_emg/scenario/parameter_registry.hpp"
#include "muscle_emg/scenario/scenario.hpp"

namespace muscle_emg {

/// The registry of every key muscle-emg reads (immutable, built on first use).
const ParameterRegistry& scenario_registry();

/// Splitting steps a run may take: 10^9 steps of even one fiber take days, and more would
/// only show a mistaken simulation.end_time or fiber.dt_splitting.
inline constexpr double max_splitting_steps = 1e9;
/// Output steps a run may write (fibers.h5, volume.h5): each holds every node of its grid.
inline constexpr double max_output_steps = 1e6;
/// phi_e solves a run may take (each a 3D GMRES solve and one EMG sample).
inline constexpr double max_volume_solves = 1e7;

/// Checkpoints a run may write by checkpoint.interval: each writes every fiber's state.
inline constexpr double max_checkpoints = 1e4;
/// Firings a run may draw (recruitment: MUs x peak rate x end time): each is held in memory on
/// every rank, and 10^8 of them is a minute of 1,000 MUs at 1.6 kHz.
inline constexpr double max_firings = 1e8;

/// The checks between the run's length and its steps: simulation.end_time over
/// fiber.dt_splitting, and the counts of output.interval, volume.dt and checkpoint.interval per run, and the
/// firings the motor units may draw in that time. Located InputErrors; reads nothing else. Not collective.
void check_run_lengths(const ScenarioView& scenario);

}  // namespace muscle_emg
