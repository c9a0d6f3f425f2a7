# The build itself: per-source compile flags (the hot kernels' vector flags) reach the compiler.
add_test(NAME system:build:source_flags
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_source_flags.py ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR})
