# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/fiber
# Build directory: /work/wt/integ/build2/tests/system/fiber
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:fiber_errors]=] "/work/wt/integ/tests/system/fiber/test_fiber_errors.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/fiber/work")
set_tests_properties([=[system:fiber_errors]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/fiber/CMakeLists.txt;2;add_test;/work/wt/integ/tests/system/fiber/CMakeLists.txt;0;")
add_test([=[system:fiber_warnings]=] "/work/wt/integ/tests/system/fiber/test_fiber_warnings.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/fiber/warnings")
set_tests_properties([=[system:fiber_warnings]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/fiber/CMakeLists.txt;5;add_test;/work/wt/integ/tests/system/fiber/CMakeLists.txt;0;")
