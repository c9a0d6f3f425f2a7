#pragma once
/// @file
/// Solver for A x = b with a symmetric stiffness matrix A of an insulated domain (pure
/// Neumann problem): A's null space is the constant vector. The null space is attached to A
/// (MatSetNullSpace and MatSetTransposeNullSpace, so GMRES works in the complement and the
/// right-hand side is projected onto the range of A), and every solution is shifted to the
/// documented reference: zero volume mean, int_Omega x dV = 0 (with the lumped mass m:
/// x <- x - (m.x)/(m.1)).
///
/// The preconditioner (hypre BoomerAMG or PETSc's GAMG) is set up once, on the first solve;
/// every solve starts from the previous solution (KSPSetInitialGuessNonzero) unless zero is
/// the better guess (a right-hand side fallen to rounding, e.g. a muscle at rest).

#include <string>

#include "muscle_emg/scenario/petsc_options.hpp"
#include "muscle_emg/util/petsc.hpp"
#include "muscle_emg/volume/hexahedral_elements.hpp"

namespace muscle_emg {

struct KrylovParameters {
  std::string preconditioner = "gamg";  ///< "gamg" (PETSc) or "hypre" (BoomerAMG)
  double rtol = 1e-8;                   ///< relative tolerance of the preconditioned residual
  std::string prefix = "phie_";         ///< PETSc options prefix of the KSP
  std::string petsc_options;            ///< extra PETSc options, given without the prefix
};

class PureNeumannSolver {
 public:
  /// Collective. Takes ownership of the assembled matrix `A` of the elements' DM.
  PureNeumannSolver(PetscMat A, const HexElements& elements, const KrylovParameters& parameters);

  /// Collective. Solves A x = b; `x` is the initial guess on entry and the zero-mean solution
  /// on return (a zero guess when the warm start is far worse: |b - A x| > 10^3 |b|). Throws CollectiveError
  /// when the solver diverges (every rank gets the same converged reason, so all throw together). Returns the
  /// iteration count.
  int solve(Vec b, Vec x);
  /// The same at relative tolerance `rtol` for this solve only (the lead fields' solves).
  int solve(Vec b, Vec x, double rtol);

  Mat matrix() const { return A_; }
  KSP ksp() const { return ksp_; }
  /// The lumped mass vector m (m_a = int N_a dV) that defines the zero-mean reference.
  Vec mass() const { return mass_; }
  /// m . 1, the volume of the domain [cm^3].
  double volume() const { return volume_; }
  /// Collective. Shifts x to zero volume mean.
  void remove_mean(Vec x) const;

 private:
  PetscMat A_;
  PetscKsp ksp_;
  PetscVec mass_;
  PetscVec residual_;    // b - A x of the initial guess
  double volume_ = 0.0;  ///< [cm^3]
};

}  // namespace muscle_emg
