#pragma once
/// @file
/// The 3D EMG phase of a run: fiber directions (potential flow), the phi_e operator, the
/// fiber-to-volume Vm map, the electrodes with their lead fields, and emg.h5.
///
/// Two schedules on the splitting steps n (step dt), both run by the time loop:
///   - electrode samples every `electrodes.interval`, a whole number of steps (sample_due(n):
///     n % stride == 0), from the lead fields (LeadFields): a dot product per electrode, no
///     solve and no communication; the per-rank shares are buffered and summed over ranks in
///     one MPI_Allreduce, and written to emg.h5 in one collective write per dataset, every
///     `block` samples and at flush() / close();
///   - full phi_e solves every `volume.dt` (the loop's LoopState::next_solve; 0: none), for
///     the pictures of volume.h5: solve_phi_e().
/// Without electrodes there is no emg.h5; with neither electrodes nor full solves a run needs
/// no EmgPhase at all (needed()).
///
/// Time-varying state (what a checkpoint saves; docs/volume.md): phi_e (potential.phi_e(), the
/// next full solve's initial guess) and emg.h5's rows. flush() first, so that no sample is
/// left in the buffer; samples() counts the rows written. The sample schedule is a function of
/// the step number. The lead fields, operators and electrode sites are start-up state,
/// recomputed by a restart.

#include <petscvec.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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
  /// `dt`: the splitting step [ms]. Creates `dir`/emg.h5 when there are electrodes; with
  /// `resume_samples` >= 0 continues the emg.h5 of an earlier run from that many samples.
  EmgPhase(const MuscleMesh& mesh, const VolumeParameters& volume,
           const ElectrodeParameters& electrode_parameters, const std::string& dir, double dt,
           long resume_samples = -1);

  /// Whether a run needs the 3D part: electrodes to sample, or full solves for volume.h5.
  static bool needed(const VolumeParameters& volume, const ElectrodeParameters& electrodes);

  /// Full solves every volume.dt (false with volume.dt 0).
  bool full_solves() const { return full_solves_; }
  bool has_electrodes() const { return leads_ != nullptr; }
  /// Whether splitting step n records the electrodes.
  bool sample_due(long n) const { return leads_ && n % sample_stride_ == 0; }

  /// Collective. Projects the fibers' Vm [mV] onto the 3D mesh (volume_vm) and solves for
  /// phi_e from the previous one.
  void solve_phi_e(Vec fiber_vm);
  /// Not collective until a block is full (then collective: call on every rank at the same
  /// steps). Records the electrodes at `time` [ms] from the fibers' Vm [mV].
  void sample(Vec fiber_vm, double time);

  /// Not collective; before the first sample. Records each motor unit's own signal
  /// (electrodes.per_unit): `bucket` per local fiber column (LeadFields::enable_per_unit), `units`
  /// motor units (bucket `units`: fibers without one), Vm relative to `rest` [mV].
  void enable_per_unit(std::vector<int> bucket, int units, double rest);

  /// One line for run.log: potential flow, electrodes and their sampling, lead-field cost, full solves.
  std::string describe() const;
  /// Collective. Writes the buffered samples and flushes emg.h5 (if any).
  void flush();
  /// Collective. flush(), then closes emg.h5 (if any).
  void close();
  /// Samples taken so far (written or buffered).
  long samples() const { return samples_; }
  /// Samples in emg.h5 (after flush(): all of them; 0 without electrodes), for a checkpoint.
  long written_samples() const { return file_ ? static_cast<long>(file_->samples()) : 0; }
  /// The EMG figures of summary.json: electrodes, sampling rate, the whole 3D set-up (potential
  /// flow, assembly, electrode sites, lead fields, emg.h5), the lead-field set-up cost per
  /// electrode, the full solves' cost (Vm projection + GMRES), the cost per sample (max over
  /// ranks, each figure on its own). Collective.
  nlohmann::json summary() const;

 private:
  double start_;  // [s] MPI_Wtime at construction, before the members below are built

 public:
  PotentialFlow flow;
  ExtracellularPotential potential;
  FiberToVolume to_volume;
  Electrodes electrodes;
  PetscVec volume_vm;  ///< the fibers' Vm projected onto the 3D nodes [mV] (of the latest full solve)

 private:
  void write_buffer();  // collective: sums the buffered shares over ranks, appends them to emg.h5

  static constexpr std::size_t block = 256;  // samples per reduction and write
  MPI_Comm comm_;
  std::unique_ptr<LeadFields> leads_;
  std::unique_ptr<EmgFile> file_;
  bool full_solves_ = false;
  long sample_stride_ = 1;  // splitting steps per electrode sample
  double interval_ = 0.0;   // [ms]
  double volume_dt_ = 0.0;  // [ms]
  long samples_ = 0;
  std::vector<double> times_, partial_;  // buffered samples: times [T], this rank's shares [T x E]
  std::vector<double> unit_partial_;     // per unit: this rank's shares [T x (U + 1) x E]
  double rest_ = 0.0;                    // [mV] the per-unit signals' reference
  double sample_seconds_ = 0.0, write_seconds_ = 0.0, setup_seconds_ = 0.0, solve_seconds_ = 0.0;
};

}  // namespace muscle_emg
