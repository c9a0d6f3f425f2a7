// The cell model as the other layers see it (CellModel over the kernel ABI): the hand-written HH
// kernel behind the ABI is HodgkinHuxley1952 bit for bit; names and roles; the rest state; the
// cell.* keys (cell.parameters with units and hints, the HH short names, output states); a
// single cell by Heun and by CVODE (cell.integrator) against the independent CVODE of the tests.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "muscle_emg/cell/cell_model.hpp"
#include "muscle_emg/cell/cell_model_keys.hpp"
#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/cell/shipped_cell_kernels.hpp"
#include "muscle_emg/cell/single_cell.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "single_cell.hpp"

using namespace muscle_emg;

namespace {

ParameterRegistry cell_registry() {
  ParameterRegistry r;
  declare_cell_keys(r);
  r.strings("output.states", {"Vm"}, "test");
  return r;
}

CellModel model_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  static const ParameterRegistry registry = cell_registry();
  return make_cell_model(Scenario::from_text(yaml, "c.yaml", overrides, registry));
}

std::string error_of(const std::string& yaml) {
  try {
    model_of(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// A two-state test kernel without temperature or capacitance: dV/dt = -(V + 80) + i_stim,
// dw/dt = 0 (a conserved quantity: a singular Jacobian), initial V -70 (not at rest).
void toy_heun(const double*, double, double dt, std::size_t count, double* const* y, const double* i) {
  for (std::size_t c = 0; c < count; ++c) {
    const double s = i ? i[c] : 0.0, v0 = y[0][c];
    const double d0 = -(v0 + 80.0) + s, d1 = -(v0 + dt * d0 + 80.0) + s;
    y[0][c] = v0 + 0.5 * dt * (d0 + d1);
  }
}
void toy_rhs(const double*, double, const double* y, double i, double* d) {
  d[0] = -(y[0] + 80.0) + i;
  d[1] = 0.0;
}
const char* const toy_states[] = {"cell/V", "pool/w"};
const char* const toy_units[] = {"millivolt", "dimensionless"};
const double toy_initial[] = {-70.0, 0.5};
const CellKernelTable toy{MUSCLE_EMG_CELL_KERNEL_ABI,
                          "toy",
                          "0",
                          2,
                          toy_states,
                          toy_units,
                          toy_initial,
                          0,
                          nullptr,
                          nullptr,
                          nullptr,
                          0,
                          -1,
                          -1,
                          "cell/i_stim",
                          toy_heun,
                          toy_rhs,
                          0,
                          nullptr,
                          nullptr};

}  // namespace

TEST_CASE("cell model: the shipped HH (generated from CellML) is HodgkinHuxley1952 to rounding", "[cell]") {
  const CellModel model = shipped_cell_model("hodgkin_huxley_1952");
  CHECK(shipped_cell_kernel("hodgkin_huxley_1952") == &model.kernel());
  CHECK(shipped_cell_kernel("shorten") == nullptr);
  REQUIRE(model.state_count() == 4);
  CHECK(model.state_name(0) == "membrane/V");
  CHECK(model.state_name(3) == "potassium_channel_n_gate/n");
  CHECK(model.vm_state() == 0);
  CHECK(model.stimulus_variable() == "membrane/i_Stim");
  CHECK(model.capacitance() == 1.0);
  CHECK(model.has_temperature());
  CHECK(model.parameter_name(model.temperature_parameter()) == "temperature/T");
  CHECK(model.find_state("h") == 2);
  CHECK(model.find_state("sodium_channel_h_gate/h") == 2);
  CHECK(!model.find_state("V_m"));
  CHECK(model.field_name(0) == "Vm");
  CHECK(model.field_name(1) == "m");
  CHECK(model.find_output_state("Vm") == 0);
  CHECK(model.find_output_state("n") == 3);
  // The fibers start where they always have: the rest state of HodgkinHuxley1952 (Newton on
  // the generated rhs, the hand-written model's root to rounding).
  const HodgkinHuxley1952 hh{HodgkinHuxleyParameters{}};
  const auto rest = hh.rest_state();
  for (int s = 0; s < 4; ++s)
    CHECK(model.initial_state()[static_cast<std::size_t>(s)] ==
          Approx(rest[static_cast<std::size_t>(s)]).epsilon(1e-12).margin(1e-13));
  CHECK(model.firing_threshold() == Approx(rest[0] + 50.0).epsilon(1e-12));
  // A warmer cell rests elsewhere: Newton on the full rhs finds HodgkinHuxley1952's root.
  HodgkinHuxleyParameters warm;
  warm.temperature = 20.0;
  warm.resting_potential = -65.0;
  const auto warm_rest = HodgkinHuxley1952(warm).rest_state();
  const CellModel warm_model = hodgkin_huxley_cell_model(warm);
  for (int s = 0; s < 4; ++s)
    CHECK(warm_model.initial_state()[static_cast<std::size_t>(s)] ==
          Approx(warm_rest[static_cast<std::size_t>(s)]).margin(1e-12));
  // One Heun step over cells in and out of an action potential, with and without stimulus.
  const std::size_t n = 37;
  std::vector<double> a[4], b[4];
  for (int s = 0; s < 4; ++s) a[s].assign(n, rest[static_cast<std::size_t>(s)]);
  for (std::size_t c = 0; c < n; ++c) a[0][c] = -90.0 + 4.0 * static_cast<double>(c);
  for (int s = 0; s < 4; ++s) b[s] = a[s];
  std::vector<double> stimulus(n, 30.0);
  for (int round = 0; round < 2; ++round) {
    const double* i = round == 0 ? nullptr : stimulus.data();
    double* states[4] = {a[0].data(), a[1].data(), a[2].data(), a[3].data()};
    warm_model.heun_step(0.0, 0.002, n, states, i);
    HodgkinHuxley1952(warm).heun_step(0.002, n, b[0].data(), b[1].data(), b[2].data(), b[3].data(), i);
    for (int s = 0; s < 4; ++s)
      for (std::size_t c = 0; c < n; ++c) CHECK(a[s][c] == Approx(b[s][c]).epsilon(1e-12).margin(1e-14));
  }
  double d1[4], d2[4];
  warm_model.rhs(0.0, a[0].data(), 5.0, d1);  // y of cell 0 is not contiguous: one cell's copy
  const double y[4] = {a[0][3], a[1][3], a[2][3], a[3][3]};
  warm_model.rhs(0.0, y, 5.0, d1);
  HodgkinHuxley1952(warm).rhs(y, 5.0, d2);
  for (int s = 0; s < 4; ++s) CHECK(d1[s] == Approx(d2[s]).epsilon(1e-12).margin(1e-12));
}

TEST_CASE("cell model: a kernel without temperature or Cm, with a conserved state", "[cell]") {
  const CellModel model(toy);
  CHECK(!model.has_temperature());
  CHECK(model.capacitance() == 1.0);
  // The Jacobian is singular (dw/dt = 0): the model starts at its initial values.
  CHECK(model.initial_state() == std::vector<double>{-70.0, 0.5});
  CHECK(model.firing_threshold() == -20.0);
  CHECK(model.field_name(1) == "w");
  CHECK(CellModel(toy, {}, 1).vm_state() == 1);
  CHECK_THROWS_AS(CellModel(toy, {1.0}), RuntimeError);
  CellKernelTable stale = toy;
  stale.abi_version = MUSCLE_EMG_CELL_KERNEL_ABI + 1;
  CHECK_THROWS_WITH(CellModel(stale), Catch::Contains("ABI version"));
}

TEST_CASE("cell keys: cell.parameters by CellML name with units, the HH short names, roles", "[cell]") {
  const CellModel defaults = model_of("{}");
  CHECK(defaults.name() == "hodgkin_huxley_1952");
  CHECK(defaults.parameters() == shipped_cell_model().parameters());
  const CellModel m =
      model_of("cell:\n  parameters: {sodium_channel/g_Na: 0.1 S/cm^2, g_K: 30, membrane/Cm: 0.02 F/m^2}\n",
               {"cell.parameters.temperature/T=18.5 degC"});
  CHECK(m.parameter(*m.find_parameter("sodium_channel/g_Na")) == Approx(100.0));
  CHECK(m.parameter(*m.find_parameter("potassium_channel/g_K")) == 30.0);  // bare: the model's units
  CHECK(m.capacitance() == Approx(2.0));
  CHECK(m.parameter(m.temperature_parameter()) == 18.5);
  const CellModel short_names = model_of("cell: {temperature: 18.5, g_na: 100}\n");
  CHECK(short_names.parameter(short_names.temperature_parameter()) == 18.5);
  CHECK(short_names.parameter(*short_names.find_parameter("g_Na")) == 100.0);
  CHECK(model_of("cell: {vm: membrane/V}\n").vm_state() == 0);

  // Errors, located, with the nearest names and the model's units.
  const std::string unknown = error_of("cell:\n  parameters:\n    sodium_channel/g_na: 100\n");
  CHECK_THAT(unknown,
             Catch::StartsWith("c.yaml:3:26: cell.parameters.sodium_channel/g_na: unknown parameter"));
  CHECK_THAT(unknown, Catch::Contains("nearest: sodium_channel/g_Na"));
  CHECK_THAT(error_of("cell:\n  parameters: {membrane/V: -70}\n"),
             Catch::Contains("is a state, not a parameter"));
  const std::string unit = error_of("cell:\n  parameters: {sodium_channel/g_Na: 120 mV}\n");
  CHECK_THAT(unit, Catch::StartsWith("c.yaml:2:37: cell.parameters.sodium_channel/g_Na: '120 mV'"));
  CHECK_THAT(unit, Catch::Contains("milliS_per_cm2") && Catch::Contains("mS/cm^2"));
  CHECK_THAT(error_of("cell:\n  parameters: {sodium_channel/g_Na: 1 parsec}\n"),
             Catch::Contains("milliS_per_cm2"));
  CHECK_THAT(error_of("cell:\n  g_na: 100\n  parameters: {sodium_channel/g_Na: 90}\n"),
             Catch::Contains("set twice: also by cell.g_na"));
  CHECK_THAT(error_of("cell: {model: shorten_2006}\n"),
             Catch::StartsWith("c.yaml:1:15: cell.model: 'shorten_2006' is not a built-in cell model") &&
                 Catch::Contains("hodgkin_huxley_1952"));
  CHECK_THAT(error_of("cell: {model: " MUSCLE_EMG_SOURCE_DIR "/tests/unit/cell/missing.cellml}\n"),
             Catch::Contains("cannot read"));
  CHECK_THAT(
      error_of("cell: {vm: membrane/Vm}\n"),
      Catch::Contains("cell.vm: 'membrane/Vm' is not a state") && Catch::Contains("nearest: membrane/V"));
  CHECK_THAT(error_of("cell: {stimulus_current: membrane/i_Na}\n"), Catch::Contains("membrane/i_Stim"));
  CHECK(model_of("cell: {stimulus_current: i_Stim}\n").name() == "hodgkin_huxley_1952");
}

TEST_CASE("cell keys: another model refuses the HH short names and a Cm it does not have", "[cell]") {
  static const ParameterRegistry registry = cell_registry();
  auto error = [&](const std::string& yaml) -> std::string {
    try {
      make_cell_model(Scenario::from_text(yaml, "t.yaml", {}, registry), toy);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  CHECK(make_cell_model(Scenario::from_text("{}", "t.yaml", {}, registry), toy).name() == "toy");
  CHECK_THAT(error("cell:\n  temperature: 30\n"),
             Catch::StartsWith("t.yaml:2:16: cell.temperature: a parameter of the hodgkin_huxley_1952 model; "
                               "cell.model is toy (expected cell.parameters:"));
  CHECK_THAT(error("cell: {g_na: 30}\n"),
             Catch::Contains("cell.g_na: a parameter of the hodgkin_huxley_1952"));
  CHECK_THAT(error("cell: {capacitance: 2}\n"),
             Catch::Contains("the model toy has no capacitance parameter"));
  CHECK_THAT(error("cell: {parameters: {cell/g: 1}}\n"), Catch::Contains("unknown parameter"));
  CHECK(make_cell_model(Scenario::from_text("cell: {vm: w}\n", "t.yaml", {}, registry), toy).vm_state() == 1);
}

TEST_CASE("cell keys: output states by role, name and 'all'", "[cell]") {
  static const ParameterRegistry registry = cell_registry();
  const CellModel hh = shipped_cell_model();
  auto states = [&](const std::string& yaml) {
    return output_state_indices(Scenario::from_text(yaml, "o.yaml", {}, registry), "output.states", hh);
  };
  CHECK(states("{}") == std::vector<int>{0});
  CHECK(states("output: {states: [Vm, n, sodium_channel_m_gate/m, n]}") == std::vector<int>{0, 3, 1});
  CHECK(states("output: {states: [h, all]}") == std::vector<int>{2, 0, 1, 3});
  try {
    states("output:\n  states: [Vm, hh]\n");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("o.yaml:2:11: output.states: 'hh' is not a state") &&
                             Catch::Contains("nearest: sodium_channel_h_gate/h"));
  }
}

TEST_CASE("single cell: Heun at the fibers' step and cell.integrator cvode against the tests' CVODE",
          "[cell]") {
  const CellModel model = shipped_cell_model();
  const test::Pulse pulse{1.2, 0.6, 20.0};  // edges on whole Heun steps of 1.5 us
  const CellPulse cell_pulse{false, pulse.start, pulse.duration, pulse.amplitude};
  const double end = 12.0, interval = 0.012;  // 8 Heun steps
  CellIntegratorParameters cvode{CellIntegratorParameters::Kind::cvode, 1e-10, 1e-10};
  const CellTrace accurate = solve_single_cell(model, cvode, cell_pulse, end, 0.0015, interval);
  const CellTrace heun = solve_single_cell(model, {}, cell_pulse, end, 0.0015, interval);
  // The tests' own CVODE (tests/unit/cell/single_cell.cpp, on HodgkinHuxley1952 directly).
  const test::Trace reference =
      test::solve_cvode(HodgkinHuxley1952{HodgkinHuxleyParameters{}}, pulse, end, interval, 1e-10);
  REQUIRE(accurate.times.size() == reference.times.size());
  REQUIRE(heun.times.size() == reference.times.size());
  double cvode_error = 0, heun_error = 0, peak = -1e9, heun_peak = -1e9;
  for (std::size_t k = 0; k < reference.times.size(); ++k) {
    CHECK(accurate.times[k] == Approx(reference.times[k]).margin(1e-12));
    CHECK(heun.times[k] == Approx(reference.times[k]).margin(1e-12));
    cvode_error = std::max(cvode_error, std::abs(accurate.states[k][0] - reference.states[k][0]));
    heun_error = std::max(heun_error, std::abs(heun.states[k][0] - reference.states[k][0]));
    peak = std::max(peak, accurate.states[k][0]);
    heun_peak = std::max(heun_peak, heun.states[k][0]);
  }
  INFO("max |Vm_cvode - Vm_ref| " << cvode_error << " mV, max |Vm_heun - Vm_ref| " << heun_error << " mV");
  CHECK(peak > 20.0);  // an action potential (HH peaks near +30 mV)
  CHECK(cvode_error < 1e-4);
  CHECK(heun_error < 0.5);  // the bound for a model at its documented step
  CHECK(std::abs(heun_peak - peak) < 0.2);
}
