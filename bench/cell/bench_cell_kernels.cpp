// The generated cell kernels (src/cell CellML generator) on the paper's per-rank load, 10 fibers
// x 1481 nodes = 14,810 cells, one core, all in this run:
//  - each shipped model's vectorized Heun kernel against a plain scalar Heun loop over the same
//    equations (the generated scalar reference rhs, compiled -O2 -fno-tree-vectorize, no
//    fast-math): the speed-up of the generated kernel;
//  - generated Hodgkin-Huxley against the hand-written kernel (src/cell/hodgkin_huxley_1952.cpp),
//    and the generated kernel without exponential merging (one exp per distinct argument).
// Prints ns per cell-step (thread CPU time, best and median of the repeats) and the ratios.
// Usage: bench_cell_kernels [steps per repeat] [repeats]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/cell/shipped_cell_kernels.hpp"

using namespace muscle_emg;

extern "C" const CellKernelTable* bench_hodgkin_huxley_1952_unmerged(void);

namespace {

constexpr std::size_t fibers = 10, nodes_per_fiber = 1481, cells = fibers * nodes_per_fiber;

double thread_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

/// Struct of arrays: states[s][i]. Every fiber holds one stimulated cell's trajectory laid out
/// along it (rest, upstroke, recovery), integrated by the kernel itself at `dt`.
std::vector<std::vector<double>> trajectory_states(const CellKernelTable& k, double dt, double amplitude,
                                                   double duration) {
  const int n = k.state_count;
  const std::vector<double> p(k.default_parameters, k.default_parameters + k.parameter_count);
  std::vector<double> y(k.initial_states, k.initial_states + n);
  std::vector<double*> pointers;
  for (auto& v : y) pointers.push_back(&v);
  std::vector<std::vector<double>> states(static_cast<std::size_t>(n), std::vector<double>(cells));
  const long substeps = std::max(1L, std::lround(duration / dt / nodes_per_fiber));
  long step = 0;
  for (std::size_t node = 0; node < nodes_per_fiber; ++node) {
    for (int s = 0; s < n; ++s)
      for (std::size_t f = 0; f < fibers; ++f)
        states[static_cast<std::size_t>(s)][f * nodes_per_fiber + node] = y[static_cast<std::size_t>(s)];
    for (long j = 0; j < substeps; ++j, ++step) {
      const double t = static_cast<double>(step) * dt;
      k.heun_step(p.data(), t, dt, 1, pointers.data(), t >= 0.1 && t < 0.6 ? &amplitude : nullptr);
    }
  }
  return states;
}

struct Timing {
  double best, median;  // [ns per cell-step]
};

template <typename Step>
Timing time_steps(const std::vector<std::vector<double>>& start, int steps, int repeats, Step&& step) {
  std::vector<double> ns;
  for (int r = 0; r < repeats; ++r) {
    auto s = start;
    std::vector<double*> pointers;
    for (auto& v : s) pointers.push_back(v.data());
    const double c0 = thread_seconds();
    for (int k = 0; k < steps; ++k) step(pointers.data(), k);
    ns.push_back(1e9 * (thread_seconds() - c0) / (double(steps) * double(cells)));
    if (!std::isfinite(s[0][cells / 2])) std::printf("  (not finite: the step is unstable for this model)\n");
  }
  std::sort(ns.begin(), ns.end());
  return {ns.front(), ns[ns.size() / 2]};
}

/// The scalar baseline: a plain Heun loop, cell by cell, over the generated reference rhs.
void scalar_heun(const CellKernelTable& k, const double* p, double t, double dt, double* const* states) {
  const std::size_t n = static_cast<std::size_t>(k.state_count);
  double y0[128], d0[128], y1[128], d1[128];
  for (std::size_t i = 0; i < cells; ++i) {
    for (std::size_t s = 0; s < n; ++s) y0[s] = states[s][i];
    k.rhs(p, t, y0, 0.0, d0);
    for (std::size_t s = 0; s < n; ++s) y1[s] = y0[s] + dt * d0[s];
    k.rhs(p, t + dt, y1, 0.0, d1);
    for (std::size_t s = 0; s < n; ++s) states[s][i] = y0[s] + 0.5 * dt * (d0[s] + d1[s]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 20;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  std::printf(
      "generated cell kernels, %zu fibers x %zu nodes = %zu cells, one core; %d steps per repeat, %d "
      "repeats\n(thread CPU time: best and median; the scalar loop runs a quarter of the steps)\n\n",
      fibers, nodes_per_fiber, cells, steps, repeats);

  struct Model {
    const char* name;
    double dt;  // the documented Heun step [ms]
    double amplitude, duration;
  };
  const Model models[] = {{"hodgkin_huxley_1952", 0.01, 20.0, 15.0},
                          {"shorten_2007", 0.00025, 150.0, 15.0},
                          {"shorten_2007_slow_twitch", 0.0005, 150.0, 15.0}};
  std::printf("%-26s %6s %22s %22s %9s\n", "model", "states", "scalar ns/cell-step", "generated ns/cell-step",
              "speed-up");
  for (const Model& m : models) {
    const CellKernelTable& k = *shipped_cell_kernel(m.name);
    const std::vector<double> p(k.default_parameters, k.default_parameters + k.parameter_count);
    const auto start = trajectory_states(k, m.dt, m.amplitude, m.duration);
    const Timing scalar = time_steps(start, std::max(1, steps / 4), repeats, [&](double* const* s, int step) {
      scalar_heun(k, p.data(), step * m.dt, m.dt, s);
    });
    const Timing vector = time_steps(start, steps, repeats, [&](double* const* s, int step) {
      k.heun_step(p.data(), step * m.dt, m.dt, cells, s, nullptr);
    });
    std::printf("%-26s %6d %12.2f (%7.2f) %12.2f (%7.2f) %8.1fx\n", m.name, k.state_count, scalar.best,
                scalar.median, vector.best, vector.median, scalar.best / vector.best);
  }

  // Hodgkin-Huxley: generated against hand-written, same states, dt and stimulus (none).
  {
    const CellKernelTable& k = *shipped_cell_kernel("hodgkin_huxley_1952");
    const CellKernelTable& unmerged = *bench_hodgkin_huxley_1952_unmerged();
    const std::vector<double> p(k.default_parameters, k.default_parameters + k.parameter_count);
    const double dt = 0.01;
    const auto start = trajectory_states(k, dt, 20.0, 15.0);
    const HodgkinHuxley1952 hand{HodgkinHuxleyParameters{}};
    const int n = 4 * steps;
    const Timing written = time_steps(start, n, repeats, [&](double* const* s, int) {
      hand.heun_step(dt, cells, s[0], s[1], s[2], s[3], nullptr);
    });
    const Timing generated = time_steps(start, n, repeats, [&](double* const* s, int step) {
      k.heun_step(p.data(), step * dt, dt, cells, s, nullptr);
    });
    const Timing plain = time_steps(start, n, repeats, [&](double* const* s, int step) {
      unmerged.heun_step(p.data(), step * dt, dt, cells, s, nullptr);
    });
    std::printf(
        "\nHodgkin-Huxley 1952, %d steps per repeat, ns/cell-step (best, median) and time / "
        "hand-written's:\n",
        n);
    std::printf("  %-58s %8.2f (%6.2f) %6.2f\n", "hand-written kernel (2 shared exp)", written.best,
                written.median, 1.0);
    std::printf("  %-58s %8.2f (%6.2f) %6.2f\n", "generated kernel (exponentials merged: 1 exp)",
                generated.best, generated.median, generated.best / written.best);
    std::printf("  %-58s %8.2f (%6.2f) %6.2f\n", "generated kernel, one exp per distinct argument (6 exp)",
                plain.best, plain.median, plain.best / written.best);
  }
  return 0;
}
