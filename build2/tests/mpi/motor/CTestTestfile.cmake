# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/mpi/motor
# Build directory: /work/wt/integ/build2/tests/mpi/motor
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[test_motor_units_ranks:np1]=] "/work/wt/integ/tests/support/mpirun.sh" "1" "/work/wt/integ/build2/bin/test_motor_units_ranks")
set_tests_properties([=[test_motor_units_ranks:np1]=] PROPERTIES  LABELS "mpi" PROCESSORS "1" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/motor/CMakeLists.txt;2;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/motor/CMakeLists.txt;0;")
add_test([=[test_motor_units_ranks:np2]=] "/work/wt/integ/tests/support/mpirun.sh" "2" "/work/wt/integ/build2/bin/test_motor_units_ranks")
set_tests_properties([=[test_motor_units_ranks:np2]=] PROPERTIES  LABELS "mpi" PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/motor/CMakeLists.txt;2;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/motor/CMakeLists.txt;0;")
