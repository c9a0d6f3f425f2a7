# ParaView's own XDMF reader opens what the demo writes (skipped where pvpython is not installed:
# apt-get install --no-install-recommends paraview python3-paraview).
add_test(NAME system:paraview_reads_output
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_paraview.sh $<TARGET_FILE:muscle-emg>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:paraview_reads_output PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2)

# scripts/view.py draws the demo headless: the picture holds both ends of the Vm range, and the
# state files it ships and writes draw the same (skipped where pvbatch or xvfb-run is missing).
add_test(NAME system:paraview_view_demo
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_view.sh $<TARGET_FILE:muscle-emg>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/view)
set_tests_properties(system:paraview_view_demo PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2)
