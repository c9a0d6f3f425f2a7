# Runtime failures end the job with one message, never a hang: injected and real (full disk).
add_test(NAME system:runtime_failures COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_runtime_failures.sh
         $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:runtime_failures PROPERTIES PROCESSORS 2 TIMEOUT 400)
