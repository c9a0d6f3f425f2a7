# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/inputs_errors
# Build directory: /work/wt/integ/build2/tests/system/inputs_errors
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:inputs_errors:np1]=] "/usr/bin/cmake" "-E" "env" "CORPUS_EVERY=1" "/work/wt/integ/tests/system/inputs_errors/corpus.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/inputs_errors/work_np1" "1")
set_tests_properties([=[system:inputs_errors:np1]=] PROPERTIES  PROCESSORS "1" TIMEOUT "1500" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/inputs_errors/CMakeLists.txt;9;add_test;/work/wt/integ/tests/system/inputs_errors/CMakeLists.txt;0;")
add_test([=[system:inputs_errors:np2]=] "/usr/bin/cmake" "-E" "env" "CORPUS_EVERY=3" "/work/wt/integ/tests/system/inputs_errors/corpus.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/inputs_errors/work_np2" "2")
set_tests_properties([=[system:inputs_errors:np2]=] PROPERTIES  PROCESSORS "2" TIMEOUT "1500" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/inputs_errors/CMakeLists.txt;9;add_test;/work/wt/integ/tests/system/inputs_errors/CMakeLists.txt;0;")
add_test([=[system:inputs_errors:dry_run]=] "/usr/bin/cmake" "-E" "env" "CORPUS_DRY_RUN=1" "/work/wt/integ/tests/system/inputs_errors/corpus.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/inputs_errors/work_dry_run" "1")
set_tests_properties([=[system:inputs_errors:dry_run]=] PROPERTIES  TIMEOUT "1500" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/inputs_errors/CMakeLists.txt;15;add_test;/work/wt/integ/tests/system/inputs_errors/CMakeLists.txt;0;")
