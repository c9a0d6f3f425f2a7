# Sources of the app layer: command line, scenario key collection, the time loop.
target_sources(muscle_emg_core PRIVATE
  command_line.cpp
  scenario_keys.cpp
  emg_phase.cpp
  job_estimate.cpp
  simulation.cpp)
