# The fiber solve's failures end to end: located step errors (exit 2), blow-up report (exit 1).
add_test(NAME system:fiber_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_fiber_errors.sh $<TARGET_FILE:muscle-emg>
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
# Saying when nothing happens: stimuli below threshold, heat block, no stimuli (1 and 2 ranks).
add_test(NAME system:fiber_warnings COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_fiber_warnings.sh $<TARGET_FILE:muscle-emg>
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/warnings)
set_tests_properties(system:fiber_warnings PROPERTIES PROCESSORS 2)
