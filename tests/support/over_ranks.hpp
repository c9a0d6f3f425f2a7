#pragma once
// Test helpers for MPI tests: the job's rank count and a sum over all ranks (of PETSC_COMM_WORLD),
// so that every rank asserts the same reduced value (a failing rank alone would hang the others).
#include <petscsys.h>

#include <cstdint>

namespace muscle_emg::test {

inline int rank() {
  int r = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &r);
  return r;
}

inline int ranks() {
  int size = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  return size;
}

// Collective. The sum of `v` over all ranks.
inline std::int64_t sum_over_ranks(std::int64_t v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT64_T, MPI_SUM, PETSC_COMM_WORLD);
  return v;
}

}  // namespace muscle_emg::test
