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

# An independent reading of each shipped CellML file (Python, lxml, no code shared with the
# reader) against the generated reference rhs, mid action potential.
add_executable(cellml_rhs_dump cellml_rhs_dump.cpp)
target_link_libraries(cellml_rhs_dump PRIVATE muscle_emg_core)
foreach(_case "hodgkin_huxley_1952|hodgkin_huxley_1952_muscle_emg|0.01"
              "hodgkin_huxley_1952_pmr|hodgkin_huxley_1952|0.01"
              "shorten_2007|shorten_ocallaghan_davidson_soboleva_2007|0.00025"
              "shorten_2007_slow_twitch|new_slow_TK_2014_12_08|0.0005")
  string(REPLACE "|" ";" _fields "${_case}")
  list(GET _fields 0 _name)
  list(GET _fields 1 _file)
  list(GET _fields 2 _dt)
  add_test(NAME unit:cellml_independent:${_name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cellml_independent_check.py
                   $<TARGET_FILE:cellml_rhs_dump> ${_name} ${_dt} ${CMAKE_SOURCE_DIR}/inputs/models/${_file}.cellml)
  set_tests_properties(unit:cellml_independent:${_name} PROPERTIES LABELS unit)
endforeach()
