#pragma once
/// @file
/// Probes: states (Vm by default) at chosen fiber nodes recorded at every splitting step, streamed as time
/// series into DIR/probes.h5: samples are buffered and appended at every flush() (the run flushes with its
/// other outputs and at every checkpoint), so a run that stops keeps what was flushed. Rank 0 writes the file
/// (serial HDF5: the probes' values are reduced to it, a few numbers per step):
///   /time            [steps]      times [ms]
///   /probes/nodes    [P, 3] int64 fiber node (i, j, k) of each probe
///   /probes/position [P, 3]       node position [cm]
///   /probes/<p>/Vm   [steps]      Vm [mV] of probe p (0, 1, ... in the order of fiber.probes)
///   /probes/<p>/<s>  [steps]      each further state s of `fiber.probes[p].states`, by its
///                                 CellModel::field_name (e.g. m, h, n), in the model's units
/// Scenario keys `fiber.probes[].i`, `.j`, `.position` (fraction of the fiber's nodes), `.states`.

#include <mpi.h>
#include <petscdm.h>

#include <array>
#include <string>
#include <vector>

#include "muscle_emg/cell/cell_model.hpp"

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

struct ProbeParameters {
  struct Probe {
    long i = 0, j = 0;        ///< fiber
    double position = 0.5;    ///< fraction of the fiber's nodes
    std::vector<int> states;  ///< indices into the cell model's states (Vm by default)
  };
  std::vector<Probe> probes;

  static void declare(ParameterRegistry& registry);
  /// Throws the located InputError for fibers outside the `fibers_x` x `fibers_y` grid and for
  /// names that are not states of `cell`.
  static ProbeParameters from(const ScenarioView& scenario, long fibers_x, long fibers_y,
                              const CellModel& cell);
};

class FiberProbes {
 public:
  /// Collective on `comm`. `fiber_dm`: the fiber grid (must outlive this object). Creates
  /// DIR/probes.h5 (when there are probes); with `resume_samples` >= 0, continues the file of
  /// an earlier run instead, keeping its first `resume_samples` samples.
  FiberProbes(const ProbeParameters& parameters, const CellModel& cell, DM fiber_dm,
              const std::string& directory, MPI_Comm comm, long resume_samples = -1);
  ~FiberProbes();
  FiberProbes(const FiberProbes&) = delete;
  FiberProbes& operator=(const FiberProbes&) = delete;

  bool empty() const { return nodes_.empty(); }
  /// Not collective. Records the probed states at time t [ms]; `states[s]`: state s as a global
  /// Vec of the fiber DM (OperatorSplitting::state).
  void record(double t, const std::vector<Vec>& states);
  /// Collective. Appends the samples recorded since the last flush to probes.h5 and flushes it.
  void flush();
  /// Samples in probes.h5 after the last flush.
  long flushed_samples() const { return flushed_; }

 private:
  DM dm_;
  MPI_Comm comm_;
  int rank_ = 0;
  long file_ = -1;                          // rank 0: the HDF5 file (hid_t)
  std::vector<std::array<long, 3>> nodes_;  // (i, j, k) per probe
  // The recorded series: (probe, state index, dataset path), in the order of values_.
  struct Series {
    std::size_t probe;
    int state;
    std::string path;
  };
  std::vector<Series> series_;
  std::vector<long> local_;                  // local node index, or -1 when not owned
  std::vector<double> times_;                // samples since the last flush
  std::vector<std::vector<double>> values_;  // per series (owner only), since the last flush
  long flushed_ = 0;
};

}  // namespace muscle_emg
