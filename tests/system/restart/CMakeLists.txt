# Checkpoint/restart end to end: signals, kill -9 at any moment, restarts on the same and on
# another rank count, refused restarts and reruns.
add_test(NAME system:restart COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.sh $<TARGET_FILE:muscle-emg>
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:restart PROPERTIES PROCESSORS 2 TIMEOUT 600)
