// The built-in cell models: kept a small file of its own, so that the generated kernels' list
// merges into it.
#include "muscle_emg/cell/shipped_cell_kernels.hpp"

#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"

namespace muscle_emg {

namespace {

const std::vector<const CellKernelTable*>& tables() {
  static const std::vector<const CellKernelTable*> all{&hodgkin_huxley_1952_kernel()};
  return all;
}

}  // namespace

const CellKernelTable* shipped_cell_kernel(const std::string& name) {
  for (const CellKernelTable* t : tables())
    if (name == t->name) return t;
  return nullptr;
}

std::vector<std::string> shipped_cell_kernel_names() {
  std::vector<std::string> names;
  for (const CellKernelTable* t : tables()) names.emplace_back(t->name);
  return names;
}

}  // namespace muscle_emg
