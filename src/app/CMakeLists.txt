# Sources of the app layer: command line, scenario key collection, the time loop.
target_sources(muscle_emg_core PRIVATE
  command_line.cpp
  scenario_keys.cpp
  emg_phase.cpp
  force_phase.cpp
  job_estimate.cpp
  simulation.cpp
  single_cell_run.cpp)
# The dry-run's run-time estimate reads the calibration that bench/scaling writes in the source tree.
set_source_files_properties(job_estimate.cpp TARGET_DIRECTORY muscle_emg_core PROPERTIES
  COMPILE_DEFINITIONS MUSCLE_EMG_CALIBRATION_FILE="${CMAKE_SOURCE_DIR}/bench/scaling/calibration.json")
# --single-cell draws its trace with scripts/plot_cell.py of the source tree.
set_source_files_properties(single_cell_run.cpp TARGET_DIRECTORY muscle_emg_core PROPERTIES
  COMPILE_DEFINITIONS MUSCLE_EMG_SCRIPTS_DIR="${CMAKE_SOURCE_DIR}/scripts")
