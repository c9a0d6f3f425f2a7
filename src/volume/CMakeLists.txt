# Sources of the volume layer: the 3D extracellular potential, fiber directions, Vm transfer, electrodes.
target_sources(muscle_emg_core PRIVATE
  hexahedral_elements.cpp
  pure_neumann_solver.cpp
  potential_flow.cpp
  extracellular_potential.cpp
  fiber_to_volume.cpp
  electrodes.cpp
  lead_fields.cpp)
set_source_files_properties(hexahedral_elements.cpp PROPERTIES COMPILE_OPTIONS "${MUSCLE_EMG_KERNEL_FLAGS}")
