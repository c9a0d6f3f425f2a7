# The cost of a user's cell model as a plugin: compiling it once, loading it from the cache.
add_executable(bench_plugin bench_plugin.cpp)
target_link_libraries(bench_plugin PRIVATE muscle_emg_core)
target_compile_definitions(bench_plugin PRIVATE MUSCLE_EMG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
