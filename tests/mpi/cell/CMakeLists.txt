# User cell models as plugins: compiled, cached and loaded (a toy kernel from tests/data/cell).
muscle_emg_mpi_test(test_cell_kernel_plugin_mpi test_cell_kernel_plugin_mpi.cpp)
