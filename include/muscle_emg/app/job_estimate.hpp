#pragma once
/// @file
/// What a job will cost, before it starts (`--dry-run [--ranks N]`): the decomposition, the
/// DOF counts, the load per rank and the memory per rank.

#include <iosfwd>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/scenario/scenario.hpp"

namespace muscle_emg {

/// Prints the job estimate of `scenario` decomposed as `decomposition` to `out`. Not
/// collective; creates no PETSc objects (call it on one rank).
void report_job_estimate(std::ostream& out, const Scenario& scenario, const MeshParameters& mesh,
                         const Decomposition& decomposition);

}  // namespace muscle_emg
