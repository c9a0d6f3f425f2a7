# The volume layer: trilinear elements, potential flow, the phi_e operator against a
# manufactured solution and the line-source potential.
muscle_emg_unit_test(unit_volume
  trilinear_hexahedron_test.cpp
  potential_flow_test.cpp
  manufactured_solution_test.cpp
  line_source_test.cpp
  volume_parameters_test.cpp)
