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
  explicit CellModel(const CellKernelTable& kernel, std::vector<double> parameters = {});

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
  int vm_state() const { return kernel_->vm_state; }

  int parameter_count() const { return kernel_->parameter_count; }
  std::string parameter_name(int p) const { return kernel_->parameter_names[p]; }
  std::optional<int> find_parameter(const std::string& name) const;
  double parameter(int p) const { return parameters_[static_cast<std::size_t>(p)]; }
  const std::vector<double>& parameters() const { return parameters_; }

  /// Cm [uF/cm^2] (the parameter's value; 1 when the model has none).
  double capacitance() const;
  /// Whether the model has a temperature parameter (the heat-block check applies only then).
  bool has_temperature() const { return kernel_->temperature_parameter >= 0; }

  /// The state every fiber node starts from: the file's initial values, or, where the model
  /// rests elsewhere, its rest state (see the implementation).
  std::vector<double> initial_state() const;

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
};

}  // namespace muscle_emg
