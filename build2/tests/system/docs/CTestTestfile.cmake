# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/docs
# Build directory: /work/wt/integ/build2/tests/system/docs
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:docs]=] "/work/wt/integ/tests/system/docs/test_docs.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2" "/work/wt/integ/build2/tests/system/docs/work")
set_tests_properties([=[system:docs]=] PROPERTIES  FIXTURES_REQUIRED "regression_runs" TIMEOUT "300" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/docs/CMakeLists.txt;4;add_test;/work/wt/integ/tests/system/docs/CMakeLists.txt;0;")
