# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/failures
# Build directory: /work/wt/integ/build2/tests/system/failures
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:runtime_failures]=] "/work/wt/integ/tests/system/failures/test_runtime_failures.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/failures/work")
set_tests_properties([=[system:runtime_failures]=] PROPERTIES  PROCESSORS "2" TIMEOUT "400" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/failures/CMakeLists.txt;2;add_test;/work/wt/integ/tests/system/failures/CMakeLists.txt;0;")
