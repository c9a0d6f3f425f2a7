# The 3D solve in parallel: symmetry, rank-count independence, Vm transfer and electrodes
# with ghost contributions.
muscle_emg_mpi_test(mpi_volume volume_parallel_test.cpp)
# Lead-field electrode samples against the full phi_e solve (cuboid with layers, spindle).
muscle_emg_mpi_test(mpi_lead_fields lead_field_test.cpp)
