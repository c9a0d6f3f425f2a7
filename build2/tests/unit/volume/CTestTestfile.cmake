# CMake generated Testfile for 
# Source directory: /work/wt/integ/tests/unit/volume
# Build directory: /work/wt/integ/build2/tests/unit/volume
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/wt/integ/build2/tests/unit/volume/unit_volume_include-b12d07c.cmake")
