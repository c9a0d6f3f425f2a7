#pragma once
/// @file
/// force.h5 beside the EMG: the active stress of every fiber node, from the cell model's stress
/// output (the kernel's `outputs`, e.g. razumova/stress of shorten_2007_slow_twitch), averaged
/// per fiber and summed per motor unit and over the muscle (ForceFile, docs/output.md). A model
/// without a stress output writes no force.h5.
///
/// Collective: every rank constructs it and calls sample() at the same times.

#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

#include "muscle_emg/io/force_file.hpp"

namespace muscle_emg {

class CellModel;
class MotorUnitPool;
class MuscleMesh;
class OperatorSplitting;

class ForcePhase {
 public:
  /// The index of the model's stress output (the first output whose variable name contains
  /// "stress"), or -1 when it has none.
  static int stress_output(const CellModel& cell);

  /// Creates DIR/force.h5 (or continues it from `resume_samples` samples, a checkpoint's).
  ForcePhase(const MuscleMesh& mesh, const MotorUnitPool* pool, const OperatorSplitting& fibers,
             const std::string& directory, MPI_Comm comm, long resume_samples = -1);

  /// Records the stress of every local fiber node at the fibers' time.
  void sample(const OperatorSplitting& fibers);
  long written_samples() const { return file_.written_samples(); }
  void flush();
  void close();
  std::string source() const { return source_; }

 private:
  template <typename Write>
  void guarded(Write write);  // a non-finite stress: the message gets the blow-up hint
  int output_ = -1;
  std::string source_;
  std::string hint_;
  ForceFile file_;
  std::vector<std::vector<double>> buffers_;  // one per kernel output, a value per local node
};

}  // namespace muscle_emg
