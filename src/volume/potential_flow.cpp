#include "muscle_emg/volume/potential_flow.hpp"

#include <cmath>

#include "muscle_emg/util/error.hpp"
#include "muscle_emg/volume/hexahedral_elements.hpp"

namespace muscle_emg {

PotentialFlow::PotentialFlow(const MuscleMesh& mesh) {
  DM dm = mesh.volume_dm();
  const HexElements elements(dm);
  const MeshSizes& m = mesh.sizes();
  const PetscInt L = m.layer_elements;
  auto muscle_node = [&](PetscInt i, PetscInt j) {
    return i >= L && i <= L + m.elements_x && j >= L && j <= L + m.elements_y;
  };

  PetscMat A;
  MUSCLE_EMG_PETSC(DMCreateMatrix(dm, A.out()));
  MUSCLE_EMG_PETSC(MatSetOption(A, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  const Tensor3 identity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  assemble_stiffness(
      elements,
      [&](PetscInt ex, PetscInt ey, PetscInt, Tensor3& t) {
        t = identity;
        return mesh.element_tissue(ex, ey) == 0;
      },
      A);

  // Nodes outside the muscle (no muscle element touches them) and the fiber-end faces get
  // identity rows: p = 0 outside, p = 0 / 1 on the end faces.
  const GridBox& b = mesh.volume_box();
  PetscVec rhs, values;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, rhs.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, values.out()));
  MUSCLE_EMG_PETSC(VecSet(rhs, 0.0));
  std::vector<MatStencil> outside, ends;
  {
    PetscScalar*** v = nullptr;
    MUSCLE_EMG_PETSC(DMDAVecGetArray(dm, values, &v));
    for (PetscInt k = b.zs; k < b.zs + b.nz; ++k)
      for (PetscInt j = b.ys; j < b.ys + b.ny; ++j)
        for (PetscInt i = b.xs; i < b.xs + b.nx; ++i) {
          const MatStencil s{k, j, i, 0};
          v[k][j][i] = (k == m.volume_z - 1) ? 1.0 : 0.0;
          if (!muscle_node(i, j)) {
            outside.push_back(s);
          } else if (k == 0 || k == m.volume_z - 1) {
            ends.push_back(s);
          }
        }
    MUSCLE_EMG_PETSC(DMDAVecRestoreArray(dm, values, &v));
  }
  for (const MatStencil& s : outside) {
    const PetscScalar one = 1.0;
    MUSCLE_EMG_PETSC(MatSetValuesStencil(A, 1, &s, 1, &s, &one, INSERT_VALUES));
  }
  MUSCLE_EMG_PETSC(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  MUSCLE_EMG_PETSC(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  MUSCLE_EMG_PETSC(
      MatZeroRowsColumnsStencil(A, static_cast<PetscInt>(ends.size()), ends.data(), 1.0, values, rhs));

  PetscKsp ksp;
  MUSCLE_EMG_PETSC(KSPCreate(mesh.comm(), ksp.out()));
  MUSCLE_EMG_PETSC(KSPSetOptionsPrefix(ksp, "flow_"));
  MUSCLE_EMG_PETSC(KSPSetOperators(ksp, A, A));
  MUSCLE_EMG_PETSC(KSPSetType(ksp, KSPCG));
  MUSCLE_EMG_PETSC(KSPSetTolerances(ksp, 1e-12, 1e-50, PETSC_DEFAULT, 2000));
  PC pc = nullptr;
  MUSCLE_EMG_PETSC(KSPGetPC(ksp, &pc));
  MUSCLE_EMG_PETSC(PCSetType(pc, PCGAMG));
  MUSCLE_EMG_PETSC(KSPSetFromOptions(ksp));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, potential_.out()));
  MUSCLE_EMG_PETSC(VecCopy(values, potential_));  // initial guess with the boundary values
  MUSCLE_EMG_PETSC(KSPSetInitialGuessNonzero(ksp, PETSC_TRUE));
  MUSCLE_EMG_PETSC(KSPSolve(ksp, rhs, potential_));
  KSPConvergedReason reason;
  MUSCLE_EMG_PETSC(KSPGetConvergedReason(ksp, &reason));
  PetscInt its = 0;
  MUSCLE_EMG_PETSC(KSPGetIterationNumber(ksp, &its));
  iterations_ = static_cast<int>(its);
  MUSCLE_EMG_VERIFY(reason > 0, "the potential-flow solve did not converge (" +
                                    std::string(KSPConvergedReasons[reason]) + ")");

  // Directions: the normalized gradient at each owned element's centre.
  PetscVec local;
  MUSCLE_EMG_PETSC(DMCreateLocalVector(dm, local.out()));
  MUSCLE_EMG_PETSC(DMGlobalToLocalBegin(dm, potential_, INSERT_VALUES, local));
  MUSCLE_EMG_PETSC(DMGlobalToLocalEnd(dm, potential_, INSERT_VALUES, local));
  const PetscScalar*** p = nullptr;
  MUSCLE_EMG_PETSC(DMDAVecGetArrayRead(dm, local, &p));
  directions_.assign(static_cast<std::size_t>(elements.owned().count()), Point3{0.0, 0.0, 0.0});
  const Point3 centre{0.5, 0.5, 0.5};
  elements.for_each([&](PetscInt ex, PetscInt ey, PetscInt ez) {
    if (mesh.element_tissue(ex, ey) != 0) return;
    const auto x = elements.corners(ex, ey, ez);
    const auto g = trilinear::physical_gradients(centre, trilinear::jacobian(x, centre));
    Point3 grad{0.0, 0.0, 0.0};
    for (int a = 0; a < 8; ++a) {
      const double pa = p[ez + ((a >> 2) & 1)][ey + ((a >> 1) & 1)][ex + (a & 1)];
      for (int i = 0; i < 3; ++i) grad[i] += pa * g[a][i];
    }
    const double norm = std::sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]);
    MUSCLE_EMG_VERIFY(norm > 0.0, "potential flow without a gradient in a muscle element");
    directions_[elements.local_index(ex, ey, ez)] = {grad[0] / norm, grad[1] / norm, grad[2] / norm};
  });
  MUSCLE_EMG_PETSC(DMDAVecRestoreArrayRead(dm, local, &p));
}

std::vector<double> PotentialFlow::directions_flat() const {
  std::vector<double> flat;
  flat.reserve(3 * directions_.size());
  for (const Point3& d : directions_) flat.insert(flat.end(), d.begin(), d.end());
  return flat;
}

}  // namespace muscle_emg
