// Heun steps of Hodgkin-Huxley on 10 fibers x 1481 nodes (14,810 cells, the paper's ~10
// fibers per rank), one core: the vectorized kernel (shared exponentials), the same kernel
// with six exponentials, and the plain scalar reference (the baseline), all in this run.
// Prints ns per node-step, node-steps per second, the ratios, bytes per state value and how
// the kernel was built. Usage: bench_cell [steps per repeat] [repeats]
#include <dlfcn.h>
#include <gnu/libc-version.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"

using muscle_emg::HodgkinHuxley1952;
using muscle_emg::HodgkinHuxleyParameters;

namespace {

constexpr std::size_t fibers = 10, nodes_per_fiber = 1481, cells = fibers * nodes_per_fiber;
constexpr double dt = 0.0015;  // [ms], the paper's Heun step

struct States {
  std::vector<double> vm, m, h, n, i_stim;
};

/// Every fiber holds one action potential's trajectory laid out along it (a realistic mix of
/// rest, upstroke and recovery), from one stimulated cell integrated by the reference kernel.
States action_potential_states(const HodgkinHuxley1952& model) {
  States s;
  auto y = model.rest_state();
  std::vector<std::array<double, 4>> trajectory;
  const double pulse = 20.0;
  for (std::size_t k = 0; k < nodes_per_fiber; ++k) {
    trajectory.push_back(y);
    for (int substep = 0; substep < 8; ++substep) {  // 8 steps of 1.5 us per node: 17.8 ms in all
      model.heun_step_reference(dt, 1, &y[0], &y[1], &y[2], &y[3], k < 50 ? &pulse : nullptr);
    }
  }
  for (std::size_t f = 0; f < fibers; ++f) {
    for (const auto& node : trajectory) {
      s.vm.push_back(node[0]);
      s.m.push_back(node[1]);
      s.h.push_back(node[2]);
      s.n.push_back(node[3]);
      s.i_stim.push_back(0.0);
    }
  }
  return s;
}

enum class Variant { vectorized, unshared, reference };

/// CPU time of this thread [s]: on a machine shared with other jobs it leaves out the time
/// the thread waited for a core (wall time is printed beside it).
double thread_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Timing {
  double best, median, best_wall;  // [ns per node-step]
};

/// Best and median CPU ns per node-step over `repeats` runs of `steps` steps, and best wall.
Timing time_kernel(const HodgkinHuxley1952& model, const States& start, Variant variant, bool stimulus,
                   int steps, int repeats) {
  std::vector<double> ns, wall;
  for (int r = 0; r < repeats; ++r) {
    States s = start;
    const double* i_stim = stimulus ? s.i_stim.data() : nullptr;
    const double c0 = thread_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
      switch (variant) {
        case Variant::vectorized:
          model.heun_step(dt, cells, s.vm.data(), s.m.data(), s.h.data(), s.n.data(), i_stim);
          break;
        case Variant::unshared:
          model.heun_step_unshared(dt, cells, s.vm.data(), s.m.data(), s.h.data(), s.n.data(), i_stim);
          break;
        case Variant::reference:
          model.heun_step_reference(dt, cells, s.vm.data(), s.m.data(), s.h.data(), s.n.data(), i_stim);
          break;
      }
    }
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = thread_seconds();
    ns.push_back(1e9 * (c1 - c0) / (double(steps) * cells));
    wall.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / (double(steps) * cells));
    // Keep the result observable.
    if (s.vm[cells / 2] != s.vm[cells / 2]) std::printf("NaN\n");
  }
  std::sort(ns.begin(), ns.end());
  return {ns.front(), ns[ns.size() / 2], *std::min_element(wall.begin(), wall.end())};
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 200;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 7;
  const HodgkinHuxley1952 model{HodgkinHuxleyParameters{}};
  const States start = action_potential_states(model);

  std::printf("Hodgkin-Huxley 1952 Heun step, %zu fibers x %zu nodes = %zu cells, dt = %g ms, one core\n",
              fibers, nodes_per_fiber, cells, dt);
  std::printf("kernel build: %s\n", HodgkinHuxley1952::kernel_build().c_str());
  const bool libmvec =
      dlsym(RTLD_DEFAULT, "_ZGVeN8v_exp") != nullptr || dlsym(RTLD_DEFAULT, "_ZGVdN4v_exp") != nullptr;
  std::printf("glibc %s; libmvec loaded in this process: %s\n", gnu_get_libc_version(),
              libmvec ? "yes" : "no");
  std::printf(
      "%d steps per repeat (scalar: a quarter), %d repeats; thread CPU time, best and median of the\n"
      "repeats, and the best wall time (the machine is shared: CPU time is the per-core cost)\n\n",
      steps, repeats);

  const double reference_steps = std::max(1, steps / 4);  // the scalar loop is slow: fewer steps
  struct Row {
    const char* name;
    Variant variant;
  };
  const Row rows[] = {{"scalar reference (libm exp, 6 exp, no vector flags)", Variant::reference},
                      {"vectorized, 6 exp (libmvec)", Variant::unshared},
                      {"vectorized, 2 shared exp (libmvec): production", Variant::vectorized}};
  for (const bool stimulus : {false, true}) {
    std::printf("i_stim %s:\n", stimulus ? "array (all zero)" : "nullptr");
    std::printf("  %-52s %13s %9s %9s %15s %9s\n", "kernel", "ns/node-step", "(median)", "(wall)",
                "node-steps/s", "speed-up");
    double baseline = 0.0;
    for (const Row& row : rows) {
      const int n = row.variant == Variant::reference ? int(reference_steps) : steps;
      const Timing t = time_kernel(model, start, row.variant, stimulus, n, repeats);
      if (row.variant == Variant::reference) baseline = t.best;
      std::printf("  %-52s %13.2f %9.2f %9.2f %15.3e %8.1fx\n", row.name, t.best, t.median, t.best_wall,
                  1e9 / t.best, baseline / t.best);
    }
    std::printf("\n");
  }
  const double state_bytes = 4.0 * sizeof(double) * cells;
  std::printf("memory: %zu bytes per state value (double, struct of arrays, updated in place, no scratch);\n",
              sizeof(double));
  std::printf("        with the stimulus array %.1f bytes per state value (%.0f KiB for all %zu cells)\n",
              (state_bytes + sizeof(double) * cells) / (4.0 * cells), (state_bytes + 8.0 * cells) / 1024,
              cells);
  return 0;
}
