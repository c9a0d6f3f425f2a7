# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/restart_refusals
# Build directory: /work/wt/integ/build2/tests/system/restart_refusals
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:restart_refusals]=] "/work/wt/integ/tests/system/restart_refusals/test_restart_refusals.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/restart_refusals/work")
set_tests_properties([=[system:restart_refusals]=] PROPERTIES  TIMEOUT "300" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/restart_refusals/CMakeLists.txt;3;add_test;/work/wt/integ/tests/system/restart_refusals/CMakeLists.txt;0;")
