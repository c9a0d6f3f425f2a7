// The table of shipped cell models: one entry per MUSCLE_EMG_SHIPPED_CELL_MODEL line of the
// generated list (src/cell/CMakeLists.txt writes it beside the generated kernels).
#include "muscle_emg/cell/shipped_cell_kernels.hpp"

#include <utility>

#define MUSCLE_EMG_SHIPPED_CELL_MODEL(name) \
  extern "C" const CellKernelTable* muscle_emg_cell_kernel_##name(void);
#include "shipped_cell_models.inc"
#undef MUSCLE_EMG_SHIPPED_CELL_MODEL

namespace muscle_emg {

namespace {
const std::vector<std::pair<std::string, CellKernelEntry>>& shipped() {
  static const std::vector<std::pair<std::string, CellKernelEntry>> models = {
#define MUSCLE_EMG_SHIPPED_CELL_MODEL(name) {#name, &muscle_emg_cell_kernel_##name},
#include "shipped_cell_models.inc"
#undef MUSCLE_EMG_SHIPPED_CELL_MODEL
  };
  return models;
}
}  // namespace

const CellKernelTable* shipped_cell_kernel(const std::string& name) {
  for (const auto& [n, entry] : shipped())
    if (n == name) return entry();
  return nullptr;
}

std::vector<std::string> shipped_cell_kernel_names() {
  std::vector<std::string> names;
  for (const auto& m : shipped()) names.push_back(m.first);
  return names;
}

double documented_heun_step(const std::string& name) {
  // docs/cell.md, "The shipped models and their Heun steps" (found by the tests' [explore] case).
  static const std::pair<const char*, double> steps[] = {{"hodgkin_huxley_1952", 0.01},
                                                         {"hodgkin_huxley_1952_pmr", 0.01},
                                                         {"shorten_2007", 0.00025},
                                                         {"shorten_2007_slow_twitch", 0.0005}};
  for (const auto& [n, step] : steps)
    if (name == n) return step;
  return 0.0;
}

}  // namespace muscle_emg
