// Catch2 main for serial unit tests. MPI and PETSc are initialized once on one rank so that
// components built on PETSc objects can be tested serially too.
#define CATCH_CONFIG_RUNNER
#include <petscsys.h>

#include <catch2/catch.hpp>

int main(int argc, char** argv) {
  int petsc_argc = 1;
  PetscInitialize(&petsc_argc, &argv, nullptr, nullptr);
  const int result = Catch::Session().run(argc, argv);
  PetscFinalize();
  return result;
}
