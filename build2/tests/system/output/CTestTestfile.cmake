# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/output
# Build directory: /work/wt/integ/build2/tests/system/output
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:output_ranks_and_readers]=] "/work/wt/integ/tests/system/output/test_output.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ/tests/system/output" "/work/wt/integ/build2/tests/system/output/work")
set_tests_properties([=[system:output_ranks_and_readers]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/output/CMakeLists.txt;3;add_test;/work/wt/integ/tests/system/output/CMakeLists.txt;0;")
