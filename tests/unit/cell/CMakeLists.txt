# The 0D cell models. CVODE (SUNDIALS) gives the independent reference solutions.
muscle_emg_unit_test(test_cell
  test_hodgkin_huxley_rates.cpp
  test_hodgkin_huxley_kernel.cpp
  test_hodgkin_huxley_cvode.cpp
  single_cell.cpp
  test_cell_model.cpp
  test_cellml_kernels.cpp
  test_cellml_reader.cpp
  kernel_trace.cpp)
target_link_libraries(test_cell PRIVATE
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense)
