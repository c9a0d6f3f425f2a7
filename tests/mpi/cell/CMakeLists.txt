# User cell models as plugins: compiled, cached and loaded (a toy kernel from tests/data/cell).
muscle_emg_mpi_test(test_cell_kernel_plugin_mpi test_cell_kernel_plugin_mpi.cpp)
# A second run (another process) compiles nothing: at 1 and 2 ranks.
foreach(np 1 2)
  add_test(NAME test_cell_kernel_plugin_second_run:np${np}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_second_run.sh ${MUSCLE_EMG_MPIRUN} ${np}
                   $<TARGET_FILE:test_cell_kernel_plugin_mpi>)
  set_tests_properties(test_cell_kernel_plugin_second_run:np${np} PROPERTIES PROCESSORS ${np} LABELS mpi)
endforeach()
