#pragma once
/// @file
/// The motor-unit ground truth beside the EMG: `motor_units.h5` (collective, parallel HDF5,
/// natural fiber order, nothing gathered) and a CSV of all firings. Datasets are described in
/// docs/output.md (section motor_units.h5 and firings.csv).

#include <mpi.h>

#include <string>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/motor/motor_units.hpp"

namespace muscle_emg {

/// Collective on `comm`. Writes `path` (truncating it): per fiber (written by the owners of the
/// k = 0 slice, each its own hyperslab) the MU, the junction node and its position; per MU the
/// table (shares, fiber counts, thresholds, peak rates, territories); the firing times as a
/// flat array with offsets. Positions [cm] are `mesh`'s (a territory centre of a mesh file's
/// muscle: the fiber nearest to it, at mid-length).
void write_motor_units_h5(const std::string& path, const MotorUnits& units, const MuscleMesh& mesh,
                          MPI_Comm comm);

/// Collective on `comm` (rank 0 writes): every firing as a line `mu,time_ms` (MU 0-based,
/// time in ms, sorted by time then MU); read back by motor_units.firings.source = csv.
void write_firings_csv(const std::string& path, const FiringTimes& times, MPI_Comm comm);

}  // namespace muscle_emg
