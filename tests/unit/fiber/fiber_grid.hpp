#pragma once
// Test helper: a fiber DMDA of fx x fy fibers with nz nodes each, node positions from a function
// position(i, j, k) -> {x, y, z} [cm]; pz ranks along the fibers (PETSC_DECIDE across).
#include <petscdmda.h>

#include <array>
#include <functional>

#include "muscle_emg/util/petsc.hpp"

namespace muscle_emg::test {

using Position = std::function<std::array<double, 3>(PetscInt i, PetscInt j, PetscInt k)>;

inline PetscDm fiber_grid(MPI_Comm comm, PetscInt fx, PetscInt fy, PetscInt nz, int pz,
                          const Position& position) {
  PetscDm dm;
  MUSCLE_EMG_PETSC(DMDACreate3d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_STAR,
                                fx, fy, nz, PETSC_DECIDE, PETSC_DECIDE, pz, 1, 1, nullptr, nullptr, nullptr,
                                dm.out()));
  MUSCLE_EMG_PETSC(DMSetUp(dm));
  MUSCLE_EMG_PETSC(DMDASetUniformCoordinates(dm, 0, 1, 0, 1, 0, 1));
  Vec c = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(dm, &c));
  PetscInt xs, ys, zs, nx, ny, nzl;
  MUSCLE_EMG_PETSC(DMDAGetCorners(dm, &xs, &ys, &zs, &nx, &ny, &nzl));
  {
    VecWriteView v(c);
    PetscInt n = 0;
    for (PetscInt k = zs; k < zs + nzl; ++k)
      for (PetscInt j = ys; j < ys + ny; ++j)
        for (PetscInt i = xs; i < xs + nx; ++i, ++n) {
          const auto p = position(i, j, k);
          for (int d = 0; d < 3; ++d) v[3 * n + d] = p[d];
        }
  }
  MUSCLE_EMG_PETSC(DMSetCoordinates(dm, c));  // refreshes the local (ghosted) coordinates
  return dm;
}

// Straight fibers along z, spacing h, 0.1 cm apart across.
inline PetscDm straight_fibers(MPI_Comm comm, PetscInt fx, PetscInt fy, PetscInt nz, double h,
                               int pz = PETSC_DECIDE) {
  return fiber_grid(comm, fx, fy, nz, pz, [h](PetscInt i, PetscInt j, PetscInt k) {
    return std::array<double, 3>{0.1 * static_cast<double>(i), 0.1 * static_cast<double>(j),
                                 h * static_cast<double>(k)};
  });
}

}  // namespace muscle_emg::test
