# CMake generated Testfile for 
# Source directory: /work/wt/integ
# Build directory: /work/wt/integ/build2
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("src/util")
subdirs("src/scenario")
subdirs("src/mesh")
subdirs("src/cell")
subdirs("src/fiber")
subdirs("src/volume")
subdirs("src/motor")
subdirs("src/io")
subdirs("src/app")
subdirs("tests")
subdirs("bench")
