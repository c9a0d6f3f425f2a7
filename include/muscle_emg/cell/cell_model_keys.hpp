#pragma once
/// @file
/// The cell model of a scenario: the `cell.` keys and the CellModel they make.
///
///   cell.model              a built-in model's name (shipped_cell_kernels.hpp; default
///                           hodgkin_huxley_1952) or a FILE.cellml (not yet supported: a located error)
///   cell.parameters         {component/variable: value with unit}: the model's parameters, each
///                           value's unit checked against the model's (CellML) units where this
///                           build knows them; a bare number is in the model's units
///   cell.vm                 the state that is Vm ("" = the model's)
///   cell.stimulus_current   the model's variable that the stimulus protocol replaces ("" = the
///                           model's; a compiled kernel has it built in)
///   cell.capacitance        Cm; the model's own unless given
///   cell.temperature, q10, reference_temperature, g_na, g_k, g_l, resting_potential,
///   e_na_offset, e_k_offset, e_l_offset
///                           the Hodgkin-Huxley model's parameters by their short names (as before
///                           cell.model existed); refused, located, for other models
///   cell.integrator         heun (the default) or cvode (SUNDIALS BDF per cell: --single-cell and
///                           small fiber runs); cell.rtol, cell.atol its tolerances
///
/// All functions are serial and throw located InputErrors for bad input.

#include <string>
#include <vector>

#include "muscle_emg/cell/cell_kernel_abi.h"
#include "muscle_emg/cell/cell_model.hpp"

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

/// Declares the cell.* keys (the HH short names included).
void declare_cell_keys(ParameterRegistry& registry);

/// The kernel that `cell.model` names: a built-in one, else (a FILE.cellml) a located error for
/// now. The hook for the plugin loader: a FILE.cellml compiles and loads here.
const CellKernelTable& cell_kernel_of(const ScenarioView& scenario);

/// The scenario's cell model: cell_kernel_of() with cell.parameters, the HH short keys,
/// cell.capacitance and cell.vm applied (each checked, located).
CellModel make_cell_model(const ScenarioView& scenario);
/// The same for a given kernel (the scenario's cell.model is not consulted).
CellModel make_cell_model(const ScenarioView& scenario, const CellKernelTable& kernel);

/// A built-in model with its defaults (tests, benchmarks). Throws RuntimeError for an unknown name.
CellModel shipped_cell_model(const std::string& name = "hodgkin_huxley_1952");

/// How one cell is integrated (cell.integrator).
struct CellIntegratorParameters {
  enum class Kind { heun, cvode };
  Kind kind = Kind::heun;
  double rtol = 1e-8;  ///< CVODE relative tolerance
  double atol = 1e-8;  ///< CVODE absolute tolerance (in each state's units)
  static CellIntegratorParameters from(const ScenarioView& scenario);
};

/// The states that the string-list key `key` of `view` names (output.states, fiber.probes[].states):
/// "Vm", state names as CellModel::find_output_state takes them, or "all" (every state, in the
/// model's order); in the order given, each once. Located InputError with the nearest names for
/// one that is not a state.
std::vector<int> output_state_indices(const ScenarioView& view, const std::string& key,
                                      const CellModel& cell);

/// The value [model units] of `text` for a parameter whose CellML units are `units`: a bare
/// number as it stands, a quantity with a unit converted when this build knows `units`'
/// dimension. Throws InputError (unlocated: "what (expected ...)") otherwise.
double parameter_value(const std::string& text, const std::string& units);

}  // namespace muscle_emg
