#include "kernel_trace.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace muscle_emg::test {
namespace {

void check(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string("CVODE: ") + what + " failed, flag " + std::to_string(flag));
}

long steps_of(double interval, double dt) {
  const double k = interval / dt;
  const long steps = std::lround(k);
  if (std::abs(k - static_cast<double>(steps)) > 1e-9 * std::max(1.0, k))
    throw std::invalid_argument("kernel_trace: " + std::to_string(interval) + " ms is not a multiple of dt");
  return steps;
}

struct Problem {
  const CellKernelTable* kernel;
  std::vector<double> parameters;
  double i_stim = 0.0;
  std::vector<double> dydt;
};

int rhs(double t, N_Vector y, N_Vector ydot, void* data) {
  auto* p = static_cast<Problem*>(data);
  p->kernel->rhs(p->parameters.data(), t, N_VGetArrayPointer(y), p->i_stim, N_VGetArrayPointer(ydot));
  return 0;
}

int roots(double t, N_Vector y, double* g, void* data) {
  auto* p = static_cast<Problem*>(data);
  p->kernel->rhs(p->parameters.data(), t, N_VGetArrayPointer(y), p->i_stim, p->dydt.data());
  g[0] = p->dydt[static_cast<std::size_t>(p->kernel->vm_state)];
  return 0;
}

}  // namespace

KernelTrace kernel_cvode(const CellKernelTable& kernel, const KernelPulse& pulse, double end_time,
                         double sample_interval, double rtol) {
  const int n = kernel.state_count;
  const int vm = kernel.vm_state;
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  N_Vector y = N_VNew_Serial(n, ctx);
  N_Vector atol = N_VNew_Serial(n, ctx);
  for (int k = 0; k < n; ++k) {
    N_VGetArrayPointer(y)[k] = kernel.initial_states[k];
    N_VGetArrayPointer(atol)[k] = rtol * std::max(std::abs(kernel.initial_states[k]), 1e-3);
  }
  SUNMatrix jacobian = SUNDenseMatrix(n, n, ctx);
  SUNLinearSolver solver = SUNLinSol_Dense(y, jacobian, ctx);
  void* cvode = CVodeCreate(CV_BDF, ctx);
  Problem problem{
      &kernel,
      std::vector<double>(kernel.default_parameters, kernel.default_parameters + kernel.parameter_count), 0.0,
      std::vector<double>(static_cast<std::size_t>(n))};
  check(CVodeInit(cvode, rhs, 0.0, y), "CVodeInit");
  check(CVodeSVtolerances(cvode, rtol, atol), "CVodeSVtolerances");
  check(CVodeSetUserData(cvode, &problem), "CVodeSetUserData");
  check(CVodeSetLinearSolver(cvode, solver, jacobian), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(cvode, 10000000), "CVodeSetMaxNumSteps");
  check(CVodeRootInit(cvode, 1, roots), "CVodeRootInit");
  int direction = -1;  // dVm/dt falls through 0: a maximum
  check(CVodeSetRootDirection(cvode, &direction), "CVodeSetRootDirection");

  KernelTrace trace;
  const double edges[] = {pulse.start, pulse.start + pulse.duration, end_time};
  const double stimulus[] = {0.0, pulse.amplitude, 0.0};
  double t = 0.0;
  long next_sample = 0;
  for (int segment = 0; segment < 3; ++segment) {
    const double segment_end = std::min(edges[segment], end_time);
    if (segment_end <= t) continue;
    problem.i_stim = stimulus[segment];
    check(CVodeReInit(cvode, t, y), "CVodeReInit");
    check(CVodeSetStopTime(cvode, segment_end), "CVodeSetStopTime");
    while (t < segment_end) {
      const double sample_time = static_cast<double>(next_sample) * sample_interval;
      const bool is_sample = sample_time <= segment_end * (1 + 1e-14);
      const double target = is_sample ? sample_time : segment_end;
      if (target > t) {
        const int flag = CVode(cvode, target, y, &t, CV_NORMAL);
        check(flag, "CVode");
        if (flag == CV_ROOT_RETURN) {
          const double v = N_VGetArrayPointer(y)[vm];
          if (v > 0.0 && !(v <= trace.peak_vm)) {
            trace.peak_time = t;
            trace.peak_vm = v;
          }
          continue;
        }
      }
      if (is_sample) {
        const double* s = N_VGetArrayPointer(y);
        trace.times.push_back(sample_time);
        trace.states.emplace_back(s, s + n);
        ++next_sample;
      }
      t = target;
    }
  }
  CVodeFree(&cvode);
  SUNLinSolFree(solver);
  SUNMatDestroy(jacobian);
  N_VDestroy(atol);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
  return trace;
}

KernelTrace kernel_heun(const CellKernelTable& kernel, const KernelPulse& pulse, double end_time,
                        double sample_interval, double dt) {
  const int n = kernel.state_count;
  const int vm = kernel.vm_state;
  const long on = steps_of(pulse.start, dt), off = on + steps_of(pulse.duration, dt);
  const long steps = steps_of(end_time, dt), every = steps_of(sample_interval, dt);
  std::vector<double> y(kernel.initial_states, kernel.initial_states + n);
  std::vector<double*> pointers;
  for (auto& v : y) pointers.push_back(&v);
  const std::vector<double> parameters(kernel.default_parameters,
                                       kernel.default_parameters + kernel.parameter_count);
  KernelTrace trace;
  double v_before = y[static_cast<std::size_t>(vm)], v_prev = v_before;
  for (long k = 0;; ++k) {
    if (k % every == 0) {
      trace.times.push_back(static_cast<double>(k) * dt);
      trace.states.push_back(y);
    }
    if (k == steps) break;
    const double amplitude = pulse.amplitude;
    const double t = static_cast<double>(k) * dt;
    kernel.heun_step(parameters.data(), t, dt, 1, pointers.data(),
                     (k >= on && k < off) ? &amplitude : nullptr);
    if (!std::all_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); })) break;
    const double v = y[static_cast<std::size_t>(vm)];
    if (k > 0 && v_prev > v_before && v_prev >= v && v_prev > 0.0) {
      const double curvature = v_before - 2.0 * v_prev + v;
      const double offset = 0.5 * (v_before - v) / curvature;
      const double peak = v_prev - 0.25 * (v_before - v) * offset;
      if (!(peak <= trace.peak_vm)) {
        trace.peak_time = t + offset * dt;
        trace.peak_vm = peak;
      }
    }
    v_before = v_prev;
    v_prev = v;
  }
  return trace;
}

double max_state_difference(const KernelTrace& a, const KernelTrace& b, int s) {
  double worst = 0.0;
  const std::size_t count = std::min(a.times.size(), b.times.size());
  for (std::size_t i = 0; i < count; ++i) {
    if (std::abs(a.times[i] - b.times[i]) > 1e-9) throw std::invalid_argument("traces at different times");
    worst = std::max(
        worst, std::abs(a.states[i][static_cast<std::size_t>(s)] - b.states[i][static_cast<std::size_t>(s)]));
  }
  return count == 0 ? HUGE_VAL : worst;
}

}  // namespace muscle_emg::test
