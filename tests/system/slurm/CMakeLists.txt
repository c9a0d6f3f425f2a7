# SLURM end to end on a private single-node SLURM (slurm-wlm + munge in a temporary folder):
# a job cancelled mid-run checkpoints, its resume job finishes, the EMG equals an uninterrupted
# run's. Skipped (exit 77, with a message) only where SLURM cannot start (not installed, not root).
add_test(NAME system:slurm_cancel_and_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.sh $<TARGET_FILE:muscle-emg>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
# PROCESSORS 2: the private SLURM's jobs take 2 ranks (ctest -j2 runs nothing beside it).
set_tests_properties(system:slurm_cancel_and_resume PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2 TIMEOUT 900)
