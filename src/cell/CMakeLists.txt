# Sources of the cell layer: the 0D membrane models, the interface the other layers see them by
# (CellModel, cell.* keys), the built-in models' registry and a single cell on its own.
target_sources(muscle_emg_core PRIVATE
  cell_model.cpp
  cell_model_keys.cpp
  cvode_cell_integrator.cpp
  hodgkin_huxley_1952.cpp
  hodgkin_huxley_1952_kernel.cpp
  hodgkin_huxley_1952_reference.cpp
  shipped_cell_kernels.cpp
  single_cell.cpp)
# The Heun kernel is hot: vector flags. The reference form is the scalar baseline: no vectorizing.
muscle_emg_kernel_source(hodgkin_huxley_1952.cpp)
muscle_emg_source_flags(hodgkin_huxley_1952_reference.cpp -fno-tree-vectorize)

# The CellML reader and code generator: a library of its own (with its own copy of util/error),
# so that the build-time generator does not depend on muscle_emg_core, whose shipped models it
# generates.
add_library(muscle_emg_cellml STATIC
  cellml_model.cpp
  cellml_codegen.cpp
  sha256.cpp
  ${CMAKE_SOURCE_DIR}/src/util/error.cpp)
target_include_directories(muscle_emg_cellml PUBLIC ${CMAKE_SOURCE_DIR}/include)
# PRIVATE: no header of the project includes libxml2's, so its include path stays off every
# other compile line (and ccache keeps hitting for the rest of the project).
target_link_libraries(muscle_emg_cellml PRIVATE LibXml2::LibXml2)
target_compile_options(muscle_emg_cellml PRIVATE -Wall -Wextra -Wpedantic -Wno-restrict)
add_executable(muscle-emg-cellml-codegen cellml_codegen_main.cpp)
target_link_libraries(muscle-emg-cellml-codegen PRIVATE muscle_emg_cellml)
target_link_libraries(muscle_emg_core PUBLIC muscle_emg_cellml)

# The shipped models (inputs/models/): generated at build time, each compiled as two translation
# units: the Heun kernel and outputs with the kernel flags, the reference rhs and the table at
# -O2 without vectorizing (the scalar baseline of bench/cell, the rhs CVODE integrates).
set(_generated ${CMAKE_BINARY_DIR}/generated/cell)
set(_shipped_list "")
function(muscle_emg_shipped_cell_model name file)
  set(_inc ${_generated}/${name}.inc)
  add_custom_command(OUTPUT ${_inc}
    COMMAND muscle-emg-cellml-codegen ${CMAKE_SOURCE_DIR}/inputs/models/${file} ${_inc}
            --name ${name} --entry-point muscle_emg_cell_kernel_${name} ${ARGN}
    DEPENDS muscle-emg-cellml-codegen ${CMAKE_SOURCE_DIR}/inputs/models/${file}
    COMMENT "Generating the cell kernel ${name} from inputs/models/${file}")
  file(CONFIGURE OUTPUT ${_generated}/${name}_kernel.cpp
       CONTENT "#define MUSCLE_EMG_CELL_PART_KERNEL\n#include \"${name}.inc\"\n")
  file(CONFIGURE OUTPUT ${_generated}/${name}_reference.cpp
       CONTENT "#define MUSCLE_EMG_CELL_PART_REFERENCE\n#include \"${name}.inc\"\n")
  target_sources(muscle_emg_core PRIVATE ${_generated}/${name}_kernel.cpp ${_generated}/${name}_reference.cpp)
  muscle_emg_kernel_source(${_generated}/${name}_kernel.cpp)
  muscle_emg_source_flags(${_generated}/${name}_reference.cpp -O2 -fno-tree-vectorize)
  # The custom command's output is visible only to targets of this folder: a target here orders
  # the generation before muscle_emg_core; the compiler's dependency files track the includes.
  add_custom_target(muscle_emg_generate_${name} DEPENDS ${_inc})
  add_dependencies(muscle_emg_core muscle_emg_generate_${name})
  set(_shipped_list "${_shipped_list}MUSCLE_EMG_SHIPPED_CELL_MODEL(${name})\n" PARENT_SCOPE)
endfunction()
# hodgkin_huxley_1952: PMR's equations with beta_n's sign corrected, in the form of the former hand-written kernel (temperature factor, offsets;
# see inputs/models/README.md); hodgkin_huxley_1952_pmr: PMR's file as published.
muscle_emg_shipped_cell_model(hodgkin_huxley_1952 hodgkin_huxley_1952_muscle_emg.cellml --stimulus membrane/i_Stim)
muscle_emg_shipped_cell_model(hodgkin_huxley_1952_pmr hodgkin_huxley_1952.cellml --stimulus membrane/i_Stim)
muscle_emg_shipped_cell_model(shorten_2007 shorten_ocallaghan_davidson_soboleva_2007.cellml
  --stimulus wal_environment/I_HH --vm wal_environment/vS)
muscle_emg_shipped_cell_model(shorten_2007_slow_twitch new_slow_TK_2014_12_08.cellml
  --stimulus wal_environment/I_HH --vm wal_environment/vS --output razumova/stress)
file(CONFIGURE OUTPUT ${_generated}/shipped_cell_models.inc CONTENT "${_shipped_list}")
set_source_files_properties(shipped_cell_kernels.cpp TARGET_DIRECTORY muscle_emg_core
  PROPERTIES INCLUDE_DIRECTORIES ${_generated})
# CVODE integrates single cells (cell.integrator: cvode).
target_link_libraries(muscle_emg_core PUBLIC
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense)
# User models as plugins (cell_kernel_plugin.cpp): the compiler, kernel flags and ABI header
# are recorded at configure time in a generated header.
target_sources(muscle_emg_core PRIVATE cell_kernel_plugin.cpp)
set(_abi_header ${CMAKE_SOURCE_DIR}/include/muscle_emg/cell/cell_kernel_abi.h)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_abi_header})
file(READ ${_abi_header} MUSCLE_EMG_CELL_KERNEL_ABI_TEXT)
set(_math_header ${CMAKE_SOURCE_DIR}/include/muscle_emg/cell/cell_kernel_math.hpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_math_header})
file(READ ${_math_header} MUSCLE_EMG_CELL_KERNEL_MATH_TEXT)
set(_plugin_flags ${MUSCLE_EMG_KERNEL_FLAGS} -fPIC ${CMAKE_CXX${CMAKE_CXX_STANDARD}_STANDARD_COMPILE_OPTION})
list(JOIN _plugin_flags "\", \"" MUSCLE_EMG_PLUGIN_COMPILE_FLAGS)
set(MUSCLE_EMG_PLUGIN_COMPILE_FLAGS "\"${MUSCLE_EMG_PLUGIN_COMPILE_FLAGS}\"")
set(MUSCLE_EMG_PLUGIN_LINK_FLAGS "\"-shared\", \"-fPIC\"")
configure_file(cell_kernel_plugin_config.hpp.in ${CMAKE_BINARY_DIR}/generated/cell_kernel_plugin_config.hpp @ONLY)
target_include_directories(muscle_emg_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(muscle_emg_core PUBLIC ${CMAKE_DL_LIBS})
