// Catch2 main for MPI tests: PETSc (and MPI) around the session, the exit code max-reduced
// over ranks so that a failure on any rank fails the test. Only rank 0 reports.
#define CATCH_CONFIG_RUNNER
#include <petscsys.h>

#include <catch2/catch.hpp>

int main(int argc, char** argv) {
  int petsc_argc = 1;
  PetscInitialize(&petsc_argc, &argv, nullptr, nullptr);
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  Catch::Session session;
  if (rank != 0) session.configData().outputFilename = "/dev/null";
  int result = session.applyCommandLine(argc, argv);
  if (result == 0) result = session.run();
  int worst = 0;
  MPI_Allreduce(&result, &worst, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD);
  PetscFinalize();
  return worst;
}
