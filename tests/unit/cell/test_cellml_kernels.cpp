// The generated kernels of the shipped CellML models against independent references: the
// hand-written Hodgkin-Huxley kernel, and CVODE (BDF, rtol 1e-10) on each model's generated
// scalar reference rhs.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "kernel_trace.hpp"
#include "muscle_emg/cell/cell_kernel_math.hpp"
#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/cell/shipped_cell_kernels.hpp"

using namespace muscle_emg;
using namespace muscle_emg::test;

namespace {

const CellKernelTable& shipped(const std::string& name) {
  const CellKernelTable* k = shipped_cell_kernel(name);
  REQUIRE(k != nullptr);
  REQUIRE(k->abi_version == MUSCLE_EMG_CELL_KERNEL_ABI);
  return *k;
}

int state_index(const CellKernelTable& k, const std::string& name) {
  for (int s = 0; s < k.state_count; ++s)
    if (k.state_names[s] == name) return s;
  FAIL("no state " << name);
  return -1;
}

struct ShippedCase {
  const char* name;
  double dt;            // the documented Heun step [ms]
  double amplitude;     // stimulus [uA/cm^2] over [0.1, 0.6) ms
  double end_time;      // the first action potential's window [ms]
  const char* calcium;  // "" for none
  double calcium_end;   // [ms]
};

// The documented steps (docs/cell.md): the largest steps of the form 10^-k x {1, 2, 2.5, 5} that
// meet the accuracy goals (see the hidden [explore] case below).
const ShippedCase shipped_cases[] = {
    {"hodgkin_huxley_1952", 0.01, 20.0, 12.0, "", 0.0},
    {"hodgkin_huxley_1952_pmr", 0.01, 20.0, 12.0, "", 0.0},
    {"shorten_2007", 0.00025, 150.0, 6.0, "razumova/Ca_1", 20.0},
    {"shorten_2007_slow_twitch", 0.0005, 150.0, 6.0, "razumova/Ca_1", 20.0},
};

}  // namespace

TEST_CASE("the kernels' inline exp is within 1 ulp of libm, exprel continuous through 0", "[cellml]") {
  double worst = 0.0;
  for (long i = 0; i <= 200000; ++i) {
    const double x = -708.0 + 1417.0 * static_cast<double>(i) / 200000.0;
    worst = std::max(worst, std::abs(cell_kernel_math::kernel_exp(x) - std::exp(x)) / std::exp(x));
  }
  CHECK(worst <= 2.3e-16);
  CHECK(cell_kernel_math::kernel_exp(0.0) == 1.0);
  CHECK(cell_kernel_math::kernel_exp(-1000.0) > 0.0);  // clamped, no subnormal or zero
  for (double x : {-1e-9, 0.0, 1e-9, 0.2499, 0.25, -0.25, 3.0}) {
    const double expected = x == 0.0 ? 1.0 : x / std::expm1(x);
    CHECK(cell_kernel_math::exprel(x, std::exp(x)) == Approx(expected).epsilon(1e-15));
  }
}

TEST_CASE("the shipped cell models are listed and their tables are complete", "[cellml]") {
  const auto names = shipped_cell_kernel_names();
  REQUIRE(names == std::vector<std::string>{"hodgkin_huxley_1952", "hodgkin_huxley_1952_pmr", "shorten_2007",
                                            "shorten_2007_slow_twitch"});
  CHECK(shipped_cell_kernel("no_such_model") == nullptr);
  const CellKernelTable& hh = shipped("hodgkin_huxley_1952");
  CHECK(hh.state_count == 4);
  CHECK(std::string(hh.state_names[hh.vm_state]) == "membrane/V");
  CHECK(std::string(hh.state_units[hh.vm_state]) == "millivolt");
  CHECK(hh.initial_states[hh.vm_state] == -75.0);
  REQUIRE(hh.capacitance_parameter >= 0);
  CHECK(std::string(hh.parameter_names[hh.capacitance_parameter]) == "membrane/Cm");
  REQUIRE(hh.temperature_parameter >= 0);
  CHECK(std::string(hh.parameter_names[hh.temperature_parameter]) == "temperature/T");
  CHECK(std::string(hh.stimulus_variable) == "membrane/i_Stim");
  CHECK(std::string(hh.source_hash).size() == 64);
  const CellKernelTable& fast = shipped("shorten_2007");
  CHECK(fast.state_count == 56);
  CHECK(std::string(fast.state_names[fast.vm_state]) == "wal_environment/vS");
  CHECK(std::string(fast.stimulus_variable) == "wal_environment/I_HH");
  REQUIRE(fast.capacitance_parameter >= 0);
  CHECK(std::string(fast.parameter_names[fast.capacitance_parameter]) == "wal_environment/C_m");
  REQUIRE(fast.temperature_parameter >= 0);
  CHECK(std::string(fast.parameter_names[fast.temperature_parameter]) == "wal_environment/TT");
  const CellKernelTable& slow = shipped("shorten_2007_slow_twitch");
  CHECK(slow.state_count == 57);
  CHECK(slow.default_parameters[slow.capacitance_parameter] == 0.58);
  REQUIRE(slow.output_count == 1);
  CHECK(std::string(slow.output_names[0]) == "razumova/stress");
}

