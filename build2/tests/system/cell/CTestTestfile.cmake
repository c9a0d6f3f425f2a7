# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/cell
# Build directory: /work/wt/integ/build2/tests/system/cell
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:cell_single_cell]=] "/work/wt/integ/tests/system/cell/test_single_cell.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/cell/single")
set_tests_properties([=[system:cell_single_cell]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/cell/CMakeLists.txt;4;add_test;/work/wt/integ/tests/system/cell/CMakeLists.txt;0;")
add_test([=[system:cell_states_and_checkpoint]=] "/work/wt/integ/tests/system/cell/test_cell_states.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/cell/states")
set_tests_properties([=[system:cell_states_and_checkpoint]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/cell/CMakeLists.txt;6;add_test;/work/wt/integ/tests/system/cell/CMakeLists.txt;0;")
add_test([=[system:cell_shorten_fibers]=] "/work/wt/integ/tests/system/cell/test_shorten_fibers.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/cell/shorten")
set_tests_properties([=[system:cell_shorten_fibers]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/cell/CMakeLists.txt;10;add_test;/work/wt/integ/tests/system/cell/CMakeLists.txt;0;")
