// The vectorized Heun kernel against the scalar reference kernel, the rest state, and the
// scenario keys of the model.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/scenario/parameter_registry.hpp"
#include "muscle_emg/scenario/scenario.hpp"

using muscle_emg::HodgkinHuxley1952;
using muscle_emg::HodgkinHuxleyParameters;

namespace {

/// Struct-of-arrays states of `count` cells spread over the state space, and stimuli.
struct Cells {
  std::vector<double> vm, m, h, n, i_stim;
  explicit Cells(std::size_t count) : vm(count), m(count), h(count), n(count), i_stim(count) {
    std::mt19937_64 random(42);
    std::uniform_real_distribution<double> potential(-110.0, 60.0), gate(0.0, 1.0), current(-50, 50);
    for (std::size_t i = 0; i < count; ++i) {
      vm[i] = potential(random);
      m[i] = gate(random);
      h[i] = gate(random);
      n[i] = gate(random);
      i_stim[i] = current(random);
    }
    vm[0] = -50.0;  // both singular points exactly
    vm[1] = -65.0;
  }
};

}  // namespace

TEST_CASE("Vectorized Heun step equals the scalar reference kernel", "[cell]") {
  HodgkinHuxleyParameters p;
  p.temperature = 12.0;
  const HodgkinHuxley1952 model{p};
  const std::size_t count = 1037;  // not a multiple of any vector width: the tails run too
  for (const bool stimulated : {false, true}) {
    for (const double dt : {0.0015, 0.02}) {
      const Cells start(count);
      Cells fast = start, reference = start;
      const double* stim_fast = stimulated ? fast.i_stim.data() : nullptr;
      const double* stim_reference = stimulated ? reference.i_stim.data() : nullptr;
      model.heun_step(dt, count, fast.vm.data(), fast.m.data(), fast.h.data(), fast.n.data(), stim_fast);
      model.heun_step_reference(dt, count, reference.vm.data(), reference.m.data(), reference.h.data(),
                                reference.n.data(), stim_reference);
      // Relative to the state and, more strictly, to the step's increment.
      double worst_state = 0.0, worst_increment = 0.0;
      const std::vector<double>* f[4] = {&fast.vm, &fast.m, &fast.h, &fast.n};
      const std::vector<double>* r[4] = {&reference.vm, &reference.m, &reference.h, &reference.n};
      const std::vector<double>* s[4] = {&start.vm, &start.m, &start.h, &start.n};
      for (int k = 0; k < 4; ++k) {
        const double scale = k == 0 ? 100.0 : 1.0;  // [mV] or 1
        for (std::size_t i = 0; i < count; ++i) {
          const double difference = std::abs((*f[k])[i] - (*r[k])[i]);
          const double increment = std::abs((*r[k])[i] - (*s[k])[i]);
          worst_state = std::max(worst_state, difference / scale);
          // The stored states round at 1e-16 of their size: allow that on top of 1e-12 of the increment.
          worst_increment = std::max(worst_increment, difference / (increment + 1e-4 * scale));
          REQUIRE(std::isfinite((*f[k])[i]));
        }
      }
      INFO("stimulus " << stimulated << ", dt " << dt << ": state " << worst_state << ", increment "
                       << worst_increment);
      CHECK(worst_state < 1e-13);
      CHECK(worst_increment < 1e-11);
    }
  }
}

TEST_CASE("rest_state is a fixed point of both kernels and of rhs", "[cell]") {
  for (const double temperature : {6.3, 18.5}) {
    HodgkinHuxleyParameters p;
    p.temperature = temperature;
    const HodgkinHuxley1952 model{p};
    const auto rest = model.rest_state();
    // E_L - E_R = 10.613 mV is the published rounding of the zero-current value: the rest
    // potential is within 0.01 mV of E_R and does not depend on the rates' time scale.
    CHECK(std::abs(rest[0] - p.resting_potential) < 0.01);
    double dydt[4];
    model.rhs(rest.data(), 0.0, dydt);
    CHECK(std::abs(dydt[0]) < 1e-12);
    for (int k = 1; k < 4; ++k) CHECK(std::abs(dydt[k]) < 1e-14);
    CHECK(std::abs(model.ionic_current(rest[0], rest[1], rest[2], rest[3])) < 1e-12);

    std::vector<double> vm(19, rest[0]), m(19, rest[1]), h(19, rest[2]), n(19, rest[3]);
    for (int step = 0; step < 1000; ++step)
      model.heun_step(0.01, 19, vm.data(), m.data(), h.data(), n.data(), nullptr);
    auto y = rest;
    for (int step = 0; step < 1000; ++step)
      model.heun_step_reference(0.01, 1, &y[0], &y[1], &y[2], &y[3], nullptr);
    for (std::size_t i = 0; i < 19; ++i) {
      CHECK(vm[i] == Approx(rest[0]).margin(1e-10));
      CHECK(n[i] == Approx(rest[3]).margin(1e-12));
    }
    CHECK(y[0] == Approx(rest[0]).margin(1e-10));
  }
  // At E_R itself the voltage is not at rest (the rounded E_L): the fixed point differs.
  const HodgkinHuxley1952 model{HodgkinHuxleyParameters{}};
  const auto gates = model.gate_steady_state(-75.0);
  const double at_er[4] = {-75.0, gates[0], gates[1], gates[2]};
  double dydt[4];
  model.rhs(at_er, 0.0, dydt);
  CHECK(std::abs(dydt[0]) > 1e-3);
}

TEST_CASE("HH parameters come from the scenario with units", "[cell]") {
  muscle_emg::ParameterRegistry registry;
  HodgkinHuxleyParameters::declare(registry);
  const auto defaults =
      HodgkinHuxleyParameters::from(muscle_emg::Scenario::from_text("{}", "d.yaml", {}, registry));
  CHECK(defaults.temperature == 6.3);
  CHECK(defaults.g_na == 120.0);
  CHECK(defaults.e_na() == 40.0);
  CHECK(defaults.e_k() == -87.0);
  CHECK(defaults.e_l() == Approx(-64.387));
  CHECK(defaults.rate_factor() == 1.0);
  const auto s = muscle_emg::Scenario::from_text(
      "cell:\n  temperature: 18.5 degC\n  g_na: 0.12 S/cm^2\n  capacitance: 0.01 F/m^2\n  resting_potential: "
      "-0.065 V\n",
      "s.yaml", {"cell.q10=2"}, registry);
  const auto p = HodgkinHuxleyParameters::from(s);
  CHECK(p.temperature == 18.5);
  CHECK(p.g_na == Approx(120.0));
  CHECK(p.capacitance == Approx(1.0));
  CHECK(p.resting_potential == Approx(-65.0));
  CHECK(p.rate_factor() == Approx(std::pow(2.0, 1.22)));
  CHECK_THROWS_AS(muscle_emg::Scenario::from_text("cell:\n  capacitance: 0\n", "s.yaml", {}, registry),
                  muscle_emg::InputError);
}
