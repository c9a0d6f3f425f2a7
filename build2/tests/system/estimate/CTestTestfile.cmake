# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/estimate
# Build directory: /work/wt/integ/build2/tests/system/estimate
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:estimate_memory_vs_peak]=] "/work/wt/integ/tests/system/estimate/test_memory.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/estimate/work")
set_tests_properties([=[system:estimate_memory_vs_peak]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/estimate/CMakeLists.txt;2;add_test;/work/wt/integ/tests/system/estimate/CMakeLists.txt;0;")
add_test([=[system:estimate_run_time]=] "/work/wt/integ/tests/system/estimate/test_dry_run_time.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ")
set_tests_properties([=[system:estimate_run_time]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/estimate/CMakeLists.txt;7;add_test;/work/wt/integ/tests/system/estimate/CMakeLists.txt;0;")
add_test([=[system:estimate_memory_growth]=] "/work/wt/integ/tests/system/estimate/test_memory_growth.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/estimate/growth")
set_tests_properties([=[system:estimate_memory_growth]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/estimate/CMakeLists.txt;10;add_test;/work/wt/integ/tests/system/estimate/CMakeLists.txt;0;")
