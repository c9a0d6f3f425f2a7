# Sources of the fiber layer: stimulation, the 1D monodomain solve, the operator splitting.
target_sources(muscle_emg_core PRIVATE
  monodomain_1d.cpp
  operator_splitting.cpp
  stimulation.cpp
  fiber_excitability.cpp)
# The batched tridiagonal sweeps are hot: vector flags.
muscle_emg_kernel_source(monodomain_1d.cpp)
