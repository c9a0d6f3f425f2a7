# Output end to end: the same scenario on 1 and 2 ranks writes the same content, and an
# independent reader (meshio, h5py) sees the right counts, topology and fields.
add_test(NAME system:output_ranks_and_readers
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_output.sh $<TARGET_FILE:muscle-emg>
                 ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:output_ranks_and_readers PROPERTIES PROCESSORS 2)
