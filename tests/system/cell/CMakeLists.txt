# The cell model as a parameter, end to end: --single-cell (Heun against CVODE on the same rhs,
# the CSV and its plot; CVODE cells on a small fiber), output.states and probe states, the checkpoint's states by name and its
# cell-model record (a restart with another model is refused), cell.* input errors.
add_test(NAME system:cell_single_cell COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_single_cell.sh
         $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/single)
add_test(NAME system:cell_states_and_checkpoint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cell_states.sh
         $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/states)
# Shorten 2007 (slow twitch) on fibers with motor units, EMG and force.h5: fibers fire, 1 and 2
# ranks agree, a restart continues bit for bit (inputs/shorten_motor_units.yaml, made small).
add_test(NAME system:cell_shorten_fibers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_shorten_fibers.sh
         $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/shorten)
