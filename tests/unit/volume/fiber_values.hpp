#pragma once
// Test helper: sets a global Vec of a MuscleMesh's fiber grid to f(i, j, k, z) on every owned
// fiber node (z its position along the fibers [cm]).
#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/util/petsc.hpp"

namespace muscle_emg::test {

template <typename F>
void fill_fibers(const MuscleMesh& mesh, Vec v, F&& f) {
  Vec coordinates = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(mesh.fiber_dm(), &coordinates));
  VecReadView c(coordinates);
  VecWriteView w(v);
  const GridBox& b = mesh.fiber_box();
  PetscInt n = 0;
  for (PetscInt k = b.zs; k < b.zs + b.nz; ++k)
    for (PetscInt j = b.ys; j < b.ys + b.ny; ++j)
      for (PetscInt i = b.xs; i < b.xs + b.nx; ++i, ++n) w[n] = f(i, j, k, c[3 * n + 2]);
}

}  // namespace muscle_emg::test
