#pragma once
/// @file
/// A run's checkpoint: DIR/checkpoint.h5, everything a run needs to continue exactly where it
/// stopped. Distributed states are PETSc Vecs of the fiber and 3D DMs written in natural
/// ordering (PETSc's HDF5 viewer), so a checkpoint is read back on any number of ranks; the
/// small record (time loop counters, output counters, the scenario after --set) is one JSON
/// text in the dataset /record, written last.
///
///   /record           string   JSON: format, version, ranks, scenario, loop, outputs, ...
///   /<name>           [Nz, Ny, Nx]  each saved Vec, natural ordering (fiber_Vm, fiber_m,
///                                   fiber_h, fiber_n, phi_e)
///
/// A checkpoint is written to checkpoint.h5.tmp and renamed onto checkpoint.h5 once complete
/// (and synced), so the previous checkpoint stays intact until the new one replaces it, and a
/// kill at any moment leaves a complete checkpoint or the previous one.

#include <mpi.h>
#include <petscvec.h>

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace muscle_emg {

struct Checkpoint {
  /// The file name inside a run's output directory.
  static constexpr const char* file_name = "checkpoint.h5";

  /// True when DIR holds a complete checkpoint. Not collective.
  static bool exists(const std::string& directory);

  /// Collective. Writes `vecs` (name, Vec) and `record` into DIR/checkpoint.h5 atomically.
  static void write(const std::string& directory, const nlohmann::json& record,
                    const std::vector<std::pair<std::string, Vec>>& vecs, MPI_Comm comm);

  /// Collective. The record of DIR/checkpoint.h5 (the same on every rank). Throws InputError
  /// naming the file when it is missing, incomplete or not a checkpoint.
  static nlohmann::json read_record(const std::string& directory, MPI_Comm comm);

  /// Collective. Loads the saved Vecs into `vecs` (each with the DM layout it was saved from,
  /// any rank count).
  static void read_vecs(const std::string& directory, const std::vector<std::pair<std::string, Vec>>& vecs,
                        MPI_Comm comm);
};

}  // namespace muscle_emg
