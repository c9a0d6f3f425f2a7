muscle_emg_unit_test(test_monodomain_1d test_monodomain_1d.cpp)
muscle_emg_unit_test(test_operator_splitting test_operator_splitting.cpp)
muscle_emg_unit_test(test_stimulation test_stimulation.cpp)
muscle_emg_unit_test(test_fiber_cell_integrators test_fiber_cell_integrators.cpp)
# The stimulus threshold against CVODE's single cell: links the cell tests' CVODE driver.
muscle_emg_unit_test(test_stimulus_threshold test_stimulus_threshold.cpp ../cell/single_cell.cpp)
target_link_libraries(test_stimulus_threshold PRIVATE
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense)
muscle_emg_unit_test(test_partition_reduced_system test_partition_reduced_system.cpp)
