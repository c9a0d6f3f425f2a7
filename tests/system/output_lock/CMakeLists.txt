# One run per output directory (a lock held for the whole run), and output paths checked before
# anything is written: refusals leave every file of a running or finished run byte-identical.
add_test(NAME system:output_lock COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_output_lock.sh $<TARGET_FILE:muscle-emg>
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:output_lock PROPERTIES PROCESSORS 2 TIMEOUT 400)
