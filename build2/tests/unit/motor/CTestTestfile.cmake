# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/unit/motor
# Build directory: /work/wt/integ/build2/tests/unit/motor
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/wt/integ/build2/tests/unit/motor/test_motor_unit_pool_include-b12d07c.cmake")
include("/work/wt/integ/build2/tests/unit/motor/test_fuglevand_recruitment_include-b12d07c.cmake")
include("/work/wt/integ/build2/tests/unit/motor/test_firing_table_import_include-b12d07c.cmake")
include("/work/wt/integ/build2/tests/unit/motor/test_motor_units_include-b12d07c.cmake")
include("/work/wt/integ/build2/tests/unit/motor/test_motor_unit_keys_include-b12d07c.cmake")
include("/work/wt/integ/build2/tests/unit/motor/test_motor_unit_stimulation_include-b12d07c.cmake")
