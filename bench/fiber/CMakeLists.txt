# Fiber benchmark: ours against a scalar build of the same kernels (in-process) and NEURON
# (bench/fiber/run.sh drives both).
add_executable(bench_fiber bench_fiber.cpp scalar_baseline.cpp)
target_link_libraries(bench_fiber PRIVATE muscle_emg_core)
set_source_files_properties(scalar_baseline.cpp PROPERTIES COMPILE_OPTIONS "-O2;-fno-tree-vectorize")
