# Sources of the scenario layer: key declarations, YAML loading and validation.
target_sources(muscle_emg_core PRIVATE
  parameter_registry.cpp
  petsc_options.cpp
  scenario.cpp)
