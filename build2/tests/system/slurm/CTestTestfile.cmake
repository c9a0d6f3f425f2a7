# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/slurm
# Build directory: /work/wt/integ/build2/tests/system/slurm
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:slurm_cancel_and_resume]=] "/work/wt/integ/tests/system/slurm/test_slurm.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/slurm/work")
set_tests_properties([=[system:slurm_cancel_and_resume]=] PROPERTIES  PROCESSORS "2" SKIP_RETURN_CODE "77" TIMEOUT "900" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/slurm/CMakeLists.txt;4;add_test;/work/wt/integ/tests/system/slurm/CMakeLists.txt;0;")
