// A hand-written toy cell kernel for the plugin tests (tests/mpi/cell): FitzHugh-Nagumo,
//   dv/dt = v - v^3/3 - w + I_app + i_stim,   dw/dt = epsilon (v + a - b w),
// in the shape the CellML generator writes (one self-contained source, the ABI header included
// from the folder the loader writes it into). The test replaces TOY_ABI_VERSION, TOY_SOURCE_HASH and
// TOY_EPSILON before it hands the text to the loader.
#include <cstddef>

#include "muscle_emg/cell/cell_kernel_abi.h"

namespace {

const char* const state_names[] = {"fhn/v", "fhn/w"};
const char* const state_units[] = {"dimensionless", "dimensionless"};
const double initial_states[] = {-1.2, -0.6};
const char* const parameter_names[] = {"fhn/a", "fhn/b", "fhn/epsilon", "fhn/I_app"};
const char* const parameter_units[] = {"dimensionless", "dimensionless", "per_ms", "per_ms"};
const double default_parameters[] = {0.7, 0.8, TOY_EPSILON, 0.0};
const char* const output_names[] = {"active_stress"};

inline void derivatives(const double* p, double v, double w, double i_stim, double& dv, double& dw) {
  dv = v - v * v * v / 3.0 - w + p[3] + i_stim;
  dw = p[2] * (v + p[0] - p[1] * w);
}

void heun_step(const double* p, double, double dt, std::size_t count, double* const* states,
               const double* i_stim) {
  double* v = states[0];
  double* w = states[1];
#pragma omp simd
  for (std::size_t i = 0; i < count; ++i) {
    const double stim = i_stim != nullptr ? i_stim[i] : 0.0;
    double dv1, dw1, dv2, dw2;
    derivatives(p, v[i], w[i], stim, dv1, dw1);
    derivatives(p, v[i] + dt * dv1, w[i] + dt * dw1, stim, dv2, dw2);
    v[i] += 0.5 * dt * (dv1 + dv2);
    w[i] += 0.5 * dt * (dw1 + dw2);
  }
}

void rhs(const double* p, double, const double* y, double i_stim, double* dydt) {
  derivatives(p, y[0], y[1], i_stim, dydt[0], dydt[1]);
}

// The toy's "active stress" is its recovery variable squared.
void outputs(const double*, double, std::size_t count, const double* const* states, double* const* out) {
  for (std::size_t i = 0; i < count; ++i) out[0][i] = states[1][i] * states[1][i];
}

const CellKernelTable table = {
    .abi_version = TOY_ABI_VERSION,
    .name = "fitzhugh_nagumo",
    .source_hash = "TOY_SOURCE_HASH",
    .state_count = 2,
    .state_names = state_names,
    .state_units = state_units,
    .initial_states = initial_states,
    .parameter_count = 4,
    .parameter_names = parameter_names,
    .parameter_units = parameter_units,
    .default_parameters = default_parameters,
    .vm_state = 0,
    .capacitance_parameter = -1,
    .temperature_parameter = -1,
    .stimulus_variable = "fhn/I_app",
    .heun_step = heun_step,
    .rhs = rhs,
    .output_count = 1,
    .output_names = output_names,
    .outputs = outputs,
};

}  // namespace

extern "C" const CellKernelTable* muscle_emg_cell_kernel(void) { return &table; }
