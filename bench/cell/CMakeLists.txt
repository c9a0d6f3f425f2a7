# The 0D Heun kernels on the paper's per-rank load: 10 fibers x 1481 nodes, one core.
add_executable(bench_cell bench_cell.cpp)
target_link_libraries(bench_cell PRIVATE muscle_emg_core)
