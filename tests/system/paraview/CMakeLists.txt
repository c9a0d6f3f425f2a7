# ParaView's own XDMF reader opens what the demo writes (skipped where pvpython is not installed:
# apt-get install --no-install-recommends paraview python3-paraview).
add_test(NAME system:paraview_reads_output
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_paraview.sh $<TARGET_FILE:muscle-emg>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:paraview_reads_output PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2)
