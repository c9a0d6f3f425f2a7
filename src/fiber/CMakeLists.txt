# Sources of the fiber layer: stimulation, the 1D monodomain solve, the operator splitting.
target_sources(muscle_emg_core PRIVATE
  stimulation.cpp)
