# Sources of the fiber layer: stimulation, the 1D monodomain solve, the operator splitting.
target_sources(muscle_emg_core PRIVATE
  monodomain_1d.cpp
  operator_splitting.cpp
  stimulation.cpp)
set_source_files_properties(monodomain_1d.cpp TARGET_DIRECTORY muscle_emg_core PROPERTIES COMPILE_OPTIONS "${MUSCLE_EMG_KERNEL_FLAGS}")
