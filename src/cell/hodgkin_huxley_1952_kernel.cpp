// The hand-written Hodgkin-Huxley 1952 kernel (hodgkin_huxley_1952.cpp) behind the cell-kernel
// ABI (cell_kernel_abi.h), kept as the tests' independent reference of the generated kernel that
// the runs use (it is not registered among the shipped models: shipped_cell_kernels.cpp), so that the fiber
// solver, the checkpoint and the outputs see it as they will see a model generated from CellML: states and
// parameters by their CellML names (hodgkin_huxley_1952.cellml), Vm and Cm by role. The temperature factor is
// this project's extension (the CellML file has none): its three constants are parameters of this kernel, so
// the heat-block check applies to it. The parameter array maps one to one onto HodgkinHuxleyParameters, and
// heun_step() runs the same vectorized kernel on it: the results are those of HodgkinHuxley1952 bit for bit.
#include <algorithm>
#include <array>
#include <vector>

#include "muscle_emg/cell/cell_kernel_abi.h"
#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/cell/shipped_cell_kernels.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

// The parameter order of the table (and of hodgkin_huxley_parameter_array).
enum Parameter {
  cm,
  e_r,
  g_na,
  g_k,
  g_l,
  e_na_offset,
  e_k_offset,
  e_l_offset,
  temperature,
  q10,
  reference_temperature,
  parameter_count
};

constexpr const char* state_names[] = {"membrane/V", "sodium_channel_m_gate/m", "sodium_channel_h_gate/h",
                                       "potassium_channel_n_gate/n"};
constexpr const char* state_units[] = {"millivolt", "dimensionless", "dimensionless", "dimensionless"};
// membrane/Cm, membrane/E_R and the conductances as in the CellML file; the reversal potentials'
// offsets from E_R are literal numbers there (E_Na = E_R + 115 mV), named here; the temperature
// factor phi = Q10^((T - T_ref)/10) is the project's.
constexpr const char* parameter_names[] = {"membrane/Cm",
                                           "membrane/E_R",
                                           "sodium_channel/g_Na",
                                           "potassium_channel/g_K",
                                           "leakage_current/g_L",
                                           "sodium_channel/E_Na_offset",
                                           "potassium_channel/E_K_offset",
                                           "leakage_current/E_L_offset",
                                           "temperature/T",
                                           "temperature/Q10",
                                           "temperature/T_ref"};
constexpr const char* parameter_units[] = {
    "microF_per_cm2", "millivolt", "milliS_per_cm2", "milliS_per_cm2", "milliS_per_cm2", "millivolt",
    "millivolt",      "millivolt", "celsius",        "dimensionless",  "celsius"};

HodgkinHuxleyParameters from_array(const double* p) {
  HodgkinHuxleyParameters h;
  h.capacitance = p[cm];
  h.resting_potential = p[e_r];
  h.g_na = p[g_na];
  h.g_k = p[g_k];
  h.g_l = p[g_l];
  h.e_na_offset = p[e_na_offset];
  h.e_k_offset = p[e_k_offset];
  h.e_l_offset = p[e_l_offset];
  h.temperature = p[temperature];
  h.q10 = p[q10];
  h.reference_temperature = p[reference_temperature];
  return h;
}

const std::array<double, parameter_count>& defaults() {
  static const std::array<double, parameter_count> d = [] {
    const std::vector<double> v = hodgkin_huxley_parameter_array(HodgkinHuxleyParameters{});
    std::array<double, parameter_count> a{};
    std::copy(v.begin(), v.end(), a.begin());
    return a;
  }();
  return d;
}

// The rest state of the default constants (the file's initial values, -75 mV, 0.05, 0.6, 0.325,
// are not at rest: dVm/dt is 1.1 mV/ms there); the fibers have always started here.
const std::array<double, 4>& initial() {
  static const std::array<double, 4> rest = HodgkinHuxley1952(HodgkinHuxleyParameters{}).rest_state();
  return rest;
}

void heun_step(const double* parameters, double /*t*/, double dt, std::size_t count, double* const* states,
               const double* i_stim) {
  HodgkinHuxley1952(from_array(parameters))
      .heun_step(dt, count, states[0], states[1], states[2], states[3], i_stim);
}

void rhs(const double* parameters, double /*t*/, const double* y, double i_stim, double* dydt) {
  HodgkinHuxley1952(from_array(parameters)).rhs(y, i_stim, dydt);
}

CellKernelTable make_table() {
  CellKernelTable t{};
  t.abi_version = MUSCLE_EMG_CELL_KERNEL_ABI;
  t.name = "hodgkin_huxley_1952";
  // Not a hash of the CellML file: this kernel is hand-written. A restart checks name and hash,
  // so the generated kernel (another hash) will refuse this one's checkpoints, as it should.
  t.source_hash = "hand-written:hodgkin_huxley_1952.cpp:1";
  t.state_count = 4;
  t.state_names = state_names;
  t.state_units = state_units;
  t.initial_states = initial().data();
  t.parameter_count = parameter_count;
  t.parameter_names = parameter_names;
  t.parameter_units = parameter_units;
  t.default_parameters = defaults().data();
  t.vm_state = 0;
  t.capacitance_parameter = cm;
  t.temperature_parameter = temperature;
  t.stimulus_variable = "membrane/i_Stim";
  t.heun_step = heun_step;
  t.rhs = rhs;
  t.output_count = 0;
  t.output_names = nullptr;
  t.outputs = nullptr;
  return t;
}

}  // namespace

std::vector<double> hodgkin_huxley_parameter_array(const HodgkinHuxleyParameters& h) {
  std::vector<double> p(parameter_count);
  p[cm] = h.capacitance;
  p[e_r] = h.resting_potential;
  p[g_na] = h.g_na;
  p[g_k] = h.g_k;
  p[g_l] = h.g_l;
  p[e_na_offset] = h.e_na_offset;
  p[e_k_offset] = h.e_k_offset;
  p[e_l_offset] = h.e_l_offset;
  p[temperature] = h.temperature;
  p[q10] = h.q10;
  p[reference_temperature] = h.reference_temperature;
  return p;
}

HodgkinHuxleyParameters hodgkin_huxley_parameters(const std::vector<double>& parameters) {
  return from_array(parameters.data());
}

CellModel hodgkin_huxley_cell_model(const HodgkinHuxleyParameters& p) {
  // The shipped kernel (generated from inputs/models/hodgkin_huxley_1952_muscle_emg.cellml), its
  // parameters set by name: the one HH the runs use. This table's names are that file's.
  const CellKernelTable* shipped = shipped_cell_kernel("hodgkin_huxley_1952");
  MUSCLE_EMG_VERIFY(shipped != nullptr, "hodgkin_huxley_1952 is not built in");
  const CellModel model(*shipped);
  std::vector<double> values = model.parameters();
  const std::vector<double> mine = hodgkin_huxley_parameter_array(p);
  for (int i = 0; i < parameter_count; ++i) {
    const auto at = model.find_parameter(parameter_names[i]);
    MUSCLE_EMG_VERIFY(at.has_value(),
                      std::string("hodgkin_huxley_1952 has no parameter ") + parameter_names[i]);
    values[static_cast<std::size_t>(*at)] = mine[static_cast<std::size_t>(i)];
  }
  return CellModel(*shipped, std::move(values));
}

const CellKernelTable& hodgkin_huxley_1952_kernel() {
  static const CellKernelTable table = make_table();
  return table;
}

}  // namespace muscle_emg
