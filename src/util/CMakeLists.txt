# Sources of the util layer: errors, units, timers, PETSc handles.
target_sources(muscle_emg_core PRIVATE
  edit_distance.cpp
  error.cpp
  file_paths.cpp
  petsc.cpp
  phase_timer.cpp
  stop_signals.cpp
  units.cpp)
