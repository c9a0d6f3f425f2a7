# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/system/paraview
# Build directory: /work/wt/integ/build2/tests/system/paraview
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[system:paraview_reads_output]=] "/work/wt/integ/tests/system/paraview/test_paraview.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/paraview/work")
set_tests_properties([=[system:paraview_reads_output]=] PROPERTIES  PROCESSORS "2" SKIP_RETURN_CODE "77" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/paraview/CMakeLists.txt;3;add_test;/work/wt/integ/tests/system/paraview/CMakeLists.txt;0;")
add_test([=[system:paraview_view_demo]=] "/work/wt/integ/tests/system/paraview/test_view.sh" "/work/wt/integ/build2/bin/muscle-emg" "/work/wt/integ" "/work/wt/integ/build2/tests/system/paraview/view")
set_tests_properties([=[system:paraview_view_demo]=] PROPERTIES  PROCESSORS "2" SKIP_RETURN_CODE "77" _BACKTRACE_TRIPLES "/work/wt/integ/tests/system/paraview/CMakeLists.txt;10;add_test;/work/wt/integ/tests/system/paraview/CMakeLists.txt;0;")
