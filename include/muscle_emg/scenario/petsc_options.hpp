#pragma once
/// @file
/// PETSc options that a scenario key gives a solver ("-ksp_type cg -ksp_rtol 1e-9", without
/// the solver's prefix): the one way every solver takes them, and their check against PETSc
/// before anything runs, so that a refused or unused option is a located input error rather
/// than an abort (or silence) in the middle of a run.

#include <petscksp.h>

#include <functional>
#include <string>

namespace muscle_emg {

class ScenarioView;

/// Inserts `options` into PETSc's global options database with `prefix` put after each
/// option's dash ("-ksp_rtol 1e-8" -> "-phie_ksp_rtol 1e-8"); words that do not start an
/// option (values, negative numbers) are kept as they are. Not collective, but call it on
/// every rank with the same text.
void insert_prefixed_options(const std::string& prefix, const std::string& options);

/// Checks the options of the string key `key` of `scenario` for the solver of options prefix
/// `prefix`: each leading word must be an option (-name), and a trial solve on this rank alone
/// (PETSC_COMM_SELF, a 1D Laplacian of 100 unknowns, output suppressed) of a KSP that
/// `configure` sets up as the real solver does (type, preconditioner), then given the options,
/// must neither fail (unknown type, a value PETSc cannot read) nor leave an option unused (a
/// misspelt name, an option of another solver). Leaves PETSc's options database as it was.
/// Throws an InputError located at `key`. Not collective.
void check_petsc_options(const ScenarioView& scenario, const std::string& key, const std::string& prefix,
                         const std::function<void(KSP)>& configure);

}  // namespace muscle_emg
