#pragma once
/// @file
/// Probes: Vm at chosen fiber nodes recorded at every splitting step, written as time series
/// into DIR/probes.h5 (collectively; each probe's owner writes its own series):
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
  /// Not collective. `fiber_dm`: the fiber grid (must outlive this object).
  FiberProbes(const ProbeParameters& parameters, DM fiber_dm);
  bool empty() const { return nodes_.empty(); }
  /// Not collective. Records Vm (a global Vec of the fiber DM) at time t [ms].
  void record(double t, Vec vm);
  /// Collective on `comm`. Writes DIR/probes.h5 with everything recorded so far.
  void write(const std::string& directory, MPI_Comm comm) const;

 private:
  DM dm_;
  std::vector<std::array<long, 3>> nodes_;  // (i, j, k) per probe
  std::vector<long> local_;                 // local node index, or -1 when not owned
  std::vector<double> times_;
  std::vector<std::vector<double>> values_;  // per probe (owner only)
};

}  // namespace muscle_emg
