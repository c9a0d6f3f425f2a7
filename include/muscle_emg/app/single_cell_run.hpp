#pragma once
/// @file
/// `muscle-emg SCENARIO --single-cell --output DIR`: one cell of the scenario's cell model, with
/// its integrator (cell.integrator: heun at fiber.dt_0d, or cvode), the first fiber.stimuli
/// entry's protocol at its first time as the stimulus (the whole amplitude: a single cell has no
/// stimulus length), from t = 0 to simulation.end_time. Writes DIR/cell.csv (header `t` [ms]
/// then every state by its CellML name, in the model's units; a row every 0.01 ms, or every
/// fiber.dt_0d when that is longer) and, when Debian's python3 with matplotlib is there,
/// DIR/cell.png by scripts/plot_cell.py.

#include <mpi.h>

#include "muscle_emg/app/command_line.hpp"

namespace muscle_emg {

/// Collective (rank 0 integrates and writes; the others wait). Throws InputError for bad input
/// (located), RuntimeError when the integration fails. Returns the exit status (0).
int run_single_cell(const CommandLine& command_line, MPI_Comm comm);

}  // namespace muscle_emg
