set(MUSCLE_EMG_EXTRA_RANKS 3 4)
muscle_emg_mpi_test(test_muscle_mesh_mpi test_muscle_mesh_mpi.cpp)
muscle_emg_mpi_test(test_mesh_file_mpi test_mesh_file_mpi.cpp)
# Bytes each rank reads from a mesh file, also at 8 ranks (2 x 2 x 2).
set(MUSCLE_EMG_EXTRA_RANKS 8)
muscle_emg_mpi_test(test_mesh_reads test_mesh_reads.cpp)
