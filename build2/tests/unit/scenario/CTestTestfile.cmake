# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/unit/scenario
# Build directory: /work/wt/integ/build2/tests/unit/scenario
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/wt/integ/build2/tests/unit/scenario/test_scenario_include-b12d07c.cmake")
include("/work/wt/integ/build2/tests/unit/scenario/test_petsc_options_include-b12d07c.cmake")
