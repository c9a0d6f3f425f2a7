#pragma once
/// @file
/// Probes: Vm at chosen fiber nodes recorded at every splitting step, streamed as time series
/// into DIR/probes.h5: samples are buffered and appended at every flush() (the run flushes with
/// its other outputs and at every checkpoint), so a run that stops keeps what was flushed. Rank 0
/// writes the file (serial HDF5: the probes' values are reduced to it, a few numbers per step):
///   /time            [steps]      times [ms]
///   /probes/nodes    [P, 3] int64 fiber node (i, j, k) of each probe
///   /probes/position [P, 3]       node position [cm]
///   /probes/<p>/Vm   [steps]      Vm [mV] of probe p (0, 1, ... in the order of fiber.probes)
/// Scenario keys `fiber.probes[].i`, `.j`, `.position` (fraction of the fiber's nodes).

#include <mpi.h>
#include <petscdm.h>

#include <array>
#include <string>
#include <vector>

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

struct ProbeParameters {
  struct Probe {
    long i = 0, j = 0;      ///< fiber
    double position = 0.5;  ///< fraction of the fiber's nodes
  };
  std::vector<Probe> probes;

  static void declare(ParameterRegistry& registry);
  /// Throws the located InputError for fibers outside the `fibers_x` x `fibers_y` grid.
  static ProbeParameters from(const ScenarioView& scenario, long fibers_x, long fibers_y);
};

class FiberProbes {
 public:
  /// Collective on `comm`. `fiber_dm`: the fiber grid (must outlive this object). Creates
  /// DIR/probes.h5 (when there are probes); with `resume_samples` >= 0, continues the file of
  /// an earlier run instead, keeping its first `resume_samples` samples.
  FiberProbes(const ProbeParameters& parameters, DM fiber_dm, const std::string& directory, MPI_Comm comm,
              long resume_samples = -1);
  ~FiberProbes();
  FiberProbes(const FiberProbes&) = delete;
  FiberProbes& operator=(const FiberProbes&) = delete;

  bool empty() const { return nodes_.empty(); }
  /// Not collective. Records Vm (a global Vec of the fiber DM) at time t [ms].
  void record(double t, Vec vm);
  /// Collective. Appends the samples recorded since the last flush to probes.h5 and flushes it.
  void flush();
  /// Samples in probes.h5 after the last flush.
  long flushed_samples() const { return flushed_; }

 private:
  DM dm_;
  MPI_Comm comm_;
  int rank_ = 0;
  long file_ = -1;                           // rank 0: the HDF5 file (hid_t)
  std::vector<std::array<long, 3>> nodes_;   // (i, j, k) per probe
  std::vector<long> local_;                  // local node index, or -1 when not owned
  std::vector<double> times_;                // samples since the last flush
  std::vector<std::vector<double>> values_;  // per probe (owner only), since the last flush
  long flushed_ = 0;
};

}  // namespace muscle_emg
