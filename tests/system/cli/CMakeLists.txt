# The command line and bad input, end to end: exit codes, messages, nothing written.
add_test(NAME system:cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:muscle-emg>
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
# docs/scenario.md carries the generated key table: it must match the declarations.
add_test(NAME system:docs_scenario_reference COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_docs_reference.sh
         $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR}/docs/scenario.md)
