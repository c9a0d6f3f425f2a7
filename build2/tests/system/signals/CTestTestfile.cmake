# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/signals
# Build directory: /work/wt/integ/build2/tests/system/signals
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:signals]=] "/work/wt/integ/tests/system/signals/test_signals.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/signals/work")
set_tests_properties([=[system:signals]=] PROPERTIES  PROCESSORS "2" TIMEOUT "600" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/signals/CMakeLists.txt;3;add_test;/work/wt/integ/tests/system/signals/CMakeLists.txt;0;")
