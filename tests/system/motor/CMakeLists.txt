# Motor units end to end: the ground truth of a run is the same on 1 and 2 ranks (split across
# and along the fibers), consistent when read independently (h5py), and the raster script draws it.
add_test(NAME system:motor_units_ground_truth
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_motor_output.sh $<TARGET_FILE:muscle-emg>
                 ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:motor_units_ground_truth PROPERTIES PROCESSORS 2)
