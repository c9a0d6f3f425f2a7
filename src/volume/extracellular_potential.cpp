#include "muscle_emg/volume/extracellular_potential.hpp"

#include "muscle_emg/scenario/petsc_options.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/volume/hexahedral_elements.hpp"

namespace muscle_emg {

void VolumeParameters::declare(ParameterRegistry& r) {
  r.real("volume.dt", Dimension::time, 0.5, Range::between(0, 3.6e6),
         "Interval between full 3D phi_e solves for volume.h5 (pictures); 0 turns them off. The electrodes "
         "are sampled from lead fields every electrodes.interval, independent of it. At most 1 h, and at "
         "most 10^7 solves per run.");
  r.reals("volume.sigma_i", Dimension::conductivity, {8.93, 0.893}, Range::non_negative(1000),
          "Intracellular conductivity [along, across] the fibers in the muscle (0 in passive layers); at "
          "most 1000 mS/cm, 20 times sea water.");
  r.reals("volume.sigma_e", Dimension::conductivity, {6.7, 6.7}, Range::between(0.01, 1000),
          "Extracellular conductivity [along, across] the fibers in the muscle; 0.01 to 1000 mS/cm, as the "
          "tissue layers'.");
  r.choice(
      "volume.preconditioner", {"gamg", "hypre"}, "gamg",
      "AMG preconditioner of the phi_e GMRES solve: PETSc GAMG (measured fastest here) or hypre BoomerAMG.");
  r.real("volume.rtol", Dimension::none, 1e-8, Range::between(1e-14, 0.1),
         "Relative tolerance of the phi_e solve (preconditioned residual).");
  r.string(
      "volume.petsc", std::string(""),
      "Extra PETSc options of the phi_e solve without prefix, e.g. \"-ksp_monitor\" (applied as -phie_*; "
      "checked by a trial solve before the run).");
}

VolumeParameters VolumeParameters::from(const ScenarioView& s) {
  VolumeParameters p;
  p.dt = s.real("volume.dt");
  for (const char* key : {"volume.sigma_i", "volume.sigma_e"}) {
    if (s.reals(key).size() != 2) {
      s.fail(key, std::to_string(s.reals(key).size()) + " values", "two values: [along, across]");
    }
  }
  p.sigma_i_along = s.reals("volume.sigma_i")[0];
  p.sigma_i_across = s.reals("volume.sigma_i")[1];
  p.sigma_e_along = s.reals("volume.sigma_e")[0];
  p.sigma_e_across = s.reals("volume.sigma_e")[1];
  p.solver.preconditioner = s.string("volume.preconditioner");
  p.solver.rtol = s.real("volume.rtol");
  p.solver.petsc_options = s.string("volume.petsc");
  check_petsc_options(s, "volume.petsc", p.solver.prefix, [&](KSP ksp) {
    MUSCLE_EMG_PETSC(KSPSetType(ksp, KSPGMRES));
    PC pc = nullptr;
    MUSCLE_EMG_PETSC(KSPGetPC(ksp, &pc));
    MUSCLE_EMG_PETSC(PCSetType(pc, p.solver.preconditioner == "hypre" ? PCHYPRE : PCGAMG));
  });
  return p;
}

ExtracellularPotential::ExtracellularPotential(const MuscleMesh& mesh, const VolumeParameters& p,
                                               const std::vector<Point3>& directions) {
  DM dm = mesh.volume_dm();
  const HexElements elements(dm);
  MUSCLE_EMG_VERIFY(static_cast<PetscInt>(directions.size()) == elements.owned().count(),
                    "one fiber direction per owned 3D element expected");
  const auto& layers = mesh.parameters().layers;
  PetscMat A;
  MUSCLE_EMG_PETSC(DMCreateMatrix(dm, A.out()));
  MUSCLE_EMG_PETSC(DMCreateMatrix(dm, B_.out()));
  assemble_stiffness(
      elements,
      [&](PetscInt ex, PetscInt ey, PetscInt ez, Tensor3& t) {
        const int tissue = mesh.element_tissue(ex, ey);
        if (tissue > 0) {
          const double s = layers[tissue - 1].conductivity;
          t = transversely_isotropic({0, 0, 1}, s, s);
          return true;
        }
        const Point3& d = directions[elements.local_index(ex, ey, ez)];
        t = transversely_isotropic(d, p.sigma_i_along + p.sigma_e_along, p.sigma_i_across + p.sigma_e_across);
        return true;
      },
      A);
  assemble_stiffness(
      elements,
      [&](PetscInt ex, PetscInt ey, PetscInt ez, Tensor3& t) {
        if (mesh.element_tissue(ex, ey) > 0) return false;
        t = transversely_isotropic(directions[elements.local_index(ex, ey, ez)], p.sigma_i_along,
                                   p.sigma_i_across);
        return true;
      },
      B_);
  solver_ = std::make_unique<PureNeumannSolver>(std::move(A), elements, p.solver);
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, phi_e_.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, rhs_.out()));
  MUSCLE_EMG_PETSC(VecSet(phi_e_, 0.0));
}

int ExtracellularPotential::solve(Vec vm) {
  MUSCLE_EMG_PETSC(MatMult(B_, vm, rhs_));
  MUSCLE_EMG_PETSC(VecScale(rhs_, -1.0));
  const int iterations = solver_->solve(rhs_, phi_e_);
  total_iterations_ += iterations;
  ++solves_;
  return iterations;
}

}  // namespace muscle_emg
