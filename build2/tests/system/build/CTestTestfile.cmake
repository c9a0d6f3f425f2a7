# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/build
# Build directory: /work/wt/integ/build2/tests/system/build
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:build:source_flags]=] "/usr/bin/python3" "/work/wt/integ/tests/system/build/check_source_flags.py" "/work/wt/integ/build2" "/work/wt/integ")
set_tests_properties([=[system:build:source_flags]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/build/CMakeLists.txt;2;add_test;/work/wt/integ/tests/system/build/CMakeLists.txt;0;")
