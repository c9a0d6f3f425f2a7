# Mesh files and small muscles end to end: a make_mesh file of the built-in spindle runs as the
# built-in spindle does, its potential-flow directions follow the analytic bent centre line,
# bad files are located errors before any output, one fiber and one row of fibers run on 1 and
# 2 ranks alike.
add_test(NAME system:mesh_files_and_small_muscles
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_mesh.sh $<TARGET_FILE:muscle-emg>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(system:mesh_files_and_small_muscles PROPERTIES PROCESSORS 2)
add_test(NAME system:paper_table1_dry_run
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_paper_rows.sh $<TARGET_FILE:muscle-emg> ${CMAKE_SOURCE_DIR})
