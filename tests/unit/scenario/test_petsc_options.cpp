// PETSc options from scenario keys: one way in (under the solver's prefix), and the check
// against PETSc before the run (refused values and types, unused names), located at the key.
#include <catch2/catch.hpp>

#include "muscle_emg/scenario/petsc_options.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/petsc.hpp"

using namespace muscle_emg;
using Catch::Matchers::Contains;

namespace {

std::string check(const std::string& options) {
  ParameterRegistry r;
  r.string("solver.petsc", std::string(""), "Options.");
  const Scenario s = Scenario::from_text("{}", "s.yaml", {"solver.petsc=" + options}, r);
  try {
    check_petsc_options(s, "solver.petsc", "unit_", [](KSP ksp) {
      MUSCLE_EMG_PETSC(KSPSetType(ksp, KSPGMRES));
      PC pc = nullptr;
      MUSCLE_EMG_PETSC(KSPGetPC(ksp, &pc));
      MUSCLE_EMG_PETSC(PCSetType(pc, PCGAMG));
    });
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool database_has(const char* name) {
  PetscBool found = PETSC_FALSE;
  MUSCLE_EMG_PETSC(PetscOptionsHasName(nullptr, nullptr, name, &found));
  return found == PETSC_TRUE;
}

}  // namespace

TEST_CASE("PETSc options pass the trial solve or name what PETSc refused", "[scenario][petsc]") {
  CHECK(check("").empty());
  CHECK(check("-ksp_rtol 1e-6 -ksp_gmres_restart 50 -pc_gamg_threshold 0.02 -ksp_monitor").empty());
  CHECK(check("-ksp_type cg -pc_type jacobi -ksp_atol -1").empty());  // a negative value stays a value
  CHECK_THAT(check("-ksp_type no_such_krylov"),
             Contains("--set:1:14: solver.petsc: PETSc refuses '-ksp_type no_such_krylov'") &&
                 Contains("no_such_krylov"));
  CHECK_THAT(check("-ksp_max_it abc"), Contains("PETSc refuses '-ksp_max_it abc'"));
  CHECK_THAT(check("-ksp_monitr"), Contains("'-ksp_monitr' is not an option of this solver"));
  CHECK_THAT(check("ksp_type gmres"), Contains("'ksp_type' is not an option"));
  // The check leaves the database as it found it: the solver inserts its options itself.
  CHECK_FALSE(database_has("-unit_ksp_rtol"));
  CHECK_FALSE(database_has("-unit_ksp_type"));
}

TEST_CASE("PETSc options go in under the prefix; negative values stay values", "[scenario][petsc]") {
  insert_prefixed_options("unit2_", "-ksp_rtol 1e-6 -ksp_atol -1e-3 -ksp_monitor");
  PetscReal rtol = 0, atol = 0;
  PetscBool found = PETSC_FALSE;
  MUSCLE_EMG_PETSC(PetscOptionsGetReal(nullptr, "unit2_", "-ksp_rtol", &rtol, &found));
  CHECK(found);
  CHECK(rtol == 1e-6);
  MUSCLE_EMG_PETSC(PetscOptionsGetReal(nullptr, "unit2_", "-ksp_atol", &atol, &found));
  CHECK(atol == -1e-3);
  CHECK(database_has("-unit2_ksp_monitor"));
  CHECK_FALSE(database_has("-ksp_rtol"));
  for (const char* name : {"-unit2_ksp_rtol", "-unit2_ksp_atol", "-unit2_ksp_monitor"})
    MUSCLE_EMG_PETSC(PetscOptionsClearValue(nullptr, name));
}
