# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/mpi/mesh
# Build directory: /work/wt/integ/build2/tests/mpi/mesh
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[test_muscle_mesh_mpi:np1]=] "/work/wt/integ/tests/support/mpirun.sh" "1" "/work/wt/integ/build2/bin/test_muscle_mesh_mpi")
set_tests_properties([=[test_muscle_mesh_mpi:np1]=] PROPERTIES  LABELS "mpi" PROCESSORS "1" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;2;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;0;")
add_test([=[test_muscle_mesh_mpi:np2]=] "/work/wt/integ/tests/support/mpirun.sh" "2" "/work/wt/integ/build2/bin/test_muscle_mesh_mpi")
set_tests_properties([=[test_muscle_mesh_mpi:np2]=] PROPERTIES  LABELS "mpi" PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;2;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;0;")
add_test([=[test_muscle_mesh_mpi:np3]=] "/work/wt/integ/tests/support/mpirun.sh" "3" "/work/wt/integ/build2/bin/test_muscle_mesh_mpi")
set_tests_properties([=[test_muscle_mesh_mpi:np3]=] PROPERTIES  LABELS "mpi" PROCESSORS "3" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;2;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;0;")
add_test([=[test_muscle_mesh_mpi:np4]=] "/work/wt/integ/tests/support/mpirun.sh" "4" "/work/wt/integ/build2/bin/test_muscle_mesh_mpi")
set_tests_properties([=[test_muscle_mesh_mpi:np4]=] PROPERTIES  LABELS "mpi" PROCESSORS "4" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;2;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;0;")
add_test([=[test_mesh_file_mpi:np1]=] "/work/wt/integ/tests/support/mpirun.sh" "1" "/work/wt/integ/build2/bin/test_mesh_file_mpi")
set_tests_properties([=[test_mesh_file_mpi:np1]=] PROPERTIES  LABELS "mpi" PROCESSORS "1" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;3;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;0;")
add_test([=[test_mesh_file_mpi:np2]=] "/work/wt/integ/tests/support/mpirun.sh" "2" "/work/wt/integ/build2/bin/test_mesh_file_mpi")
set_tests_properties([=[test_mesh_file_mpi:np2]=] PROPERTIES  LABELS "mpi" PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;3;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;0;")
add_test([=[test_mesh_file_mpi:np3]=] "/work/wt/integ/tests/support/mpirun.sh" "3" "/work/wt/integ/build2/bin/test_mesh_file_mpi")
set_tests_properties([=[test_mesh_file_mpi:np3]=] PROPERTIES  LABELS "mpi" PROCESSORS "3" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;3;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;0;")
add_test([=[test_mesh_file_mpi:np4]=] "/work/wt/integ/tests/support/mpirun.sh" "4" "/work/wt/integ/build2/bin/test_mesh_file_mpi")
set_tests_properties([=[test_mesh_file_mpi:np4]=] PROPERTIES  LABELS "mpi" PROCESSORS "4" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;3;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;0;")
add_test([=[test_mesh_reads:np1]=] "/work/wt/integ/tests/support/mpirun.sh" "1" "/work/wt/integ/build2/bin/test_mesh_reads")
set_tests_properties([=[test_mesh_reads:np1]=] PROPERTIES  LABELS "mpi" PROCESSORS "1" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;6;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;0;")
add_test([=[test_mesh_reads:np2]=] "/work/wt/integ/tests/support/mpirun.sh" "2" "/work/wt/integ/build2/bin/test_mesh_reads")
set_tests_properties([=[test_mesh_reads:np2]=] PROPERTIES  LABELS "mpi" PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;6;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;0;")
add_test([=[test_mesh_reads:np8]=] "/work/wt/integ/tests/support/mpirun.sh" "8" "/work/wt/integ/build2/bin/test_mesh_reads")
set_tests_properties([=[test_mesh_reads:np8]=] PROPERTIES  LABELS "mpi" PROCESSORS "8" _BACKTRACE_TRIPLES "/work/wt/integ/tests/CMakeLists.txt;30;add_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;6;muscle_emg_mpi_test;/work/wt/integ/tests/mpi/mesh/CMakeLists.txt;0;")
