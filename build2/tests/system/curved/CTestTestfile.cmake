# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/curved
# Build directory: /work/wt/integ/build2/tests/system/curved
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:curved_fibers_conduction]=] "/work/wt/integ/tests/system/curved/test_curved.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/curved/work")
set_tests_properties([=[system:curved_fibers_conduction]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/curved/CMakeLists.txt;4;add_test;/work/wt/integ/tests/system/curved/CMakeLists.txt;0;")
