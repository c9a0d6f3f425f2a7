#include "muscle_emg/app/force_phase.hpp"

#include <petscvec.h>

#include "muscle_emg/cell/cell_model.hpp"
#include "muscle_emg/fiber/operator_splitting.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/util/petsc.hpp"

namespace muscle_emg {

int ForcePhase::stress_output(const CellModel& cell) {
  const CellKernelTable& k = cell.kernel();
  if (k.outputs == nullptr) return -1;
  for (int o = 0; o < k.output_count; ++o) {
    const std::string name = k.output_names[o];
    const auto slash = name.rfind('/');
    if ((slash == std::string::npos ? name : name.substr(slash + 1)).find("stress") != std::string::npos)
      return o;
  }
  return -1;
}

namespace {
std::string source_of(const CellModel& cell) {
  const int o = ForcePhase::stress_output(cell);
  MUSCLE_EMG_VERIFY(o >= 0, "ForcePhase: the cell model " + cell.name() + " has no stress output");
  return cell.kernel().output_names[o];
}
}  // namespace

ForcePhase::ForcePhase(const MuscleMesh& mesh, const MotorUnitPool* pool, const OperatorSplitting& fibers,
                       const std::string& directory, MPI_Comm comm, long resume_samples)
    : output_(stress_output(fibers.cell())),
      source_(source_of(fibers.cell())),
      hint_(". Hint: the cell states are not finite; reduce fiber.dt_0d (Heun is explicit)" +
            fibers.stable_step_hint()),
      file_(directory + "/force.h5", force_nodes(mesh, pool), source_, comm, resume_samples) {}

// The stress is a function of the states: a non-finite one means they blew up, seen here before
// the fibers' own check (which looks at every state only every fiber.blowup_check_steps).
template <typename Write>
void ForcePhase::guarded(Write write) {
  try {
    write();
  } catch (const CollectiveError& e) {
    throw CollectiveError(std::string(e.what()) + hint_);
  }
}

void ForcePhase::flush() {
  guarded([&] { file_.flush(); });
}

void ForcePhase::close() {
  guarded([&] { file_.close(); });
}

void ForcePhase::sample(const OperatorSplitting& fibers) {
  const CellModel& cell = fibers.cell();
  const CellKernelTable& k = cell.kernel();
  PetscInt n = 0;
  MUSCLE_EMG_PETSC(VecGetLocalSize(fibers.vm(), &n));
  const auto count = static_cast<std::size_t>(n);
  buffers_.resize(static_cast<std::size_t>(k.output_count));
  std::vector<double*> out;
  for (auto& b : buffers_) {
    b.resize(count);
    out.push_back(b.data());
  }
  std::vector<const PetscScalar*> states(static_cast<std::size_t>(fibers.state_count()), nullptr);
  for (int s = 0; s < fibers.state_count(); ++s)
    MUSCLE_EMG_PETSC(VecGetArrayRead(fibers.state(s), &states[static_cast<std::size_t>(s)]));
  k.outputs(cell.parameters().data(), fibers.time(), count, states.data(), out.data());
  for (int s = 0; s < fibers.state_count(); ++s)
    MUSCLE_EMG_PETSC(VecRestoreArrayRead(fibers.state(s), &states[static_cast<std::size_t>(s)]));
  guarded([&] { file_.record(fibers.time(), buffers_[static_cast<std::size_t>(output_)].data()); });
}

}  // namespace muscle_emg
