#pragma once
/// @file
/// What a run tells its user: `run.log` (and stdout) line by line, and `summary.json` at the
/// end (scenario echo, ranks, decomposition, DOF counts, phase times, solver iterations, peak
/// memory per rank). Only rank 0 writes; per-rank figures are reduced, never gathered in bulk.

#include <mpi.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "muscle_emg/util/phase_timer.hpp"

namespace muscle_emg {

class RunLog {
 public:
  explicit RunLog(MPI_Comm comm);
  /// Starts writing DIR/run.log too (rank 0), appending to it with `append` (a restarted run).
  /// Lines logged before are copied into it.
  void open(const std::string& path, bool append = false);
  /// Rank 0 prints `line` to stdout and the log; other ranks do nothing. Not collective.
  void info(const std::string& line);

 private:
  MPI_Comm comm_;
  int rank_ = 0;
  std::string early_;
  std::ofstream file_;
};

/// Peak resident memory of this process so far [bytes].
double peak_memory_bytes();

/// Collective. {"min","mean","max"} of a per-rank value over `comm`.
nlohmann::json reduce_stats(double value, MPI_Comm comm);

/// Collective. The phase breakdown: per phase the max, mean and min over ranks [s].
nlohmann::json phase_summary(const PhaseTimer& timer, MPI_Comm comm);

/// Rank 0 writes `summary` to `path` (atomically: a temporary file, then rename).
void write_json(const std::string& path, const nlohmann::json& summary, MPI_Comm comm);

}  // namespace muscle_emg
