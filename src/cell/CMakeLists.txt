# Sources of the cell layer: the 0D membrane models.
target_sources(muscle_emg_core PRIVATE
  hodgkin_huxley_1952.cpp
  hodgkin_huxley_1952_reference.cpp)
# The Heun kernel is hot: vector flags. The reference form is the scalar baseline: no vectorizing.
muscle_emg_kernel_source(hodgkin_huxley_1952.cpp)
muscle_emg_source_flags(hodgkin_huxley_1952_reference.cpp -fno-tree-vectorize)

# User models as plugins (cell_kernel_plugin.cpp): the compiler, kernel flags and ABI header
# are recorded at configure time in a generated header.
target_sources(muscle_emg_core PRIVATE cell_kernel_plugin.cpp)
set(_abi_header ${CMAKE_SOURCE_DIR}/include/muscle_emg/cell/cell_kernel_abi.h)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_abi_header})
file(READ ${_abi_header} MUSCLE_EMG_CELL_KERNEL_ABI_TEXT)
set(_plugin_flags ${MUSCLE_EMG_KERNEL_FLAGS} -fPIC ${CMAKE_CXX${CMAKE_CXX_STANDARD}_STANDARD_COMPILE_OPTION})
list(JOIN _plugin_flags "\", \"" MUSCLE_EMG_PLUGIN_COMPILE_FLAGS)
set(MUSCLE_EMG_PLUGIN_COMPILE_FLAGS "\"${MUSCLE_EMG_PLUGIN_COMPILE_FLAGS}\"")
set(MUSCLE_EMG_PLUGIN_LINK_FLAGS "\"-shared\", \"-fPIC\"")
configure_file(cell_kernel_plugin_config.hpp.in ${CMAKE_BINARY_DIR}/generated/cell_kernel_plugin_config.hpp @ONLY)
target_include_directories(muscle_emg_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(muscle_emg_core PUBLIC ${CMAKE_DL_LIBS})
