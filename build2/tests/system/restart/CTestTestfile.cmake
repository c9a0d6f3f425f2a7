# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/restart
# Build directory: /work/wt/integ/build2/tests/system/restart
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:restart]=] "/work/wt/integ/tests/system/restart/test_restart.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/restart/work")
set_tests_properties([=[system:restart]=] PROPERTIES  PROCESSORS "2" TIMEOUT "600" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/restart/CMakeLists.txt;3;add_test;/work/wt/integ/tests/system/restart/CMakeLists.txt;0;")
