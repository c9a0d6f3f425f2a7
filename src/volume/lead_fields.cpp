#include "muscle_emg/volume/lead_fields.hpp"

#include <mpi.h>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

LeadFields::LeadFields(const MuscleMesh& mesh, const Electrodes& electrodes,
                       ExtracellularPotential& potential, const FiberToVolume& map, double rtol)
    : map_(map) {
  DM dm = mesh.volume_dm();
  const double start = MPI_Wtime();
  PureNeumannSolver& solver = potential.solver();
  PetscVec e, g;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, e.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, g.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, volume_vm_.out()));
  for (std::size_t n = 0; n < electrodes.size(); ++n) {
    // r = e - m (1.e)/(1.m): the electrode made compatible with the zero-mean reference.
    electrodes.interpolation_vector(n, e);
    PetscScalar weight = 0.0;
    MUSCLE_EMG_PETSC(VecSum(e, &weight));
    MUSCLE_EMG_PETSC(VecAXPY(e, -weight / solver.volume(), solver.mass()));
    MUSCLE_EMG_PETSC(VecSet(g, 0.0));
    setup_iterations_ += solver.solve(e, g, rtol);
    PetscVec l;
    MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, l.out()));
    MUSCLE_EMG_PETSC(MatMult(potential.intracellular_matrix(), g, l));
    MUSCLE_EMG_PETSC(VecScale(l, -1.0));
    raw_.push_back(l.get());
    leads_.push_back(std::move(l));
  }
  setup_seconds_ = MPI_Wtime() - start;
}

std::vector<double> LeadFields::sample_volume(Vec volume_vm) const {
  std::vector<double> values(leads_.size(), 0.0);
  if (values.empty()) return values;
  std::vector<PetscScalar> dots(leads_.size());
  MUSCLE_EMG_PETSC(VecMDot(volume_vm, static_cast<PetscInt>(raw_.size()), raw_.data(), dots.data()));
  for (std::size_t n = 0; n < values.size(); ++n) values[n] = PetscRealPart(dots[n]);
  return values;
}

std::vector<double> LeadFields::sample(Vec fiber_vm) const {
  map_.map(fiber_vm, volume_vm_);
  return sample_volume(volume_vm_);
}

}  // namespace muscle_emg
