#include "muscle_emg/volume/lead_fields.hpp"

#include <mpi.h>
#include <petscdmda.h>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

LeadFields::LeadFields(const MuscleMesh& mesh, const Electrodes& electrodes,
                       ExtracellularPotential& potential, const FiberToVolume& map, double rtol)
    : map_(map), comm_(mesh.comm()) {
  DM dm = mesh.volume_dm();
  const double start = MPI_Wtime();
  PureNeumannSolver& solver = potential.solver();
  PetscVec e, g, scaled;  // g: zero for the first electrode
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, e.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, scaled.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, g.out()));
  MUSCLE_EMG_PETSC(VecSet(g, 0.0));
  PetscVec local;
  MUSCLE_EMG_PETSC(DMCreateLocalVector(dm, local.out()));
  const GridBox& t = map.touched();
  touched_ = static_cast<std::size_t>(t.count());
  weights_.reserve(electrodes.size() * touched_);
  values_.resize(touched_);
  for (std::size_t n = 0; n < electrodes.size(); ++n) {
    // r = e - m (1.e)/(1.m): the electrode made compatible with the zero-mean reference.
    electrodes.interpolation_vector(n, e);
    PetscScalar weight = 0.0;
    MUSCLE_EMG_PETSC(VecSum(e, &weight));
    MUSCLE_EMG_PETSC(VecAXPY(e, -weight / solver.volume(), solver.mass()));
    // g starts from the previous electrode's (a neighbour on a grid): away from both electrodes
    // the two lead fields are alike, which saves iterations.
    setup_iterations_ += solver.solve(e, g, rtol);
    PetscVec l;
    MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, l.out()));
    MUSCLE_EMG_PETSC(MatMult(potential.intracellular_matrix(), g, l));
    MUSCLE_EMG_PETSC(VecScale(l, -1.0));
    // The sampling weights: W^-1 l with the ghost values.
    MUSCLE_EMG_PETSC(VecPointwiseMult(scaled, l, map.inverse_weight()));
    MUSCLE_EMG_PETSC(DMGlobalToLocalBegin(dm, scaled, INSERT_VALUES, local));
    MUSCLE_EMG_PETSC(DMGlobalToLocalEnd(dm, scaled, INSERT_VALUES, local));
    const PetscScalar*** w = nullptr;
    MUSCLE_EMG_PETSC(DMDAVecGetArrayRead(dm, local, &w));
    for (PetscInt k = t.zs; k < t.zs + t.nz; ++k)
      for (PetscInt j = t.ys; j < t.ys + t.ny; ++j)
        for (PetscInt i = t.xs; i < t.xs + t.nx; ++i) weights_.push_back(w[k][j][i]);
    MUSCLE_EMG_PETSC(DMDAVecRestoreArrayRead(dm, local, &w));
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

void LeadFields::sample_partial(Vec fiber_vm, double* partial) const {
  {
    VecReadView vm(fiber_vm);
    map_.accumulate_touched(vm.data(), values_.data());
  }
  const double* x = values_.data();
  const std::size_t n = touched_;
  for (std::size_t e = 0; e < leads_.size(); ++e) {
    const double* w = weights_.data() + e * n;
    double sum = 0.0;
    for (std::size_t a = 0; a < n; ++a) sum += w[a] * x[a];
    partial[e] = sum;
  }
}

std::vector<double> LeadFields::sample(Vec fiber_vm) const {
  std::vector<double> values(leads_.size(), 0.0);
  sample_partial(fiber_vm, values.data());
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM, comm_);
  return values;
}

}  // namespace muscle_emg
