# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/unit/cell
# Build directory: /work/wt/integ/build2/tests/unit/cell
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/wt/integ/build2/tests/unit/cell/test_cell_include-b12d07c.cmake")
add_test([=[unit:cellml_independent:hodgkin_huxley_1952]=] "/usr/bin/python3" "/work/wt/integ/tests/unit/cell/cellml_independent_check.py" "/work/wt/integ/build2/bin/cellml_rhs_dump" "hodgkin_huxley_1952" "0.01" "/work/wt/integ/inputs/models/hodgkin_huxley_1952_muscle_emg.cellml")
set_tests_properties([=[unit:cellml_independent:hodgkin_huxley_1952]=] PROPERTIES  LABELS "unit" _BACKTRACE_TRIPLES "/work/wt/integ/tests/unit/cell/CMakeLists.txt;26;add_test;/work/wt/integ/tests/unit/cell/CMakeLists.txt;0;")
add_test([=[unit:cellml_independent:hodgkin_huxley_1952_pmr]=] "/usr/bin/python3" "/work/wt/integ/tests/unit/cell/cellml_independent_check.py" "/work/wt/integ/build2/bin/cellml_rhs_dump" "hodgkin_huxley_1952_pmr" "0.01" "/work/wt/integ/inputs/models/hodgkin_huxley_1952.cellml")
set_tests_properties([=[unit:cellml_independent:hodgkin_huxley_1952_pmr]=] PROPERTIES  LABELS "unit" _BACKTRACE_TRIPLES "/work/wt/integ/tests/unit/cell/CMakeLists.txt;26;add_test;/work/wt/integ/tests/unit/cell/CMakeLists.txt;0;")
add_test([=[unit:cellml_independent:shorten_2007]=] "/usr/bin/python3" "/work/wt/integ/tests/unit/cell/cellml_independent_check.py" "/work/wt/integ/build2/bin/cellml_rhs_dump" "shorten_2007" "0.00025" "/work/wt/integ/inputs/models/shorten_ocallaghan_davidson_soboleva_2007.cellml")
set_tests_properties([=[unit:cellml_independent:shorten_2007]=] PROPERTIES  LABELS "unit" _BACKTRACE_TRIPLES "/work/wt/integ/tests/unit/cell/CMakeLists.txt;26;add_test;/work/wt/integ/tests/unit/cell/CMakeLists.txt;0;")
add_test([=[unit:cellml_independent:shorten_2007_slow_twitch]=] "/usr/bin/python3" "/work/wt/integ/tests/unit/cell/cellml_independent_check.py" "/work/wt/integ/build2/bin/cellml_rhs_dump" "shorten_2007_slow_twitch" "0.0005" "/work/wt/integ/inputs/models/new_slow_TK_2014_12_08.cellml")
set_tests_properties([=[unit:cellml_independent:shorten_2007_slow_twitch]=] PROPERTIES  LABELS "unit" _BACKTRACE_TRIPLES "/work/wt/integ/tests/unit/cell/CMakeLists.txt;26;add_test;/work/wt/integ/tests/unit/cell/CMakeLists.txt;0;")
