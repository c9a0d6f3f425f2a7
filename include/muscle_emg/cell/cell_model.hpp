#pragma once
/// @file
/// A cell model as the rest of muscle-emg sees it: a compiled kernel (CellKernelTable, see
/// cell_kernel_abi.h) and the values of its parameters. Everything outside src/cell takes the
/// model's state count, names, units and roles (Vm, Cm, stimulus, temperature) from here, never
/// from a particular model.
///
/// One call advances a block of cells (struct of arrays), as MFEM's batched integrators do; the
/// inner loop is the generated kernel's, free of virtual calls.
///
/// Not collective; immutable after construction (thread-safe).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "muscle_emg/cell/cell_kernel_abi.h"

namespace muscle_emg {

class CellModel {
 public:
  /// `kernel` must outlive the model (shipped tables are static; plugins stay loaded).
  /// `parameters` in the table's order (parameter_count values); empty: the defaults.
  /// `vm_state`: the state that is Vm (cell.vm), -1: the kernel's. Throws RuntimeError for a
  /// table of another ABI version or inconsistent roles.
  explicit CellModel(const CellKernelTable& kernel, std::vector<double> parameters = {}, int vm_state = -1);

  const std::string name() const { return kernel_->name; }
  const std::string source_hash() const { return kernel_->source_hash; }
  const CellKernelTable& kernel() const { return *kernel_; }

  int state_count() const { return kernel_->state_count; }
  /// "component/variable" of state s.
  std::string state_name(int s) const { return kernel_->state_names[s]; }
  std::string state_units(int s) const { return kernel_->state_units[s]; }
  /// The index of the state named `name` ("component/variable", or the variable alone when that
  /// is unique), or nullopt.
  std::optional<int> find_state(const std::string& name) const;
  int vm_state() const { return vm_state_; }
  /// State s's name in output files and checkpoints: "Vm" for the Vm state, else the variable
  /// alone when no other state has that variable name (HH: m, h, n), else component:variable
  /// (':' since '/' separates HDF5 groups).
  std::string field_name(int s) const;
  /// The state named `name`: "Vm" (the role), a field_name(), or as find_state(); nullopt if none.
  std::optional<int> find_output_state(const std::string& name) const;
  /// The stimulus variable the kernels replace by i_stim ("component/variable").
  std::string stimulus_variable() const {
    return kernel_->stimulus_variable ? kernel_->stimulus_variable : "";
  }

  int parameter_count() const { return kernel_->parameter_count; }
  std::string parameter_name(int p) const { return kernel_->parameter_names[p]; }
  std::string parameter_units(int p) const { return kernel_->parameter_units[p]; }
  double default_parameter(int p) const { return kernel_->default_parameters[p]; }
  std::optional<int> find_parameter(const std::string& name) const;
  /// Up to `count` parameter (or state) names nearest to `name` (edit distance), for hints.
  std::vector<std::string> nearest_parameters(const std::string& name, std::size_t count = 3) const;
  std::vector<std::string> nearest_states(const std::string& name, std::size_t count = 3) const;
  double parameter(int p) const { return parameters_[static_cast<std::size_t>(p)]; }
  const std::vector<double>& parameters() const { return parameters_; }

  /// Cm [uF/cm^2] (the parameter's value; 1 when the model has none).
  double capacitance() const;
  /// Whether the model has a temperature parameter (the heat-block check applies only then).
  bool has_temperature() const { return kernel_->temperature_parameter >= 0; }
  /// The index of the temperature parameter, -1 when none.
  int temperature_parameter() const { return kernel_->temperature_parameter; }
  /// A copy with parameter p set to `value` (e.g. the heat-block check's temperatures).
  CellModel with_parameter(int p, double value) const;

  /// The state every fiber node starts from: the rest state next to the kernel's initial values
  /// (Newton on rhs = 0 without stimulus from them, Vm steps of at most 5 mV, kept when it
  /// converges), else the initial values themselves (a model with conserved quantities has a
  /// singular Jacobian: it starts where its file says). Computed once, at construction.
  const std::vector<double>& initial_state() const { return initial_; }
  /// The initial state's Vm [mV].
  double rest_vm() const { return initial_[static_cast<std::size_t>(vm_state_)]; }
  /// The potential whose upward crossing counts as firing: the initial (rest) Vm + 50 mV [mV].
  /// HH rests at -75 mV and peaks at +35 mV, Shorten 2007 at about -80 and +40 mV: 50 mV above
  /// rest lies in every action potential's upstroke and far above any subthreshold response.
  double firing_threshold() const { return rest_vm() + 50.0; }

  /// One Heun step of dt [ms] from t [ms] for `count` cells, in place; states[s] points at state
  /// s of the first cell; i_stim [uA/cm^2] per cell or nullptr.
  void heun_step(double t, double dt, std::size_t count, double* const* states, const double* i_stim) const {
    kernel_->heun_step(parameters_.data(), t, dt, count, states, i_stim);
  }
  /// dy/dt of one cell at time t [ms] (reference accuracy).
  void rhs(double t, const double* y, double i_stim, double* dydt) const {
    kernel_->rhs(parameters_.data(), t, y, i_stim, dydt);
  }

 private:
  const CellKernelTable* kernel_;
  std::vector<double> parameters_;
  int vm_state_ = 0;
  std::vector<double> initial_;
};

}  // namespace muscle_emg
