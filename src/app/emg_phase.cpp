#include "muscle_emg/app/emg_phase.hpp"

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

EmgPhase::EmgPhase(const MuscleMesh& mesh, const VolumeParameters& volume,
                   const ElectrodeParameters& electrode_parameters, const std::string& dir,
                   long resume_samples)
    : flow(mesh),
      potential(mesh, volume, flow.directions()),
      to_volume(mesh),
      electrodes(mesh, electrode_parameters),
      emg(dir + "/emg.h5", electrodes, mesh.comm(), resume_samples) {
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.volume_dm(), volume_vm.out()));
}

void EmgPhase::solve_phi_e(Vec fiber_vm, double time) {
  to_volume.map(fiber_vm, volume_vm);
  potential.solve(volume_vm);
  emg.record(time, electrodes.sample(potential.phi_e()));
}

}  // namespace muscle_emg
