#include "muscle_emg/volume/pure_neumann_solver.hpp"

#include <sstream>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

PureNeumannSolver::PureNeumannSolver(PetscMat A, const HexElements& elements, const KrylovParameters& p)
    : A_(std::move(A)) {
  MPI_Comm comm = PetscObjectComm(reinterpret_cast<PetscObject>(A_.get()));
  MatNullSpace constants = nullptr;
  MUSCLE_EMG_PETSC(MatNullSpaceCreate(comm, PETSC_TRUE, 0, nullptr, &constants));
  MUSCLE_EMG_PETSC(MatSetNullSpace(A_, constants));
  MUSCLE_EMG_PETSC(MatSetTransposeNullSpace(A_, constants));
  MUSCLE_EMG_PETSC(MatSetNearNullSpace(A_, constants));
  MUSCLE_EMG_PETSC(MatNullSpaceDestroy(&constants));
  MUSCLE_EMG_PETSC(MatSetOption(A_, MAT_SYMMETRIC, PETSC_TRUE));

  MUSCLE_EMG_PETSC(DMCreateGlobalVector(elements.dm(), mass_.out()));
  assemble_lumped_mass(elements, mass_);
  MUSCLE_EMG_PETSC(VecSum(mass_, &volume_));

  MUSCLE_EMG_PETSC(KSPCreate(comm, ksp_.out()));
  MUSCLE_EMG_PETSC(KSPSetOptionsPrefix(ksp_, p.prefix.c_str()));
  MUSCLE_EMG_PETSC(KSPSetOperators(ksp_, A_, A_));
  MUSCLE_EMG_PETSC(KSPSetType(ksp_, KSPGMRES));
  MUSCLE_EMG_PETSC(KSPSetTolerances(ksp_, p.rtol, 1e-50, PETSC_DEFAULT, 1000));
  MUSCLE_EMG_PETSC(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE));
  PC pc = nullptr;
  MUSCLE_EMG_PETSC(KSPGetPC(ksp_, &pc));
  if (p.preconditioner == "hypre") {
    MUSCLE_EMG_PETSC(PCSetType(pc, PCHYPRE));
    MUSCLE_EMG_PETSC(PCHYPRESetType(pc, "boomeramg"));
  } else {
    MUSCLE_EMG_VERIFY(p.preconditioner == "gamg", "unknown preconditioner " + p.preconditioner);
    MUSCLE_EMG_PETSC(PCSetType(pc, PCGAMG));
  }
  insert_prefixed_options(p.prefix, p.petsc_options);
  PetscBool given = PETSC_FALSE;
  MUSCLE_EMG_PETSC(PetscOptionsHasName(nullptr, p.prefix.c_str(), "-pc_gamg_square_graph", &given));
  if (p.preconditioner == "gamg" && !given) {
    // No graph squaring: slower coarsening, a 1.5x dearer setup, but 8-9 instead of 14
    // iterations and less time per solve (bench/volume). (PETSc 3.18 declares
    // PCGAMGSetSquareGraph but does not define it: set the option.) volume.petsc overrides.
    const std::string name = "-" + p.prefix + "pc_gamg_square_graph";
    MUSCLE_EMG_PETSC(PetscOptionsSetValue(nullptr, name.c_str(), "0"));
  }
  MUSCLE_EMG_PETSC(KSPSetFromOptions(ksp_));
}

void PureNeumannSolver::remove_mean(Vec x) const {
  PetscScalar integral = 0.0;
  MUSCLE_EMG_PETSC(VecDot(x, mass_, &integral));
  MUSCLE_EMG_PETSC(VecShift(x, -integral / volume_));
}

int PureNeumannSolver::solve(Vec b, Vec x) {
  // The warm start only where it beats a zero guess: when the right-hand side has fallen to
  // rounding (a muscle at rest, B v ~ 1e-16), the previous solution's residual is 10^5 times
  // the right-hand side or more, which KSP's divergence test (dtol) reports as a divergence.
  if (!residual_) MUSCLE_EMG_PETSC(VecDuplicate(b, residual_.out()));
  PetscReal b_norm = 0.0, r_norm = 0.0;
  MUSCLE_EMG_PETSC(MatMult(A_, x, residual_));
  MUSCLE_EMG_PETSC(VecAYPX(residual_, -1.0, b));
  MUSCLE_EMG_PETSC(VecNorm(b, NORM_2, &b_norm));
  MUSCLE_EMG_PETSC(VecNorm(residual_, NORM_2, &r_norm));
  // Only where the warm start is far worse (10^3: a right-hand side at rounding gives 10^10 and
  // more), so that the choice does not flip with the ranks' rounding near |b - A x| ~ |b|.
  if (r_norm > 1e3 * b_norm) MUSCLE_EMG_PETSC(VecSet(x, 0.0));
  if (b_norm == 0.0) {
    remove_mean(x);
    return 0;
  }
  MUSCLE_EMG_PETSC(KSPSolve(ksp_, b, x));
  KSPConvergedReason reason;
  MUSCLE_EMG_PETSC(KSPGetConvergedReason(ksp_, &reason));
  PetscInt iterations = 0;
  MUSCLE_EMG_PETSC(KSPGetIterationNumber(ksp_, &iterations));
  if (reason < 0) {
    // Collective: KSP's converged reason is the same on every rank.
    throw CollectiveError("the phi_e solve diverged (" + std::string(KSPConvergedReasons[reason]) +
                          ") after " + std::to_string(iterations) +
                          " iterations (see volume.rtol, volume.preconditioner and volume.petsc)");
  }
  remove_mean(x);
  return static_cast<int>(iterations);
}

int PureNeumannSolver::solve(Vec b, Vec x, double rtol) {
  PetscReal old_rtol = 0, abstol = 0, dtol = 0;
  PetscInt maxits = 0;
  MUSCLE_EMG_PETSC(KSPGetTolerances(ksp_, &old_rtol, &abstol, &dtol, &maxits));
  MUSCLE_EMG_PETSC(KSPSetTolerances(ksp_, rtol, abstol, dtol, maxits));
  try {
    const int iterations = solve(b, x);
    MUSCLE_EMG_PETSC(KSPSetTolerances(ksp_, old_rtol, abstol, dtol, maxits));
    return iterations;
  } catch (...) {
    KSPSetTolerances(ksp_, old_rtol, abstol, dtol, maxits);
    throw;
  }
}

}  // namespace muscle_emg
