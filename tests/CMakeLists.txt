# Tests mirror the layers: unit/<layer>/ (serial), mpi/ (run at 1 and 2 ranks), system/ (whole runs).
include(Catch)

# The MPI runner (PetscInitialize around Catch2, exit code reduced over ranks): compiled once.
add_library(muscle_emg_mpi_test_main STATIC support/mpi_test_main.cpp)
target_link_libraries(muscle_emg_mpi_test_main PUBLIC muscle_emg_core Catch2::Catch2)
add_library(muscle_emg_test_main STATIC support/serial_test_main.cpp)
target_link_libraries(muscle_emg_test_main PUBLIC muscle_emg_core Catch2::Catch2)

set(MUSCLE_EMG_MPIRUN ${CMAKE_CURRENT_SOURCE_DIR}/support/mpirun.sh)

# muscle_emg_unit_test(NAME SOURCES...): a serial Catch2 binary, one ctest per test case.
function(muscle_emg_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE muscle_emg_test_main)
  target_compile_definitions(${name} PRIVATE
    MUSCLE_EMG_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MUSCLE_EMG_BINARY_DIR="${CMAKE_BINARY_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES LABELS unit)
endfunction()

# muscle_emg_mpi_test(NAME SOURCES...): one ctest per rank count (1 and 2 ranks, and any
# listed in MUSCLE_EMG_EXTRA_RANKS of the caller).
function(muscle_emg_mpi_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE muscle_emg_mpi_test_main)
  target_compile_definitions(${name} PRIVATE
    MUSCLE_EMG_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MUSCLE_EMG_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set(ranks 1 2 ${MUSCLE_EMG_EXTRA_RANKS})
  foreach(np ${ranks})
    add_test(NAME ${name}:np${np} COMMAND ${MUSCLE_EMG_MPIRUN} ${np} $<TARGET_FILE:${name}>)
    set_tests_properties(${name}:np${np} PROPERTIES PROCESSORS ${np} LABELS mpi)
  endforeach()
endfunction()

# Every folder with a CMakeLists.txt under unit/, mpi/ and system/ adds its own tests, so that
# components add tests without touching a shared list.
foreach(kind unit mpi system)
  file(GLOB _dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
  foreach(dir ${_dirs})
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endforeach()
