# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/output_stride
# Build directory: /work/wt/integ/build2/tests/system/output_stride
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:output_strides]=] "/work/wt/integ/tests/system/output_stride/test_output_stride.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/output_stride/work")
set_tests_properties([=[system:output_strides]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/output_stride/CMakeLists.txt;5;add_test;/work/wt/integ/tests/system/output_stride/CMakeLists.txt;0;")
