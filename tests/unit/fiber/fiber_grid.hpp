#pragma once
// Test helper: a fiber DMDA of fx x fy fibers with nz nodes each, node positions from a function
// position(i, j, k) -> {x, y, z} [cm]; pz ranks along the fibers (PETSC_DECIDE across).
#include <petscdmda.h>

#include <array>
#include <functional>

#include "muscle_emg/mesh/muscle_mesh.hpp"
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
  set_dmda_coordinates(dm, position);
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
