#include "single_cell.hpp"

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
  if (std::abs(k - static_cast<double>(steps)) > 1e-9 * std::max(1.0, k)) {
    throw std::invalid_argument("single_cell: " + std::to_string(interval) + " ms is not a multiple of dt");
  }
  return steps;
}

struct CvodeProblem {
  const HodgkinHuxley1952* model;
  double i_stim;
  double threshold;  // E_R + 50 mV
};

int cvode_rhs(double, N_Vector y, N_Vector ydot, void* data) {
  const auto* p = static_cast<const CvodeProblem*>(data);
  p->model->rhs(N_VGetArrayPointer(y), p->i_stim, N_VGetArrayPointer(ydot));
  return 0;
}

// g0 = dVm/dt (a maximum where it falls through 0), g1 = Vm - threshold.
int cvode_roots(double, N_Vector y, double* g, void* data) {
  const auto* p = static_cast<const CvodeProblem*>(data);
  double dydt[4];
  p->model->rhs(N_VGetArrayPointer(y), p->i_stim, dydt);
  g[0] = dydt[0];
  g[1] = N_VGetArrayPointer(y)[0] - p->threshold;
  return 0;
}

/// The landmarks from a stream of events, in time order.
struct Landmarks {
  ActionPotential ap;
  double threshold;
  void maximum(double t, double vm) {
    if (vm <= threshold) return;
    if (ap.peaks++ == 0) {
      ap.peak_time = t;
      ap.peak_vm = vm;
    }
  }
  void crossing(double t, bool upwards) {
    if (upwards && std::isnan(ap.rise_time)) ap.rise_time = t;
    if (!upwards && !std::isnan(ap.rise_time) && std::isnan(ap.fall_time)) ap.fall_time = t;
  }
};

}  // namespace

Trace solve_cvode(const HodgkinHuxley1952& model, const Pulse& pulse, double end_time, double sample_interval,
                  double rtol) {
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  const auto rest = model.rest_state();
  N_Vector y = N_VNew_Serial(4, ctx);
  std::copy(rest.begin(), rest.end(), N_VGetArrayPointer(y));
  SUNMatrix jacobian = SUNDenseMatrix(4, 4, ctx);
  SUNLinearSolver solver = SUNLinSol_Dense(y, jacobian, ctx);
  void* cvode = CVodeCreate(CV_BDF, ctx);

  CvodeProblem problem{&model, 0.0, model.parameters().resting_potential + 50.0};
  Landmarks landmarks{{}, problem.threshold};
  Trace trace;
  check(CVodeInit(cvode, cvode_rhs, 0.0, y), "CVodeInit");
  check(CVodeSStolerances(cvode, rtol, 1e-3 * rtol), "CVodeSStolerances");
  check(CVodeSetUserData(cvode, &problem), "CVodeSetUserData");
  check(CVodeSetLinearSolver(cvode, solver, jacobian), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(cvode, 1000000), "CVodeSetMaxNumSteps");
  check(CVodeRootInit(cvode, 2, cvode_roots), "CVodeRootInit");
  int directions[2] = {-1, 0};
  check(CVodeSetRootDirection(cvode, directions), "CVodeSetRootDirection");

  // Segments between the pulse edges; CVODE restarts at each edge (the rhs jumps there).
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
          int found[2];
          check(CVodeGetRootInfo(cvode, found), "CVodeGetRootInfo");
          if (found[0] != 0) landmarks.maximum(t, N_VGetArrayPointer(y)[0]);
          if (found[1] != 0) landmarks.crossing(t, found[1] > 0);
          continue;
        }
      }
      if (is_sample) {
        const double* s = N_VGetArrayPointer(y);
        trace.times.push_back(sample_time);
        trace.states.push_back({s[0], s[1], s[2], s[3]});
        ++next_sample;
      }
      t = target;
    }
  }
  trace.ap = landmarks.ap;
  CVodeFree(&cvode);
  SUNLinSolFree(solver);
  SUNMatDestroy(jacobian);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
  return trace;
}

Trace solve_heun(const HodgkinHuxley1952& model, const Pulse& pulse, double end_time, double sample_interval,
                 double dt, Kernel kernel) {
  const long on = steps_of(pulse.start, dt), off = on + steps_of(pulse.duration, dt);
  const long steps = steps_of(end_time, dt), every = steps_of(sample_interval, dt);
  auto y = model.rest_state();
  Landmarks landmarks{{}, model.parameters().resting_potential + 50.0};
  Trace trace;
  double v_before = y[0], v_prev = y[0];
  for (long k = 0;; ++k) {
    if (k % every == 0) {
      trace.times.push_back(static_cast<double>(k) * dt);
      trace.states.push_back(y);
    }
    if (k == steps) break;
    const double amplitude = pulse.amplitude;
    const double* i_stim = (k >= on && k < off) ? &amplitude : nullptr;
    if (kernel == Kernel::vectorized) {
      model.heun_step(dt, 1, &y[0], &y[1], &y[2], &y[3], i_stim);
    } else {
      model.heun_step_reference(dt, 1, &y[0], &y[1], &y[2], &y[3], i_stim);
    }
    const double t_prev = static_cast<double>(k) * dt;
    // v_prev at t_prev, y[0] at t_prev + dt, v_before at t_prev - dt.
    if (k > 0 && v_prev > v_before && v_prev >= y[0]) {
      const double curvature = v_before - 2.0 * v_prev + y[0];
      const double offset = 0.5 * (v_before - y[0]) / curvature;  // in steps, within [-1/2, 1/2]
      landmarks.maximum(t_prev + offset * dt, v_prev - 0.25 * (v_before - y[0]) * offset);
    }
    const double level = landmarks.threshold;
    if ((v_prev - level) * (y[0] - level) < 0.0 || (v_prev != level && y[0] == level)) {
      landmarks.crossing(t_prev + dt * (level - v_prev) / (y[0] - v_prev), y[0] > v_prev);
    }
    v_before = v_prev;
    v_prev = y[0];
  }
  trace.ap = landmarks.ap;
  return trace;
}

double max_vm_difference(const Trace& a, const Trace& b) {
  if (a.times.size() != b.times.size()) throw std::invalid_argument("traces of different lengths");
  double worst = 0.0;
  for (std::size_t i = 0; i < a.times.size(); ++i) {
    if (std::abs(a.times[i] - b.times[i]) > 1e-9) throw std::invalid_argument("traces at different times");
    worst = std::max(worst, std::abs(a.states[i][0] - b.states[i][0]));
  }
  return worst;
}

}  // namespace muscle_emg::test
