#pragma once
/// @file
/// The 3D EMG phase of a run: fiber directions (potential flow), the phi_e operator, the
/// fiber-to-volume Vm map, the electrodes and emg.h5.

#include <petscvec.h>

#include <string>

#include "muscle_emg/io/emg_file.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/util/petsc.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"
#include "muscle_emg/volume/fiber_to_volume.hpp"
#include "muscle_emg/volume/potential_flow.hpp"

namespace muscle_emg {

/// Built once per run. Collective over the mesh's communicator.
class EmgPhase {
 public:
  /// `resume_samples` >= 0: continue DIR/emg.h5 of an earlier run from that many samples.
  EmgPhase(const MuscleMesh& mesh, const VolumeParameters& volume,
           const ElectrodeParameters& electrode_parameters, const std::string& dir, long resume_samples = -1);

  /// Collective. Projects the fibers' Vm [mV] onto the 3D mesh, solves for phi_e from the
  /// previous one and records the electrodes at `time` [ms].
  void solve_phi_e(Vec fiber_vm, double time);

  PotentialFlow flow;
  ExtracellularPotential potential;
  FiberToVolume to_volume;
  Electrodes electrodes;
  EmgFile emg;
  PetscVec volume_vm;  ///< the fibers' Vm projected onto the 3D nodes [mV]
};

}  // namespace muscle_emg
