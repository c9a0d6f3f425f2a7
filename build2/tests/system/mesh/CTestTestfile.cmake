# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/mesh
# Build directory: /work/wt/integ/build2/tests/system/mesh
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:mesh_files_and_small_muscles]=] "/work/wt/integ/tests/system/mesh/test_mesh.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/mesh/work")
set_tests_properties([=[system:mesh_files_and_small_muscles]=] PROPERTIES  PROCESSORS "2" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/mesh/CMakeLists.txt;5;add_test;/work/wt/integ/tests/system/mesh/CMakeLists.txt;0;")
add_test([=[system:paper_table1_dry_run]=] "/work/wt/integ/tests/system/mesh/test_paper_rows.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ")
set_tests_properties([=[system:paper_table1_dry_run]=] PROPERTIES  _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/mesh/CMakeLists.txt;9;add_test;/work/wt/integ/tests/system/mesh/CMakeLists.txt;0;")
