# CMake generated Testfile for 
# Source directory: /work/wt/integ/bench
# Build directory: /work/wt/integ/build2/bench
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("cell")
subdirs("fiber")
subdirs("motor")
subdirs("plugin")
subdirs("volume")
