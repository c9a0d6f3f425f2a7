// cellml_rhs_dump MODEL: one cell of a shipped model, Heun at the model's documented step with
// 150 (HH: 20) uA/cm^2 on [0.1, 0.6) ms, to t = 1 ms (mid action potential); prints the state
// names, the state and the reference rhs there (i_stim = 0), one line each, for
// cellml_independent_check.py, which evaluates the same CellML file independently.
#include <cstdio>
#include <string>
#include <vector>

#include "muscle_emg/cell/shipped_cell_kernels.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: cellml_rhs_dump MODEL DT\n");
    return 2;
  }
  const CellKernelTable* k = muscle_emg::shipped_cell_kernel(argv[1]);
  if (k == nullptr) return 2;
  const double dt = std::stod(argv[2]);
  const double amplitude = std::string(argv[1]).rfind("hodgkin", 0) == 0 ? 20.0 : 150.0;
  std::vector<double> y(k->initial_states, k->initial_states + k->state_count), dydt(y.size());
  std::vector<double*> pointers;
  for (auto& v : y) pointers.push_back(&v);
  const std::vector<double> p(k->default_parameters, k->default_parameters + k->parameter_count);
  const long steps = static_cast<long>(1.0 / dt + 0.5);
  for (long s = 0; s < steps; ++s) {
    const double t = static_cast<double>(s) * dt;
    k->heun_step(p.data(), t, dt, 1, pointers.data(), t >= 0.1 && t < 0.6 ? &amplitude : nullptr);
  }
  k->rhs(p.data(), 1.0, y.data(), 0.0, dydt.data());
  for (int s = 0; s < k->state_count; ++s) std::printf("%s%s", s ? " " : "", k->state_names[s]);
  std::printf("\n");
  for (double v : y) std::printf("%.17g ", v);
  std::printf("\n");
  for (double v : dydt) std::printf("%.17g ", v);
  std::printf("\n");
  return 0;
}
