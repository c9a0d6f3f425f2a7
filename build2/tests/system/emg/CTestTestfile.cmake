# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/emg
# Build directory: /work/wt/integ/build2/tests/system/emg
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:emg_file_and_plot]=] "/work/wt/integ/tests/system/emg/test_emg.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/emg/work")
set_tests_properties([=[system:emg_file_and_plot]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/emg/CMakeLists.txt;3;add_test;/work/wt/integ/tests/system/emg/CMakeLists.txt;0;")
add_test([=[system:electrode_errors]=] "/work/wt/integ/tests/system/emg/test_electrode_errors.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/emg/work_errors")
set_tests_properties([=[system:electrode_errors]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/emg/CMakeLists.txt;9;add_test;/work/wt/integ/tests/system/emg/CMakeLists.txt;0;")
add_test([=[system:muap_single_firing]=] "/work/wt/integ/tests/system/emg/test_muap_single_firing.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/emg/work_muap")
set_tests_properties([=[system:muap_single_firing]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/emg/CMakeLists.txt;16;add_test;/work/wt/integ/tests/system/emg/CMakeLists.txt;0;")
