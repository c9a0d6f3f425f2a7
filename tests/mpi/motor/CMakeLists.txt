# The motor layer on 1 and 2 ranks: the same pool, firings and junctions whatever the ranks.
muscle_emg_mpi_test(test_motor_units_ranks test_motor_units_ranks.cpp)
