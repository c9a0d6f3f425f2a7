#include "muscle_emg/cell/cell_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "muscle_emg/util/edit_distance.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

std::string variable_of(const std::string& name) {
  const auto slash = name.rfind('/');
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

// `name` among `names` ("component/variable", or the variable alone when exactly one has it).
std::optional<int> find_name(const char* const* names, int count, const std::string& name) {
  std::optional<int> by_variable;
  int matches = 0;
  for (int i = 0; i < count; ++i) {
    if (name == names[i]) return i;
    if (name.find('/') == std::string::npos && variable_of(names[i]) == name) {
      by_variable = i;
      ++matches;
    }
  }
  return matches == 1 ? by_variable : std::nullopt;
}

// The names nearest to `name` (edit distance, comparing the variable alone too).
std::vector<std::string> nearest(const char* const* names, int count, const std::string& name,
                                 std::size_t wanted) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (int i = 0; i < count; ++i) {
    const std::string n = names[i];
    const std::size_t d =
        std::min(edit_distance(n, name), edit_distance(variable_of(n), variable_of(name)) + 1);
    scored.emplace_back(d, n);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scored.size() && i < wanted; ++i) out.push_back(scored[i].second);
  return out;
}

// Solves A x = b (n x n, row-major) in place by Gaussian elimination with partial pivoting;
// false when A is singular to working precision (relative to its largest entry).
bool solve_dense(std::vector<double>& a, std::vector<double>& b, std::size_t n) {
  double scale = 0;
  for (const double v : a) scale = std::max(scale, std::abs(v));
  if (!(scale > 0)) return false;
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (std::abs(a[r * n + c]) > std::abs(a[pivot * n + c])) pivot = r;
    if (!(std::abs(a[pivot * n + c]) > 1e-13 * scale)) return false;
    if (pivot != c) {
      for (std::size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[pivot * n + k]);
      std::swap(b[c], b[pivot]);
    }
    for (std::size_t r = c + 1; r < n; ++r) {
      const double f = a[r * n + c] / a[c * n + c];
      if (f == 0) continue;
      for (std::size_t k = c; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
      b[r] -= f * b[c];
    }
  }
  for (std::size_t c = n; c-- > 0;) {
    double s = b[c];
    for (std::size_t k = c + 1; k < n; ++k) s -= a[c * n + k] * b[k];
    b[c] = s / a[c * n + c];
  }
  return true;
}

}  // namespace

