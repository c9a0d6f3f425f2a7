# The dry-run's memory per rank against the measured peak (summary.json) at 1 and 2 ranks.
add_test(NAME system:estimate_memory_vs_peak
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_memory.sh $<TARGET_FILE:muscle-emg>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:estimate_memory_vs_peak PROPERTIES PROCESSORS 2)
# The dry-run's run-time range, init and output times, nodes and rank placement (no runs: fast).
add_test(NAME system:estimate_run_time COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_dry_run_time.sh
                                               $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR})
# The peak grows with the output steps; the dry-run covers it (two cheap demo runs, ~10 s).
add_test(NAME system:estimate_memory_growth
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_memory_growth.sh $<TARGET_FILE:muscle-emg>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/growth)
