# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/inputs
# Build directory: /work/wt/integ/build2/tests/system/inputs
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:inputs:biceps_paper:dry_run]=] "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ/inputs/biceps_paper.yaml" "--dry-run")
set_tests_properties([=[system:inputs:biceps_paper:dry_run]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/inputs/CMakeLists.txt;5;add_test;/work/wt/integ/tests/system/inputs/CMakeLists.txt;0;")
add_test([=[system:inputs:biceps_small:dry_run]=] "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ/inputs/biceps_small.yaml" "--dry-run")
set_tests_properties([=[system:inputs:biceps_small:dry_run]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/inputs/CMakeLists.txt;5;add_test;/work/wt/integ/tests/system/inputs/CMakeLists.txt;0;")
add_test([=[system:inputs:demo:dry_run]=] "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ/inputs/demo.yaml" "--dry-run")
set_tests_properties([=[system:inputs:demo:dry_run]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/inputs/CMakeLists.txt;5;add_test;/work/wt/integ/tests/system/inputs/CMakeLists.txt;0;")
add_test([=[system:inputs:motor_units_ramp:dry_run]=] "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ/inputs/motor_units_ramp.yaml" "--dry-run")
set_tests_properties([=[system:inputs:motor_units_ramp:dry_run]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/inputs/CMakeLists.txt;5;add_test;/work/wt/integ/tests/system/inputs/CMakeLists.txt;0;")
add_test([=[system:inputs:shorten_motor_units:dry_run]=] "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ/inputs/shorten_motor_units.yaml" "--dry-run")
set_tests_properties([=[system:inputs:shorten_motor_units:dry_run]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/inputs/CMakeLists.txt;5;add_test;/work/wt/integ/tests/system/inputs/CMakeLists.txt;0;")
add_test([=[system:inputs:demo:np2]=] "/work/wt/integ/tests/support/mpirun.sh" "2" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ/inputs/demo.yaml" "--output" "/work/wt/integ/build2/tests/system/inputs/demo" "--overwrite")
set_tests_properties([=[system:inputs:demo:np2]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/inputs/CMakeLists.txt;7;add_test;/work/wt/integ/tests/system/inputs/CMakeLists.txt;0;")
