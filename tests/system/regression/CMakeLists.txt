# One regression test per example scenario of inputs/: a few key outputs (firings, conduction
# velocity, EMG peak-to-peak, solver iterations, the dry-run's sizes) against stored values with
# stated tolerances (expected.json), so that a change of results is seen.
foreach(name demo motor_units_ramp biceps_paper_dry_run)
  add_test(NAME system:regression:${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_regression.sh ${name} $<TARGET_FILE:muscle-emg>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(system:regression:${name} PROPERTIES PROCESSORS 2 LABELS regression)
endforeach()
