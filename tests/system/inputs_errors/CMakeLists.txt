# The corpus of bad inputs (cases.txt), each run for real: exit status 2, one located message,
# nothing written, no hang. Every case on 1 rank; every third on 2 ranks (CI's time budget:
# mpirun's start-up is most of a case's cost).
foreach(np 1 2)
  set(_every 1)
  if(np EQUAL 2)
    set(_every 3)
  endif()
  add_test(NAME system:inputs_errors:np${np}
           COMMAND ${CMAKE_COMMAND} -E env CORPUS_EVERY=${_every} ${CMAKE_CURRENT_SOURCE_DIR}/corpus.sh
                   $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work_np${np} ${np})
  set_tests_properties(system:inputs_errors:np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 1500)
endforeach()
# --dry-run runs the same validation: every case is refused by it alike.
add_test(NAME system:inputs_errors:dry_run
         COMMAND ${CMAKE_COMMAND} -E env CORPUS_DRY_RUN=1 ${CMAKE_CURRENT_SOURCE_DIR}/corpus.sh
                 $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work_dry_run 1)
set_tests_properties(system:inputs_errors:dry_run PROPERTIES TIMEOUT 1500)
