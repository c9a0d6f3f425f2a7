# Sources of the mesh layer: geometry, decomposition, the fiber grid and the 3D mesh.
target_sources(muscle_emg_core PRIVATE
  decomposition.cpp
  mesh_file.cpp
  geometry.cpp
  muscle_mesh.cpp)
