# The 0D Heun kernels on the paper's per-rank load: 10 fibers x 1481 nodes, one core.
add_executable(bench_cell bench_cell.cpp)
target_link_libraries(bench_cell PRIVATE muscle_emg_core)

# The generated kernels against scalar loops and the hand-written HH kernel. The HH kernel
# generated without exponential merging is compiled here (kernel flags) for the comparison.
set(_unmerged ${CMAKE_CURRENT_BINARY_DIR}/hodgkin_huxley_1952_unmerged.cpp)
add_custom_command(OUTPUT ${_unmerged}
  COMMAND muscle-emg-cellml-codegen ${CMAKE_SOURCE_DIR}/inputs/models/hodgkin_huxley_1952_muscle_emg.cellml
          ${_unmerged} --name hodgkin_huxley_1952_unmerged --stimulus membrane/i_Stim
          --entry-point bench_hodgkin_huxley_1952_unmerged --no-merge-exponentials
  DEPENDS muscle-emg-cellml-codegen ${CMAKE_SOURCE_DIR}/inputs/models/hodgkin_huxley_1952_muscle_emg.cellml
  COMMENT "Generating the unmerged HH kernel for bench_cell_kernels")
add_executable(bench_cell_kernels bench_cell_kernels.cpp ${_unmerged})
set_source_files_properties(${_unmerged} PROPERTIES COMPILE_OPTIONS "${MUSCLE_EMG_KERNEL_FLAGS}")
target_link_libraries(bench_cell_kernels PRIVATE muscle_emg_core)
