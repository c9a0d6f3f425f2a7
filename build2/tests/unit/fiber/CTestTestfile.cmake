# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/unit/fiber
# Build directory: /work/wt/integ/build2/tests/unit/fiber
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/wt/integ/build2/tests/unit/fiber/test_monodomain_1d_include-b12d07c.cmake")
include("/work/wt/integ/build2/tests/unit/fiber/test_operator_splitting_include-b12d07c.cmake")
include("/work/wt/integ/build2/tests/unit/fiber/test_stimulation_include-b12d07c.cmake")
include("/work/wt/integ/build2/tests/unit/fiber/test_fiber_cell_integrators_include-b12d07c.cmake")
include("/work/wt/integ/build2/tests/unit/fiber/test_stimulus_threshold_include-b12d07c.cmake")
include("/work/wt/integ/build2/tests/unit/fiber/test_partition_reduced_system_include-b12d07c.cmake")
