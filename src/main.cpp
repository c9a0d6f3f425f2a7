// muscle-emg: simulation of skeletal muscle activation and the EMG it produces.
// main() composes the solvers through Simulation and maps failures to exit codes:
// 0 success, 2 bad input (scenario, command line), 1 the run failed.
#include <hdf5.h>
#include <petscsys.h>

#include <functional>
#include <iostream>
#include <memory>
#include <optional>

#include "muscle_emg/app/command_line.hpp"
#include "muscle_emg/app/simulation.hpp"
#include "muscle_emg/app/single_cell_run.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/util/stop_signals.hpp"

namespace {

using namespace muscle_emg;

// Runs the input phase (command line, scenario, every check before the run) on every rank and
// agrees on its outcome: when any rank found an input error, the lowest such rank prints it
// (one message, not one per rank) and every rank returns false, so that no rank goes on into
// a collective call the others never reach.
bool input_accepted(MPI_Comm comm, const std::function<void()>& phase) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::optional<std::string> message;
  try {
    phase();
  } catch (const InputError& e) {
    message = e.what();
  }
  int first = message ? rank : size;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return true;
  if (rank == first) std::cerr << "error: " << *message << std::endl;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  // Stop signals only set a flag, from the first instruction on (the run acts on it where its
  // ranks can agree); PETSc's own handler, which would abort on SIGHUP or SIGUSR1, stays off.
  install_stop_handlers();
  PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr);
  int petsc_argc = 1;  // PETSc options come from the scenario's fiber.petsc and volume.petsc keys
  if (PetscInitialize(&petsc_argc, &argv, nullptr, nullptr) != 0) return 1;
  install_stop_handlers();  // again: whatever MPI's start-up installed, ours act
  inject_signal_faults("init", PETSC_COMM_WORLD);
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // HDF5's error stack on stderr: our errors say what failed
  int status = 0;
  try {
    std::optional<CommandLine> cli;
    std::unique_ptr<Simulation> simulation;
    const bool valid = input_accepted(PETSC_COMM_WORLD, [&] {
      cli = CommandLine::parse(argc, argv);
      if (!cli->exit_now) simulation = std::make_unique<Simulation>(*cli, PETSC_COMM_WORLD);
    });
    if (!valid) {
      status = 2;
    } else if (simulation && cli->single_cell) {
      status = run_single_cell(*cli, PETSC_COMM_WORLD);  // the scenario checked whole above
    } else if (simulation && cli->dry_run) {
      if (const int signal = agree_on_stop("dry_run", PETSC_COMM_WORLD); signal != 0) {
        if (rank == 0) std::cerr << "interrupted by " << signal_name(signal) << " during the dry-run\n";
        status = Simulation::interrupted_status;
      } else {
        simulation->report_dry_run(std::cout);
      }
    } else if (simulation) {
      status = simulation->run();
    }
  } catch (const InputError& e) {
    // From the run's own collective checks (a checkpoint that does not fit): every rank met it.
    if (rank == 0) std::cerr << "error: " << e.what() << '\n';
    status = 2;
  } catch (const CollectiveError& e) {
    // Every rank met it together and flushed its output: one message, exit 1.
    if (rank == 0) std::cerr << "error: " << e.what() << '\n';
    status = 1;
  } catch (const std::exception& e) {
    // A runtime failure may strike one rank while the others wait in a collective call:
    // report it and take the whole job down rather than hang.
    std::cerr << "error: [rank " << rank << "] " << e.what() << std::endl;
    MPI_Abort(PETSC_COMM_WORLD, 1);
  }
  int worst = status;
  MPI_Allreduce(&status, &worst, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD);
  PetscFinalize();
  return worst;
}
