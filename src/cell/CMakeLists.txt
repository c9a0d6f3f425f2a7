# Sources of the cell layer: the 0D membrane models.
target_sources(muscle_emg_core PRIVATE
  hodgkin_huxley_1952.cpp
  hodgkin_huxley_1952_reference.cpp)
# The Heun kernel is hot: vector flags. The reference form is the scalar baseline: no vectorizing.
# (Source properties are per directory: TARGET_DIRECTORY puts them where muscle_emg_core lives.)
set_source_files_properties(hodgkin_huxley_1952.cpp TARGET_DIRECTORY muscle_emg_core
  PROPERTIES COMPILE_OPTIONS "${MUSCLE_EMG_KERNEL_FLAGS}")
set_source_files_properties(hodgkin_huxley_1952_reference.cpp TARGET_DIRECTORY muscle_emg_core
  PROPERTIES COMPILE_OPTIONS "-fno-tree-vectorize")
