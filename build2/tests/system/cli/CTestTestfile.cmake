# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/cli
# Build directory: /work/wt/integ/build2/tests/system/cli
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:cli]=] "/work/wt/integ/tests/system/cli/test_cli.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/cli/work")
set_tests_properties([=[system:cli]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/cli/CMakeLists.txt;2;add_test;/work/wt/integ/tests/system/cli/CMakeLists.txt;0;")
add_test([=[system:docs_scenario_reference]=] "/work/wt/integ/tests/system/cli/test_docs_reference.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ/docs/scenario.md")
set_tests_properties([=[system:docs_scenario_reference]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/cli/CMakeLists.txt;5;add_test;/work/wt/integ/tests/system/cli/CMakeLists.txt;0;")
