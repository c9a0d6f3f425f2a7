# Motor-layer set-up at the paper's size: the pool for 523 x 523 fibers and the spike trains.
add_executable(bench_motor bench_motor.cpp)
target_link_libraries(bench_motor PRIVATE muscle_emg_core)
