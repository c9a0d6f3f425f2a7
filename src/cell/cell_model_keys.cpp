#include "muscle_emg/cell/cell_model_keys.hpp"

#include <fmt/format.h>

#include <mpi.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>

#include "muscle_emg/cell/cell_kernel_plugin.hpp"
#include "muscle_emg/cell/cellml_codegen.hpp"
#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/cell/shipped_cell_kernels.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

constexpr const char* hodgkin_huxley = "hodgkin_huxley_1952";

// The HH model's parameters by their short scenario names (HodgkinHuxleyParameters::declare),
// and the kernel parameter each one sets.
struct ShortName {
  const char* key;
  const char* parameter;
};
constexpr ShortName hh_short_names[] = {
    {"cell.capacitance", "membrane/Cm"},
    {"cell.resting_potential", "membrane/E_R"},
    {"cell.g_na", "sodium_channel/g_Na"},
    {"cell.g_k", "potassium_channel/g_K"},
    {"cell.g_l", "leakage_current/g_L"},
    {"cell.e_na_offset", "sodium_channel/E_Na_offset"},
    {"cell.e_k_offset", "potassium_channel/E_K_offset"},
    {"cell.e_l_offset", "leakage_current/E_L_offset"},
    {"cell.temperature", "temperature/T"},
    {"cell.q10", "temperature/Q10"},
    {"cell.reference_temperature", "temperature/T_ref"},
};