TEST_CASE("positive i_stim depolarizes every shipped model", "[cellml]") {
  for (const auto& name : shipped_cell_kernel_names()) {
    const CellKernelTable& k = shipped(name);
    std::vector<double> p(k.default_parameters, k.default_parameters + k.parameter_count);
    std::vector<double> d0(static_cast<std::size_t>(k.state_count)), d1(d0.size());
    k.rhs(p.data(), 0.0, k.initial_states, 0.0, d0.data());
    k.rhs(p.data(), 0.0, k.initial_states, 10.0, d1.data());
    // Cm dVm/dt = ... + i_stim: 10 uA/cm^2 raise dVm/dt by 10 / Cm mV/ms.
    const double cm = k.default_parameters[k.capacitance_parameter];
    INFO(name);
    CHECK(d1[static_cast<std::size_t>(k.vm_state)] - d0[static_cast<std::size_t>(k.vm_state)] ==
          Approx(10.0 / cm).epsilon(1e-12));
  }
}

TEST_CASE("generated Hodgkin-Huxley equals the hand-written kernel over an action potential train",
          "[cellml]") {
  const CellKernelTable& k = shipped("hodgkin_huxley_1952");
  const HodgkinHuxley1952 hand{HodgkinHuxleyParameters{}};
  // Both from the CellML file's initial state; 20 uA/cm^2 for 0.5 ms every 20 ms, 80 ms.
  std::vector<double> g(k.initial_states, k.initial_states + 4), h = g;
  double* pointers[4] = {&g[0], &g[1], &g[2], &g[3]};
  const std::vector<double> p(k.default_parameters, k.default_parameters + k.parameter_count);
  const double dt = 0.005, amplitude = 20.0;
  double worst = 0.0, largest = 0.0;
  int peaks = 0;
  bool above = false;
  for (int step = 0; step < 16000; ++step) {
    const double t = step * dt;
    const bool on = std::fmod(t + 1e-9, 20.0) < 0.5;
    k.heun_step(p.data(), t, dt, 1, pointers, on ? &amplitude : nullptr);
    hand.heun_step(dt, 1, &h[0], &h[1], &h[2], &h[3], on ? &amplitude : nullptr);
    worst = std::max(worst, std::abs(g[0] - h[0]));
    largest = std::max(largest, std::abs(h[0]));
    if (!above && h[0] > 0.0) ++peaks;
    above = h[0] > 0.0;
  }
  std::printf("generated vs hand-written HH: %d APs, max |dVm| %.3g mV (%.3g of max |Vm|)\n", peaks, worst,
              worst / largest);
  CHECK(peaks == 4);
  CHECK(worst <= 1e-9 * largest);
}

TEST_CASE("each shipped model's Heun trace at its documented step equals CVODE", "[cellml]") {
  for (const ShippedCase& c : shipped_cases) {
    const CellKernelTable& k = shipped(c.name);
    const KernelPulse pulse{0.1, 0.5, c.amplitude};
    const double end = std::max(c.end_time, c.calcium_end);
    const KernelTrace reference = kernel_cvode(k, pulse, end, 0.01, 1e-10);
    const KernelTrace heun = kernel_heun(k, pulse, end, 0.01, c.dt);
    REQUIRE(heun.times.size() == reference.times.size());
    const std::size_t first_ap = static_cast<std::size_t>(std::lround(c.end_time / 0.01)) + 1;
    double vm_error = 0.0;
    for (std::size_t i = 0; i < first_ap; ++i)
      vm_error = std::max(vm_error, std::abs(heun.states[i][static_cast<std::size_t>(k.vm_state)] -
                                             reference.states[i][static_cast<std::size_t>(k.vm_state)]));
    std::printf(
        "%s at dt %g ms: max |Vm - CVODE| %.3g mV over %g ms; peak %.4f vs %.4f mV, at %.5f vs %.5f ms",
        c.name, c.dt, vm_error, c.end_time, heun.peak_vm, reference.peak_vm, heun.peak_time,
        reference.peak_time);
    INFO(c.name);
    CHECK(vm_error <= 0.5);
    CHECK(std::abs(heun.peak_vm - reference.peak_vm) <= 0.2);
    CHECK(std::abs(heun.peak_time - reference.peak_time) <= 0.01);
    CHECK(reference.peak_vm > 0.0);
    if (*c.calcium != '\0') {
      const int ca = state_index(k, c.calcium);
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (const auto& s : reference.states) {
        lo = std::min(lo, s[static_cast<std::size_t>(ca)]);
        hi = std::max(hi, s[static_cast<std::size_t>(ca)]);
      }
      const double ca_error = max_state_difference(heun, reference, ca);
      std::printf("; %s range %.4g..%.4g, max error %.3g (%.3g %% of the range)", c.calcium, lo, hi, ca_error,
                  100 * ca_error / (hi - lo));
      CHECK(hi - lo > 0.0);
      CHECK(ca_error <= 0.02 * (hi - lo));
    }
    std::printf("\n");
  }
}

