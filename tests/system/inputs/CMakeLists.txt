# Scenarios in inputs/ double as smoke tests: each validates (--dry-run), and the demo runs on 2 ranks.
file(GLOB _inputs ${CMAKE_SOURCE_DIR}/inputs/*.yaml)
foreach(input ${_inputs})
  get_filename_component(name ${input} NAME_WE)
  add_test(NAME system:inputs:${name}:dry_run COMMAND $<TARGET_FILE:muscle-emg> ${input} --dry-run)
endforeach()
add_test(NAME system:inputs:demo:np2
         COMMAND ${CMAKE_SOURCE_DIR}/tests/support/mpirun.sh 2 $<TARGET_FILE:muscle-emg>
                 ${CMAKE_SOURCE_DIR}/inputs/demo.yaml --output ${CMAKE_CURRENT_BINARY_DIR}/demo --overwrite)
set_tests_properties(system:inputs:demo:np2 PROPERTIES PROCESSORS 2)
