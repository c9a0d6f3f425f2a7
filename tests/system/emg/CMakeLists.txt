# emg.h5 end to end: the demo (shortened) on 2 ranks; datasets consistent with each other and
# with phi_e in volume.h5 interpolated independently at the electrodes; plot_emg.py draws it.
add_test(NAME system:emg_file_and_plot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_emg.sh $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:emg_file_and_plot PROPERTIES PROCESSORS 2)

# Electrodes outside the mesh: located errors in --dry-run and real runs (1, 2 ranks), nothing written.
add_test(NAME system:electrode_errors
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_electrode_errors.sh $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work_errors)
set_tests_properties(system:electrode_errors PROPERTIES PROCESSORS 2)

# A MUAP template (spike-triggered average, scripts/emg_outputs.py) equals its unit's response to a
# single firing within the other units' interference (three small runs on 2 ranks, firings from CSV).
add_test(NAME system:muap_single_firing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_muap_single_firing.sh $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work_muap)
set_tests_properties(system:muap_single_firing PROPERTIES PROCESSORS 2)

# Each unit's own signal (electrodes.per_unit): the units sum to phi_e at 1 and 2 ranks, and a unit
# fired alone equals its signal in a mixed run (three small runs, firings from CSV).
add_test(NAME system:per_unit_signals
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_per_unit.sh $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work_per_unit)
set_tests_properties(system:per_unit_signals PROPERTIES PROCESSORS 2)

# The conduction velocity from the grid's channels along the fibers (plot_emg.py) within 5 % of the
# fibers' own (two probes): one unit firing once on an 8 cm muscle.
add_test(NAME system:emg_conduction_velocity
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cv.sh $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work_cv)
set_tests_properties(system:emg_conduction_velocity PROPERTIES PROCESSORS 2)
