# Sources of the cell layer: the 0D membrane models, the interface the other layers see them by
# (CellModel, cell.* keys), the built-in models' registry and a single cell on its own.
target_sources(muscle_emg_core PRIVATE
  cell_model.cpp
  cell_model_keys.cpp
  cvode_cell_integrator.cpp
  hodgkin_huxley_1952.cpp
  hodgkin_huxley_1952_kernel.cpp
  hodgkin_huxley_1952_reference.cpp
  shipped_cell_kernels.cpp
  single_cell.cpp)
# The Heun kernel is hot: vector flags. The reference form is the scalar baseline: no vectorizing.
muscle_emg_kernel_source(hodgkin_huxley_1952.cpp)
muscle_emg_source_flags(hodgkin_huxley_1952_reference.cpp -fno-tree-vectorize)
# CVODE integrates single cells (cell.integrator: cvode).
target_link_libraries(muscle_emg_core PUBLIC
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense)
