#pragma once
/// @file
/// What a job will cost, before it starts (`--dry-run [--ranks N]`): the decomposition, the
/// DOF counts, the load per rank, the memory per rank from what the solvers allocate per owned
/// node, the steps, the output size per step and in total, and the run time from per-node
/// costs measured by bench/scaling (a calibration file naming its machine).

#include <iosfwd>
#include <string>
#include <vector>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/scenario/scenario.hpp"

namespace muscle_emg {

/// What a rank holds before any mesh or solver: the libraries (MPI, PETSc, HDF5) and their
/// buffers, measured as the peak of a 4 x 4 fiber run (51 MiB).
inline constexpr double process_baseline_bytes = 51.0 * 1024 * 1024;

/// What the itemized parts below leave out (motor units, probes, the EMG's samples and weights,
/// allocator slack): the demo's measured peak minus the itemized estimate, 2.4 MiB at 1 ms on
/// 1 rank (tests/system/estimate/test_memory_growth.sh), rounded up.
inline constexpr double unitemized_bytes = 3.0 * 1024 * 1024;

/// What HDF5 holds per output step written (fibers.h5, volume.h5) while the file is open,
/// measured (job_estimate.cpp): the peak memory grows with the run's output steps.
inline constexpr double output_step_bytes = 10.0 * 1024;

/// Not collective. output_step_bytes times the output steps `scenario` writes.
double output_steps_bytes(const Scenario& scenario);

/// Bytes per owned node, part by part, as each solver allocates them.
struct MemoryPerNode {
  struct Part {
    std::string what;
    double bytes;
  };
  std::vector<Part> fiber;   ///< per owned fiber node
  std::vector<Part> volume;  ///< per owned 3D node
  double fiber_bytes() const;
  double volume_bytes() const;
};

/// Not collective. The allocations of `scenario`'s solvers per owned node, split as `d`.
MemoryPerNode memory_per_node(const Scenario& scenario, const MeshParameters& mesh, const Decomposition& d);

/// Not collective. The estimated peak resident memory of the most loaded rank [bytes].
double estimated_peak_bytes(const Scenario& scenario, const MeshParameters& mesh, const Decomposition& d);

/// The calibration file (bench/scaling/calibration.json of the source tree, or
/// $MUSCLE_EMG_CALIBRATION).
std::string calibration_path();

/// Prints the job estimate of `scenario` decomposed as `decomposition` to `out`. Not
/// collective; creates no PETSc objects (call it on one rank).
void report_job_estimate(std::ostream& out, const Scenario& scenario, const MeshParameters& mesh,
                         const Decomposition& decomposition);

}  // namespace muscle_emg
