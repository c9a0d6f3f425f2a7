# Sources of the cell layer: the 0D membrane models.
target_sources(muscle_emg_core PRIVATE
  hodgkin_huxley_1952.cpp
  hodgkin_huxley_1952_reference.cpp)
# The Heun kernel is hot: vector flags. The reference form is the scalar baseline: no vectorizing.
muscle_emg_kernel_source(hodgkin_huxley_1952.cpp)
muscle_emg_source_flags(hodgkin_huxley_1952_reference.cpp -fno-tree-vectorize)
