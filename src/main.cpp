// muscle-emg: simulation of skeletal muscle activation and the EMG it produces.
// main() composes the solvers through Simulation and maps failures to exit codes:
// 0 success, 2 bad input (scenario, command line), 1 the run failed.
#include <hdf5.h>
#include <petscsys.h>

#include <iostream>

#include "muscle_emg/app/command_line.hpp"
#include "muscle_emg/app/simulation.hpp"
#include "muscle_emg/util/error.hpp"

int main(int argc, char** argv) {
  using namespace muscle_emg;
  int petsc_argc = 1;  // PETSc options come from the scenario's solver.*.petsc keys
  if (PetscInitialize(&petsc_argc, &argv, nullptr, nullptr) != 0) return 1;
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // HDF5's error stack on stderr: our errors say what failed
  int status = 0;
  try {
    const CommandLine cli = CommandLine::parse(argc, argv);
    if (cli.exit_now) {
      status = cli.exit_status;
    } else {
      Simulation simulation(cli, PETSC_COMM_WORLD);
      if (cli.dry_run) {
        simulation.report_dry_run(std::cout);
      } else {
        status = simulation.run();
      }
    }
  } catch (const InputError& e) {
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
