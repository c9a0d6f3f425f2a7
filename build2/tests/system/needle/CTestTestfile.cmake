# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/needle
# Build directory: /work/wt/integ/build2/tests/system/needle
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:needle_near_field]=] "/work/wt/integ/tests/system/needle/test_needle.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/needle/work")
set_tests_properties([=[system:needle_near_field]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/needle/CMakeLists.txt;4;add_test;/work/wt/integ/tests/system/needle/CMakeLists.txt;0;")
