# Sources of the io layer: parallel HDF5, XDMF time series, the run log and summary.
target_sources(muscle_emg_core PRIVATE
  checkpoint.cpp
  emg_file.cpp
  fiber_probes.cpp
  force_file.cpp
  grid_series.cpp
  hdf5_file.cpp
  motor_unit_record.cpp
  output_lock.cpp
  run_report.cpp)
