# muscle-emg: multi-scale simulation of skeletal muscle activation and EMG.
cmake_minimum_required(VERSION 3.25)
project(muscle-emg VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MUSCLE_EMG_NATIVE "Tune the hot kernels for this machine (-march=native)" ON)
option(MUSCLE_EMG_TESTS "Build the tests" ON)
option(MUSCLE_EMG_BENCH "Build the benchmarks" ON)
option(MUSCLE_EMG_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/test --sanitize)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# ---- dependencies: fail early with one readable list of what is missing ----
find_package(PkgConfig)
find_package(MPI COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 COMPONENTS C)
find_package(yaml-cpp 0.7 QUIET)
find_package(SUNDIALS 6.4 QUIET CONFIG COMPONENTS cvode nvecserial sunlinsoldense sunmatrixdense)
find_package(Catch2 2.13 QUIET)
find_package(nlohmann_json 3.10 QUIET)
find_package(CLI11 QUIET)
find_package(fmt QUIET)
find_package(LibXml2 2.9 QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PETSC IMPORTED_TARGET PETSc>=3.18)
endif()

set(_missing "")
if(NOT PkgConfig_FOUND)
  list(APPEND _missing "pkg-config (apt: pkg-config)")
endif()
if(NOT PETSC_FOUND)
  list(APPEND _missing "PETSc >= 3.18 (apt: petsc-dev)")
endif()
if(NOT MPI_FOUND)
  list(APPEND _missing "MPI (apt: libopenmpi-dev openmpi-bin)")
endif()
if(NOT HDF5_FOUND OR NOT HDF5_IS_PARALLEL)
  list(APPEND _missing "parallel HDF5 (apt: libhdf5-openmpi-dev)")
endif()
if(NOT yaml-cpp_FOUND)
  list(APPEND _missing "yaml-cpp >= 0.7 (apt: libyaml-cpp-dev)")
endif()
if(NOT SUNDIALS_FOUND)
  list(APPEND _missing "SUNDIALS >= 6.4 (apt: libsundials-dev)")
endif()
if(NOT nlohmann_json_FOUND)
  list(APPEND _missing "nlohmann-json (apt: nlohmann-json3-dev)")
endif()
if(NOT CLI11_FOUND)
  list(APPEND _missing "CLI11 (apt: libcli11-dev)")
endif()
if(NOT fmt_FOUND)
  list(APPEND _missing "fmt (apt: libfmt-dev)")
endif()
if(NOT LibXml2_FOUND)
  list(APPEND _missing "libxml2 >= 2.9, the CellML reader's XML parser (apt: libxml2-dev)")
endif()
if(MUSCLE_EMG_TESTS AND NOT Catch2_FOUND)
  list(APPEND _missing "Catch2 2.13 (apt: catch2)")
endif()
if(_missing)
  list(JOIN _missing "\n  " _list)
  message(FATAL_ERROR "muscle-emg: missing dependencies:\n  ${_list}\nRun ./scripts/setup to install them.")
endif()

# ---- sanitizers: every target (library, tests, tools) instrumented alike ----
if(MUSCLE_EMG_SANITIZE)
  # -fno-sanitize-recover: a UBSan finding fails the test instead of only printing.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- the library: one source list per layer (src/<layer>/CMakeLists.txt) ----
add_library(muscle_emg_core STATIC)
target_include_directories(muscle_emg_core PUBLIC ${CMAKE_SOURCE_DIR}/include)
# -Wno-restrict: GCC 12 false positive on std::string appends (GCC bug 105651).
target_compile_options(muscle_emg_core PRIVATE -Wall -Wextra -Wpedantic -Wno-restrict)
target_link_libraries(muscle_emg_core PUBLIC
  PkgConfig::PETSC MPI::MPI_CXX MPI::MPI_C hdf5::hdf5 yaml-cpp
  nlohmann_json::nlohmann_json CLI11::CLI11 fmt::fmt)
target_compile_definitions(muscle_emg_core PUBLIC
  MUSCLE_EMG_VERSION="${PROJECT_VERSION}" H5_USE_110_API)

# Flags for the vectorized hot kernels (0D cells, 1D tridiagonal sweeps).
set(MUSCLE_EMG_KERNEL_FLAGS -O3 -ffast-math -fopenmp-simd -fno-math-errno)
if(MUSCLE_EMG_NATIVE)
  list(APPEND MUSCLE_EMG_KERNEL_FLAGS -march=native)
endif()

# muscle_emg_source_flags(FILE FLAGS...): compile options of one source of muscle_emg_core.
# Source properties are per directory: TARGET_DIRECTORY puts them where muscle_emg_core lives
# (without it they are silently dropped). Files given the kernel flags are listed in
# kernel_sources.txt, which tests/system/build checks against compile_commands.json.
function(muscle_emg_source_flags file)
  get_filename_component(_path ${file} ABSOLUTE)
  set_source_files_properties(${_path} TARGET_DIRECTORY muscle_emg_core PROPERTIES COMPILE_OPTIONS "${ARGN}")
  list(JOIN ARGN " " _flags)
  set_property(GLOBAL APPEND PROPERTY MUSCLE_EMG_FLAGGED_SOURCES "${_path}|${_flags}")
endfunction()
function(muscle_emg_kernel_source file)
  muscle_emg_source_flags(${file} ${MUSCLE_EMG_KERNEL_FLAGS})
endfunction()

foreach(layer util scenario mesh cell fiber volume motor io app)
  add_subdirectory(src/${layer})
endforeach()

get_property(_flagged GLOBAL PROPERTY MUSCLE_EMG_FLAGGED_SOURCES)
list(JOIN _flagged "\n" _flagged_text)
file(WRITE ${CMAKE_BINARY_DIR}/flagged_sources.txt "${_flagged_text}\n")

add_executable(muscle-emg src/main.cpp)
target_link_libraries(muscle-emg PRIVATE muscle_emg_core)

if(MUSCLE_EMG_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MUSCLE_EMG_BENCH)
  add_subdirectory(bench)
endif()
