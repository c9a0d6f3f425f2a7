# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/output_lock
# Build directory: /work/wt/integ/build2/tests/system/output_lock
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:output_lock]=] "/work/wt/integ/tests/system/output_lock/test_output_lock.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/output_lock/work")
set_tests_properties([=[system:output_lock]=] PROPERTIES  PROCESSORS "2" TIMEOUT "400" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/output_lock/CMakeLists.txt;3;add_test;/work/wt/integ/tests/system/output_lock/CMakeLists.txt;0;")
