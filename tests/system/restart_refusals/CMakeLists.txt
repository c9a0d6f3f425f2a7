# A restart never damages what exists: every refusal is one located message, exit 2, and every
# file of the run byte-identical to before (hashes compared).
add_test(NAME system:restart_refusals COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_restart_refusals.sh
         $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:restart_refusals PROPERTIES TIMEOUT 300)
