# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/motor
# Build directory: /work/wt/integ/build2/tests/system/motor
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:motor_units_ground_truth]=] "/work/wt/integ/tests/system/motor/test_motor_output.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ/tests/system/motor" "/work/wt/integ/build2/tests/system/motor/work")
set_tests_properties([=[system:motor_units_ground_truth]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/motor/CMakeLists.txt;3;add_test;/work/wt/integ/tests/system/motor/CMakeLists.txt;0;")