// Finds the stable and accurate Heun steps: run with `test_cell "[explore]"` (minutes).
TEST_CASE("explore the Heun steps of the shipped models", "[.explore]") {
  const double steps[] = {0.01,   0.005,  0.0025,  0.002,  0.001,  0.000625,
                          0.0005, 0.0004, 0.00025, 0.0002, 0.0001, 0.00005};
  for (const ShippedCase& c : shipped_cases) {
    const CellKernelTable& k = shipped(c.name);
    const KernelPulse pulse{0.1, 0.5, c.amplitude};
    const double end = std::max(c.end_time, c.calcium_end);
    const KernelTrace reference = kernel_cvode(k, pulse, end, 0.01, 1e-10);
    const int ca = *c.calcium != '\0' ? state_index(k, c.calcium) : -1;
    for (double dt : steps) {
      const KernelTrace heun = kernel_heun(k, pulse, end, 0.01, dt);
      const bool complete = heun.times.size() == reference.times.size();
      double vm_error = 0.0;
      const std::size_t first_ap =
          std::min(heun.times.size(), static_cast<std::size_t>(std::lround(c.end_time / 0.01)) + 1);
      for (std::size_t i = 0; i < first_ap; ++i)
        vm_error = std::max(vm_error, std::abs(heun.states[i][static_cast<std::size_t>(k.vm_state)] -
                                               reference.states[i][static_cast<std::size_t>(k.vm_state)]));
      std::printf("%-26s dt %-8g %s max|dVm| %-10.3g dpeak %-10.3g dtpeak %-10.3g", c.name, dt,
                  complete ? "ok     " : "BLOW-UP", vm_error, heun.peak_vm - reference.peak_vm,
                  heun.peak_time - reference.peak_time);
      if (ca >= 0 && complete) std::printf(" dCa %.3g", max_state_difference(heun, reference, ca));
      std::printf("\n");
    }
    // The Jacobian at the initial (rest) state by central differences, for an eigenvalue analysis
    // (the stiffest mode bounds Heun's step: dt < 2 / |lambda| on the negative real axis).
    if (const char* dir = std::getenv("MUSCLE_EMG_JACOBIAN_DIR")) {
      const int n = k.state_count;
      const std::vector<double> p(k.default_parameters, k.default_parameters + k.parameter_count);
      std::FILE* f = std::fopen((std::string(dir) + "/" + c.name + ".txt").c_str(), "w");
      std::vector<double> y(k.initial_states, k.initial_states + n), up(static_cast<std::size_t>(n)),
          down(up);
      for (int s = 0; s < n; ++s) std::fprintf(f, "%s%s", s ? " " : "# ", k.state_names[s]);
      std::fprintf(f, "\n");
      std::vector<std::vector<double>> columns;
      for (int j = 0; j < n; ++j) {
        const double h = 1e-6 * std::max(std::abs(y[static_cast<std::size_t>(j)]), 1e-3);
        auto yp = y, ym = y;
        yp[static_cast<std::size_t>(j)] += h;
        ym[static_cast<std::size_t>(j)] -= h;
        k.rhs(p.data(), 0.0, yp.data(), 0.0, up.data());
        k.rhs(p.data(), 0.0, ym.data(), 0.0, down.data());
        std::vector<double> column;
        for (int i = 0; i < n; ++i)
          column.push_back((up[static_cast<std::size_t>(i)] - down[static_cast<std::size_t>(i)]) / (2 * h));
        columns.push_back(column);
      }
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j)
          std::fprintf(f, "%s%.17g", j ? " " : "",
                       columns[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)]);
        std::fprintf(f, "\n");
      }
      std::fclose(f);
    }
    // Steps that are not divisors of the sample interval: stability over 20 ms only.
    for (double dt : {0.00149, 0.0003, 0.00075}) {
      std::vector<double> y(k.initial_states, k.initial_states + k.state_count);
      std::vector<double*> pointers;
      for (auto& v : y) pointers.push_back(&v);
      const std::vector<double> p(k.default_parameters, k.default_parameters + k.parameter_count);
      bool finite = true;
      double vmax = -HUGE_VAL;
      for (long step = 0; finite && step * dt < 20.0; ++step) {
        const double t = static_cast<double>(step) * dt;
        const bool on = t >= pulse.start && t < pulse.start + pulse.duration;
        k.heun_step(p.data(), t, dt, 1, pointers.data(), on ? &c.amplitude : nullptr);
        finite = std::all_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); });
        vmax = std::max(vmax, y[static_cast<std::size_t>(k.vm_state)]);
      }
      std::printf("%-26s dt %-8g %s over 20 ms, max Vm %.4g (CVODE peak %.4g)\n", c.name, dt,
                  finite ? "finite " : "BLOW-UP", vmax, reference.peak_vm);
    }
  }
}
