# CMake generated Testfile for 
# Source directory: /work/wt/integ/bench/motor
# Build directory: /work/wt/integ/build2/bench/motor
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
