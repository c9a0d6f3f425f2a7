# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/tools
# Build directory: /work/wt/integ/build2/tests/system/tools
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:tools_installed]=] "/usr/bin/python3" "/work/wt/integ/scripts/check-tools")
set_tests_properties([=[system:tools_installed]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/tools/CMakeLists.txt;4;add_test;/work/wt/integ/tests/system/tools/CMakeLists.txt;0;")
