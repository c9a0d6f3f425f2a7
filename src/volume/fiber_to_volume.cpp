#include "muscle_emg/volume/fiber_to_volume.hpp"

#include <petscdmda.h>

#include "muscle_emg/volume/trilinear_hexahedron.hpp"

namespace muscle_emg {

FiberToVolume::FiberToVolume(const MuscleMesh& mesh) : mesh_(mesh) {
  MUSCLE_EMG_PETSC(DMCreateLocalVector(mesh.volume_dm(), local_.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.volume_dm(), inverse_weight_.out()));
  accumulate(nullptr, inverse_weight_);
  VecWriteView w(inverse_weight_);
  for (PetscInt n = 0; n < w.size(); ++n) w[n] = w[n] > 0.0 ? 1.0 / w[n] : 0.0;
}

void FiberToVolume::accumulate_into(const PetscScalar* values, Vec local) const {
  DM dm = mesh_.volume_dm();
  MUSCLE_EMG_PETSC(VecSet(local, 0.0));
  PetscScalar*** v = nullptr;
  MUSCLE_EMG_PETSC(DMDAVecGetArray(dm, local, &v));
  const GridBox& b = mesh_.fiber_box();
  PetscInt n = 0;
  for (PetscInt k = b.zs; k < b.zs + b.nz; ++k)
    for (PetscInt j = b.ys; j < b.ys + b.ny; ++j)
      for (PetscInt i = b.xs; i < b.xs + b.nx; ++i, ++n) {
        PetscInt e[3];
        Point3 r;
        mesh_.locate_fiber_node(i, j, k, e, r.data());
        const auto w = trilinear::shape(r);
        const double value = values ? values[n] : 1.0;
        for (int a = 0; a < 8; ++a) {
          if (w[a] == 0.0) continue;  // nodes off the element's ghost range stay untouched
          v[e[2] + ((a >> 2) & 1)][e[1] + ((a >> 1) & 1)][e[0] + (a & 1)] += w[a] * value;
        }
      }
  MUSCLE_EMG_PETSC(DMDAVecRestoreArray(dm, local, &v));
}

void FiberToVolume::accumulate(const PetscScalar* values, Vec target) const {
  DM dm = mesh_.volume_dm();
  accumulate_into(values, local_);
  MUSCLE_EMG_PETSC(VecSet(target, 0.0));
  MUSCLE_EMG_PETSC(DMLocalToGlobalBegin(dm, local_, ADD_VALUES, target));
  MUSCLE_EMG_PETSC(DMLocalToGlobalEnd(dm, local_, ADD_VALUES, target));
}

void FiberToVolume::accumulate_local(Vec fiber_values, Vec local) const {
  VecReadView f(fiber_values);
  accumulate_into(f.data(), local);
}

void FiberToVolume::map(Vec fiber_values, Vec volume_values) const {
  {
    VecReadView f(fiber_values);
    accumulate(f.data(), volume_values);
  }
  MUSCLE_EMG_PETSC(VecPointwiseMult(volume_values, volume_values, inverse_weight_));
}

}  // namespace muscle_emg
