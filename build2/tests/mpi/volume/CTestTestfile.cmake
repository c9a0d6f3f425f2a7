# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/mpi/volume
# Build directory: /work/wt/integ/build2/tests/mpi/volume
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[mpi_volume:np1]=] "/work/wt/integ/tests/support/mpirun.sh" "1" "/work/wt/integ/build2/bin/mpi_volume")
set_tests_properties([=[mpi_volume:np1]=] PROPERTIES  LABELS "mpi" PROCESSORS "1" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/volume/CMakeLists.txt;3;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/volume/CMakeLists.txt;0;")
add_test([=[mpi_volume:np2]=] "/work/wt/integ/tests/support/mpirun.sh" "2" "/work/wt/integ/build2/bin/mpi_volume")
set_tests_properties([=[mpi_volume:np2]=] PROPERTIES  LABELS "mpi" PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/volume/CMakeLists.txt;3;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/volume/CMakeLists.txt;0;")
add_test([=[mpi_lead_fields:np1]=] "/work/wt/integ/tests/support/mpirun.sh" "1" "/work/wt/integ/build2/bin/mpi_lead_fields")
set_tests_properties([=[mpi_lead_fields:np1]=] PROPERTIES  LABELS "mpi" PROCESSORS "1" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/volume/CMakeLists.txt;5;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/volume/CMakeLists.txt;0;")
add_test([=[mpi_lead_fields:np2]=] "/work/wt/integ/tests/support/mpirun.sh" "2" "/work/wt/integ/build2/bin/mpi_lead_fields")
set_tests_properties([=[mpi_lead_fields:np2]=] PROPERTIES  LABELS "mpi" PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/volume/CMakeLists.txt;5;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/volume/CMakeLists.txt;0;")
