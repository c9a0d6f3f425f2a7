# phi_e solve: GMRES iterations and time per solve against 3D DOFs, per preconditioner.
add_executable(bench_phi_e phi_e_solve_bench.cpp)
target_link_libraries(bench_phi_e PRIVATE muscle_emg_core)
