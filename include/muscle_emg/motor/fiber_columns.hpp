#pragma once
/// @file
/// The fibers a rank owns, seen across the muscle: the columns (i, j) of its owned box of the
/// fiber grid. Everything the motor layer computes per fiber is computed for these columns
/// only; no rank holds a per-fiber array of the whole muscle.

#include <array>

#include "muscle_emg/mesh/muscle_mesh.hpp"

namespace muscle_emg {

struct FiberColumns {
  PetscInt fibers_x = 0, fibers_y = 0;  ///< Fx, Fy: fibers across the muscle
  PetscInt fiber_nodes = 0;             ///< Nz: nodes per fiber
  GridBox box;                          ///< owned fiber nodes (global indices)
  double element_length = 0.01;         ///< h: node spacing along z [cm] (of() sets the mesh's)

  /// The columns of `mesh`'s owned fiber box (not collective).
  static FiberColumns of(const MuscleMesh& mesh);

  PetscInt fibers() const { return fibers_x * fibers_y; }
  PetscInt local_count() const { return box.count() > 0 ? box.nx * box.ny : 0; }
  /// Local column number of owned fiber (i, j), i fastest (the order of one z-slice).
  PetscInt local_index(PetscInt i, PetscInt j) const { return (i - box.xs) + box.nx * (j - box.ys); }
  /// Natural (global) fiber number i + Fx j, the order of every per-fiber dataset.
  PetscInt natural_index(PetscInt i, PetscInt j) const { return i + fibers_x * j; }
  /// True when this rank owns node k = 0 of its fibers: exactly one rank per fiber does, so
  /// sums over these ranks count every fiber once.
  bool owns_first_slice() const { return box.count() > 0 && box.zs == 0; }
  bool owns_node(PetscInt k) const { return k >= box.zs && k < box.zs + box.nz; }
  /// Logical cross-section coordinates (X, Y) in [-1, 1]^2 of fiber (i, j) (0 across an axis
  /// with one fiber).
  std::array<double, 2> logical_position(PetscInt i, PetscInt j) const {
    auto logical = [](PetscInt a, PetscInt n) {
      return n == 1 ? 0.0 : -1.0 + 2.0 * static_cast<double>(a) / static_cast<double>(n - 1);
    };
    return {logical(i, fibers_x), logical(j, fibers_y)};
  }
};

inline FiberColumns FiberColumns::of(const MuscleMesh& mesh) {
  const MeshSizes& s = mesh.sizes();
  return {static_cast<PetscInt>(s.fibers_x), static_cast<PetscInt>(s.fibers_y),
          static_cast<PetscInt>(s.fiber_nodes), mesh.fiber_box(),
          mesh.parameters().geometry.length / static_cast<double>(s.fiber_nodes - 1)};
}

}  // namespace muscle_emg
