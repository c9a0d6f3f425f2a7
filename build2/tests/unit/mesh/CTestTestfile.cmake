# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/unit/mesh
# Build directory: /work/wt/integ/build2/tests/unit/mesh
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/wt/integ/build2/tests/unit/mesh/test_decomposition_include-b12d07c.cmake")