CellModel::CellModel(const CellKernelTable& kernel, std::vector<double> parameters, int vm_state)
    : kernel_(&kernel), parameters_(std::move(parameters)) {
  MUSCLE_EMG_VERIFY(
      kernel.abi_version == MUSCLE_EMG_CELL_KERNEL_ABI,
      fmt::format("cell model {}: kernel ABI version {}, this build reads version {} (rebuild "
                  "the model's plugin)",
                  kernel.name ? kernel.name : "?", kernel.abi_version, MUSCLE_EMG_CELL_KERNEL_ABI));
  MUSCLE_EMG_VERIFY(kernel.state_count > 0 && kernel.heun_step && kernel.rhs,
                    std::string("cell model ") + kernel.name + ": a kernel table without states or step");
  if (parameters_.empty())
    parameters_.assign(kernel.default_parameters, kernel.default_parameters + kernel.parameter_count);
  MUSCLE_EMG_VERIFY(parameters_.size() == static_cast<std::size_t>(kernel.parameter_count),
                    fmt::format("cell model {}: {} parameters given, the kernel has {}", kernel.name,
                                parameters_.size(), kernel.parameter_count));
  vm_state_ = vm_state >= 0 ? vm_state : kernel.vm_state;
  MUSCLE_EMG_VERIFY(vm_state_ >= 0 && vm_state_ < kernel.state_count,
                    std::string("cell model ") + kernel.name + ": Vm is not one of its states");

  // The rest state next to the initial values: Newton on f(y) = rhs(0, y, 0) with a central
  // difference Jacobian. Already at rest (|f| < 1e-12 per ms in every state): kept bit for bit.
  const auto n = static_cast<std::size_t>(kernel.state_count);
  const std::vector<double> start(kernel.initial_states, kernel.initial_states + n);
  initial_ = start;
  std::vector<double> y = start, f(n), fp(n), fm(n), jacobian(n * n);
  auto residual = [&](const std::vector<double>& at, std::vector<double>& out) {
    rhs(0.0, at.data(), 0.0, out.data());
    double worst = 0;
    for (const double v : out) worst = std::max(worst, std::isfinite(v) ? std::abs(v) : INFINITY);
    return worst;
  };
  if (residual(y, f) < 1e-12) return;
  for (int iteration = 0; iteration < 50; ++iteration) {
    for (std::size_t j = 0; j < n; ++j) {
      const double h = 1e-7 * std::max(1.0, std::abs(y[j]));
      std::vector<double> yp = y, ym = y;
      yp[j] += h;
      ym[j] -= h;
      residual(yp, fp);
      residual(ym, fm);
      for (std::size_t i = 0; i < n; ++i) jacobian[i * n + j] = (fp[i] - fm[i]) / (2 * h);
    }
    std::vector<double> step = f;
    if (!solve_dense(jacobian, step, n)) return;  // singular: start at the initial values
    // At most 5 mV in Vm per step (the whole step scaled): the rates are steep functions of Vm.
    const auto v = static_cast<std::size_t>(vm_state_);
    const double damping = std::min(1.0, 5.0 / std::max(std::abs(step[v]), 1e-300));
    for (double& s : step) s *= damping;
    double largest = 0;
    for (std::size_t i = 0; i < n; ++i) {
      y[i] -= step[i];
      largest = std::max(largest, std::abs(step[i]) / std::max(1.0, std::abs(y[i])));
    }
    const double r = residual(y, f);
    if (!std::isfinite(r)) return;
    if (largest < 1e-13 || r < 1e-12) {
      if (std::abs(y[v]) < 500.0) initial_ = y;
      return;
    }
  }
}

std::optional<int> CellModel::find_state(const std::string& name) const {
  return find_name(kernel_->state_names, kernel_->state_count, name);
}

std::optional<int> CellModel::find_parameter(const std::string& name) const {
  return find_name(kernel_->parameter_names, kernel_->parameter_count, name);
}

std::vector<std::string> CellModel::nearest_parameters(const std::string& name, std::size_t count) const {
  return nearest(kernel_->parameter_names, kernel_->parameter_count, name, count);
}

std::vector<std::string> CellModel::nearest_states(const std::string& name, std::size_t count) const {
  return nearest(kernel_->state_names, kernel_->state_count, name, count);
}

std::string CellModel::field_name(int s) const {
  if (s == vm_state_) return "Vm";
  const std::string full = state_name(s), variable = variable_of(full);
  int same = 0;
  for (int i = 0; i < state_count(); ++i) same += variable_of(state_name(i)) == variable;
  if (same == 1 && variable != "Vm") return variable;
  std::string out = full;
  std::replace(out.begin(), out.end(), '/', ':');
  return out;
}

std::optional<int> CellModel::find_output_state(const std::string& name) const {
  if (name == "Vm") return vm_state_;
  for (int i = 0; i < state_count(); ++i)
    if (field_name(i) == name) return i;
  return find_state(name);
}

double CellModel::capacitance() const {
  const int p = kernel_->capacitance_parameter;
  return p >= 0 ? parameters_[static_cast<std::size_t>(p)] : 1.0;
}

CellModel CellModel::with_parameter(int p, double value) const {
  std::vector<double> changed = parameters_;
  changed.at(static_cast<std::size_t>(p)) = value;
  return CellModel(*kernel_, std::move(changed), vm_state_);
}

}  // namespace muscle_emg
