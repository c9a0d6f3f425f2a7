# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/regression
# Build directory: /work/wt/integ/build2/tests/system/regression
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:regression:demo:np1]=] "/work/wt/integ/tests/system/regression/test_regression.sh" "demo" "1" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/regression/demo_np1")
set_tests_properties([=[system:regression:demo:np1]=] PROPERTIES  FIXTURES_SETUP "regression_runs" LABELS "regression" PROCESSORS "1" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/regression/CMakeLists.txt;8;add_test;/work/wt/integ/tests/system/regression/CMakeLists.txt;0;")
add_test([=[system:regression:demo:np2]=] "/work/wt/integ/tests/system/regression/test_regression.sh" "demo" "2" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/regression/demo_np2")
set_tests_properties([=[system:regression:demo:np2]=] PROPERTIES  LABELS "regression" PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/regression/CMakeLists.txt;8;add_test;/work/wt/integ/tests/system/regression/CMakeLists.txt;0;")
add_test([=[system:regression:motor_units_ramp:np1]=] "/work/wt/integ/tests/system/regression/test_regression.sh" "motor_units_ramp" "1" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/regression/motor_units_ramp_np1")
set_tests_properties([=[system:regression:motor_units_ramp:np1]=] PROPERTIES  FIXTURES_SETUP "regression_runs" LABELS "regression" PROCESSORS "1" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/regression/CMakeLists.txt;8;add_test;/work/wt/integ/tests/system/regression/CMakeLists.txt;0;")
add_test([=[system:regression:motor_units_ramp:np2]=] "/work/wt/integ/tests/system/regression/test_regression.sh" "motor_units_ramp" "2" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/regression/motor_units_ramp_np2")
set_tests_properties([=[system:regression:motor_units_ramp:np2]=] PROPERTIES  LABELS "regression" PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/regression/CMakeLists.txt;8;add_test;/work/wt/integ/tests/system/regression/CMakeLists.txt;0;")
add_test([=[system:regression:motor_units_ramp_one_element:np1]=] "/work/wt/integ/tests/system/regression/test_regression.sh" "motor_units_ramp_one_element" "1" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/regression/motor_units_ramp_one_element_np1")
set_tests_properties([=[system:regression:motor_units_ramp_one_element:np1]=] PROPERTIES  LABELS "regression" PROCESSORS "1" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/regression/CMakeLists.txt;8;add_test;/work/wt/integ/tests/system/regression/CMakeLists.txt;0;")
add_test([=[system:regression:motor_units_ramp_one_element:np2]=] "/work/wt/integ/tests/system/regression/test_regression.sh" "motor_units_ramp_one_element" "2" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/regression/motor_units_ramp_one_element_np2")
set_tests_properties([=[system:regression:motor_units_ramp_one_element:np2]=] PROPERTIES  LABELS "regression" PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/regression/CMakeLists.txt;8;add_test;/work/wt/integ/tests/system/regression/CMakeLists.txt;0;")
add_test([=[system:regression:biceps_paper_dry_run]=] "/work/wt/integ/tests/system/regression/test_regression.sh" "biceps_paper_dry_run" "1" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/regression/biceps_paper_dry_run")
set_tests_properties([=[system:regression:biceps_paper_dry_run]=] PROPERTIES  LABELS "regression" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/regression/CMakeLists.txt;17;add_test;/work/wt/integ/tests/system/regression/CMakeLists.txt;0;")
