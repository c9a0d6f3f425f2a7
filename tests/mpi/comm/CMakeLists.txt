# MPI calls and bytes of the time loop counted by PMPI wrappers linked into the test binary
# (ENABLE_EXPORTS: PETSc's calls resolve to them too). At 1, 2 and 24 ranks (24: row 10's
# per-rank geometry, oversubscribed).
set(MUSCLE_EMG_EXTRA_RANKS 24)
muscle_emg_mpi_test(test_communication_counts test_communication_counts.cpp ../../support/mpi_counter.cpp)
set_target_properties(test_communication_counts PROPERTIES ENABLE_EXPORTS ON)