// CellML units names whose dimension this build knows: the model's unit is `factor` internal
// units (units.hpp) of `dimension`.
struct KnownUnits {
  const char* name;
  Dimension dimension;
  double factor;
};
constexpr KnownUnits known_units[] = {
    {"millivolt", Dimension::voltage, 1.0},
    {"volt", Dimension::voltage, 1e3},
    {"millisecond", Dimension::time, 1.0},
    {"second", Dimension::time, 1e3},
    {"per_millisecond", Dimension::frequency, 1e3},
    {"milliS_per_cm2", Dimension::conductance_density, 1.0},
    {"microF_per_cm2", Dimension::capacitance_density, 1.0},
    {"microA_per_cm2", Dimension::current_density, 1.0},
    {"centi_metre", Dimension::length, 1.0},
    {"micrometre", Dimension::length, 1e-4},
    {"celsius", Dimension::temperature, 1.0},
    {"dimensionless", Dimension::none, 1.0},
};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::optional<double> bare_number(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  while (end && (*end == ' ' || *end == '\t')) ++end;
  if (end == begin || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

void declare_cell_keys(ParameterRegistry& r) {
  r.string("cell.model", std::string(hodgkin_huxley),
           "The cell model at every fiber node: the name of a built-in model (" +
               joined(shipped_cell_kernel_names()) +
               "; docs/cell.md), or a CellML file FILE.cellml, generated and compiled into a cached plugin "
               "at start-up (docs/cell_plugin.md).");
  r.quantity_map("cell.parameters",
                 "The model's parameters by their CellML names, {component/variable: value}, e.g. "
                 "{sodium_channel/g_Na: 100 mS/cm^2}; a value's unit must fit the model's (a bare number is "
                 "in the model's units); unknown names are errors.");
  r.string("cell.vm", std::string(),
           "The state that is the membrane potential, by name (component/variable); empty: the model's.");
  r.string(
      "cell.stimulus_current", std::string(),
      "The model's variable that the stimulus protocol (fiber.stimuli, motor units) replaces; empty: the "
      "model's (e.g. membrane/i_Stim of hodgkin_huxley_1952).");
  r.choice(
      "cell.integrator", {"heun", "cvode"}, "heun",
      "How a cell's equations are integrated: heun (explicit, fiber.dt_0d; the default) or cvode (SUNDIALS "
      "CVODE, BDF with a dense Newton solver, per cell, restarted every fiber.dt_0d with adaptive steps "
      "inside: the accurate reference for --single-cell and small fiber runs, far dearer than heun).");
  r.string("cell.plugin_cache", std::string(),
           "Folder of the compiled plugins of cell.model: FILE.cellml (one per file content, generator and "
           "compiler; docs/cell_plugin.md); empty: $MUSCLE_EMG_CACHE, else $XDG_CACHE_HOME/muscle-emg, else "
           "~/.cache/muscle-emg.");
  r.real("cell.rtol", Dimension::none, 1e-8, Range::between(1e-14, 1e-2),
         "Relative tolerance of cell.integrator: cvode; 1e-14 (near double precision) to 1e-2.");
  r.real("cell.atol", Dimension::none, 1e-8, Range::between(1e-16, 1),
         "Absolute tolerance of cell.integrator: cvode, in each state's units; 1e-16 to 1.");
  // The Hodgkin-Huxley model's parameters by short name (cell.capacitance serves every model).
  HodgkinHuxleyParameters::declare(r);
}

double parameter_value(const std::string& text, const std::string& units) {
  if (const auto v = bare_number(text)) return *v;
  for (const KnownUnits& k : known_units) {
    if (units != k.name) continue;
    std::string why;
    const auto q = parse_quantity(text, k.dimension, &why);
    if (!q) {
      const std::string accepted = accepted_units(k.dimension);
      throw InputError(fmt::format("'{}': {} (expected a number in the model's units {}{})", text, why, units,
                                   accepted.empty() ? "" : ", or with one of: " + accepted));
    }
    return *q / k.factor;
  }
  throw InputError(
      fmt::format("'{}': this build cannot convert into the model's units {} (expected a bare "
                  "number, in {})",
                  text, units, units));
}

const CellKernelTable& cell_kernel_of(const ScenarioView& s) {
  const std::string model = s.string("cell.model");
  if (const CellKernelTable* k = shipped_cell_kernel(model)) return *k;
  const bool file = model.size() > 7 && model.compare(model.size() - 7, 7, ".cellml") == 0;
  if (!file)
    s.fail("cell.model", "'" + model + "' is not a built-in cell model",
           "one of: " + joined(shipped_cell_kernel_names()) + ", or a FILE.cellml");
  s.check_readable_file("cell.model");
  // A user's CellML file: generated (the reader's errors name the file and line) and compiled
  // into a cached plugin by one rank per node, the others waiting (collective over
  // PETSC_COMM_WORLD the first time). Later calls in the same process (the dry-run's figures,
  // the summary) find the loaded kernel here: a plugin stays loaded for the whole process.
  CodegenOptions options;
  options.name = std::filesystem::path(model).stem().string();
  options.vm = s.string("cell.vm");
  options.stimulus = s.string("cell.stimulus_current");
  static std::map<std::string, const CellKernelTable*> loaded;
  const std::string hash = cellml_source_hash(model, options);
  if (const auto found = loaded.find(hash); found != loaded.end()) return *found->second;
  const std::string source = generate_cell_kernel_source(model, options);
  CellKernelPluginOptions plugin;
  plugin.name = options.name;
  plugin.origin = model;
  plugin.cache = s.string("cell.plugin_cache");
  const CellKernelTable& kernel = load_cell_kernel_plugin(source, hash, MPI_COMM_WORLD, plugin);
  loaded.emplace(hash, &kernel);
  return kernel;
}

CellModel shipped_cell_model(const std::string& name) {
  const CellKernelTable* k = shipped_cell_kernel(name);
  MUSCLE_EMG_VERIFY(k != nullptr, "no built-in cell model " + name);
  return CellModel(*k);
}

CellModel make_cell_model(const ScenarioView& s) { return make_cell_model(s, cell_kernel_of(s)); }

CellModel make_cell_model(const ScenarioView& s, const CellKernelTable& kernel) {
  const CellModel model(kernel);
  const bool hh = kernel.name == std::string(hodgkin_huxley);
  std::vector<double> parameters = model.parameters();
  std::vector<bool> set_by(parameters.size(), false);
  // The HH short names, by the parameter each names (so that any kernel of this name, the
  // hand-written one or one generated from the CellML file, takes them): for HH every one the
  // kernel has applies (its default is the model's; one given that the kernel lacks is an error);
  // for another model one that is given is an error, cell.capacitance aside.
  if (hh) {
    HodgkinHuxleyParameters::from(s);  // its checks (a rest state exists)
    for (const ShortName& n : hh_short_names) {
      if (const auto p = model.find_parameter(n.parameter)) {
        parameters[static_cast<std::size_t>(*p)] = s.real(n.key);
      } else if (s.given(n.key)) {
        s.fail(n.key, fmt::format("this {} kernel has no parameter {}", kernel.name, n.parameter),
               "cell.parameters with its names (docs/cell.md)");
      }
    }
  } else {
    for (const ShortName& n : hh_short_names) {
      if (std::string(n.key) == "cell.capacitance" || !s.given(n.key)) continue;
      s.fail(n.key,
             fmt::format("a parameter of the hodgkin_huxley_1952 model; cell.model is {}", kernel.name),
             "cell.parameters: {component/variable: value} with the names of " + std::string(kernel.name) +
                 " (docs/cell.md)");
    }
  }
  for (const auto& [name, text] : s.quantity_map("cell.parameters")) {
    const std::string key = "cell.parameters." + name;
    const auto p = model.find_parameter(name);
    if (!p) {
      std::string hint = "a parameter of " + std::string(kernel.name) +
                         "; nearest: " + joined(model.nearest_parameters(name));
      if (model.find_state(name)) hint += " (" + name + " is a state, not a parameter)";
      s.fail(key, "unknown parameter of the cell model", hint);
    }
    if (hh) {
      for (const ShortName& n : hh_short_names)
        if (model.parameter_name(*p) == n.parameter && s.given(n.key))
          s.fail(key, std::string("set twice: also by ") + n.key, "one of the two");
    }
    try {
      parameters[static_cast<std::size_t>(*p)] = parameter_value(text, model.parameter_units(*p));
    } catch (const InputError& e) {
      s.fail(key, e.what());
    }
    set_by[static_cast<std::size_t>(*p)] = true;
  }
  if (!hh && s.given("cell.capacitance")) {
    const int cm = kernel.capacitance_parameter;
    if (cm < 0)
      s.fail("cell.capacitance", std::string("the model ") + kernel.name + " has no capacitance parameter",
             "no cell.capacitance: its equations fix Cm");
    if (set_by[static_cast<std::size_t>(cm)])
      s.fail("cell.capacitance", "set twice: also by cell.parameters." + model.parameter_name(cm),
             "one of the two");
    parameters[static_cast<std::size_t>(cm)] = s.real("cell.capacitance");
  }
  int vm = -1;
  if (const std::string name = s.string("cell.vm"); !name.empty()) {
    const auto v = model.find_state(name);
    if (!v)
      s.fail("cell.vm", "'" + name + "' is not a state of " + std::string(kernel.name),
             "a state name; nearest: " + joined(model.nearest_states(name)));
    vm = *v;
  }
  if (const std::string name = s.string("cell.stimulus_current"); !name.empty()) {
    const std::string own = model.stimulus_variable();
    const bool same =
        name == own || (name.find('/') == std::string::npos && own.size() > name.size() &&
                        own.compare(own.size() - name.size() - 1, std::string::npos, "/" + name) == 0);
    if (!same)
      s.fail("cell.stimulus_current",
             "'" + name + "': the compiled kernel of " + std::string(kernel.name) +
                 " takes the stimulus in " + own +
                 " (another variable needs the model generated again: give its CellML file, e.g. "
                 "inputs/models/..., as cell.model)",
             own + ", or empty");
  }
  return CellModel(kernel, std::move(parameters), vm);
}

std::vector<int> output_state_indices(const ScenarioView& s, const std::string& key, const CellModel& cell) {
  std::vector<int> out;
  auto add = [&](int state) {
    if (std::find(out.begin(), out.end(), state) == out.end()) out.push_back(state);
  };
  for (const std::string& name : s.strings(key)) {
    if (name == "all") {
      for (int i = 0; i < cell.state_count(); ++i) add(i);
      continue;
    }
    const auto state = cell.find_output_state(name);
    if (!state)
      s.fail(key, "'" + name + "' is not a state of the cell model " + cell.name(),
             "Vm, all, or state names; nearest: " + joined(cell.nearest_states(name)));
    add(*state);
  }
  return out;
}

CellIntegratorParameters CellIntegratorParameters::from(const ScenarioView& s) {
  CellIntegratorParameters p;
  p.kind = s.string("cell.integrator") == "cvode" ? Kind::cvode : Kind::heun;
  p.rtol = s.real("cell.rtol");
  p.atol = s.real("cell.atol");
  return p;
}

}  // namespace muscle_emg
