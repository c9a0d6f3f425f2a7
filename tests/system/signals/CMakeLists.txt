# Stop signals at any moment: during start-up (every phase, by fault injection), twice, inside a
# checkpoint and during a restart's start-up, at 1 and 2 ranks; then the resume completes.
add_test(NAME system:signals COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_signals.sh $<TARGET_FILE:muscle-emg>
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:signals PROPERTIES PROCESSORS 2 TIMEOUT 600)
