#pragma once
/// @file
/// The 3D EMG phase of a run: fiber directions (potential flow), the phi_e operator, the
/// fiber-to-volume Vm map, the electrodes with their lead fields, and emg.h5.
///
/// Two schedules on the splitting steps n (step dt):
///   - electrode samples every `electrodes.interval` (a whole number of steps: n % stride
///     == 0), from the lead fields (LeadFields): a dot product per electrode, no solve;
///   - full phi_e solves every `volume.dt` (each on the nearest step; 0: none), for the
///     pictures of volume.h5.
/// Without electrodes there is no emg.h5; with neither electrodes nor full solves a run
/// needs no EmgPhase at all (needed()).
///
/// Time-varying state (what a checkpoint must keep to resume bit-for-bit, see docs/volume.md):
/// phi_e (potential.phi_e(), the next solve's initial guess) and the rows of emg.h5 written so
/// far. The schedules are functions of the step number (resume_at(n) recomputes them); the
/// lead fields, operators and electrode sites are start-up state, recomputed on a restart.

#include <petscvec.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "muscle_emg/io/emg_file.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/util/petsc.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"
#include "muscle_emg/volume/fiber_to_volume.hpp"
#include "muscle_emg/volume/lead_fields.hpp"
#include "muscle_emg/volume/potential_flow.hpp"

namespace muscle_emg {

/// Built once per run. Collective over the mesh's communicator.
class EmgPhase {
 public:
  /// `dt`: the splitting step [ms]. Creates `dir`/emg.h5 when there are electrodes.
  EmgPhase(const MuscleMesh& mesh, const VolumeParameters& volume,
           const ElectrodeParameters& electrode_parameters, const std::string& dir, double dt);

  /// Whether a run needs the 3D part: electrodes to sample, or full solves for volume.h5.
  static bool needed(const VolumeParameters& volume, const ElectrodeParameters& electrodes);

  /// Whether step n has work: an electrode sample or a full solve.
  bool due(long n) const { return sample_due(n) || solve_due(n); }
  bool sample_due(long n) const { return leads_ && n % sample_stride_ == 0; }
  bool solve_due(long n) const { return solve_ratio_ > 0.0 && n >= solve_step(next_solve_); }

  /// Collective. The work of step n at `time` [ms] with the fibers' Vm [mV]: samples the
  /// electrodes and/or solves phi_e as due. Returns true when phi_e was solved.
  bool advance(long n, Vec fiber_vm, double time);
  /// Recomputes the schedule counters for a run resumed after step n (done before step n + 1).
  void resume_at(long n);

  /// One line for run.log: potential flow, electrodes and their sampling, lead-field cost, full solves.
  std::string describe() const;
  /// Full solves every volume.dt (false with volume.dt 0).
  bool full_solves() const { return solve_ratio_ > 0.0; }
  bool has_electrodes() const { return leads_ != nullptr; }
  /// Collective. Flushes emg.h5 (if any).
  void flush();
  /// Collective. Closes emg.h5 (if any).
  void close();
  /// The EMG figures of summary.json: electrodes, sampling, lead-field set-up cost per
  /// electrode, cost per sample (max over ranks: collective).
  nlohmann::json summary() const;

  PotentialFlow flow;
  ExtracellularPotential potential;
  FiberToVolume to_volume;
  Electrodes electrodes;
  PetscVec volume_vm;  ///< the fibers' Vm projected onto the 3D nodes [mV] (of the latest full solve)

 private:
  long solve_step(long k) const { return std::llround(static_cast<double>(k) * solve_ratio_); }

  MPI_Comm comm_;
  std::unique_ptr<LeadFields> leads_;
  std::unique_ptr<EmgFile> file_;
  long sample_stride_ = 1;  // splitting steps per electrode sample
  double solve_ratio_ = 0;  // volume.dt / dt (0: no full solves)
  long next_solve_ = 0;     // index k of the next full solve, at step solve_step(k)
  double interval_ = 0.0;   // [ms]
  long samples_ = 0;
  double sample_seconds_ = 0.0;
};

}  // namespace muscle_emg
