#include "muscle_emg/cell/single_cell.hpp"

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

void check_finite(const CellModel& model, double t, const std::vector<double>& y) {
  for (std::size_t s = 0; s < y.size(); ++s)
    if (!std::isfinite(y[s]))
      throw RuntimeError(
          fmt::format("single cell: {} is {} at t = {:g} ms (the steps are too large for this "
                      "model: reduce fiber.dt_0d, or use cell.integrator: cvode)",
                      model.state_name(static_cast<int>(s)), y[s], t));
}

CellTrace solve_heun(const CellModel& model, const CellPulse& pulse, double end_time, double dt,
                     double sample_interval) {
  const auto n = static_cast<std::size_t>(model.state_count());
  const auto vm = static_cast<std::size_t>(model.vm_state());
  std::vector<double> y = model.initial_state();
  std::vector<double*> pointers(n);
  for (std::size_t s = 0; s < n; ++s) pointers[s] = &y[s];
  const auto steps = static_cast<long>(std::ceil(end_time / dt - 1e-9));
  const long every = std::max(1L, std::lround(sample_interval / dt));
  CellTrace trace;
  trace.times.push_back(0.0);
  trace.states.push_back(y);
  const double on = pulse.start, off = pulse.start + pulse.duration;
  for (long k = 0; k < steps; ++k) {
    const double ta = static_cast<double>(k) * dt, tb = ta + dt;
    const double overlap = std::max(0.0, std::min(tb, off) - std::max(ta, on));
    const double i_stim = !pulse.clamp && overlap > 0 ? pulse.amplitude * overlap / dt : 0.0;
    model.heun_step(ta, dt, 1, pointers.data(), i_stim != 0.0 ? &i_stim : nullptr);
    if (pulse.clamp && overlap > 0) y[vm] = pulse.amplitude;
    if ((k + 1) % every == 0 || k + 1 == steps) {
      check_finite(model, tb, y);
      trace.times.push_back(tb);
      trace.states.push_back(y);
    }
  }
  return trace;
}

struct CvodeProblem {
  const CellModel* model;
  double i_stim = 0.0;
  bool clamped = false;
};

int cvode_rhs(double t, N_Vector y, N_Vector ydot, void* data) {
  const auto* p = static_cast<const CvodeProblem*>(data);
  double* d = N_VGetArrayPointer(ydot);
  p->model->rhs(t, N_VGetArrayPointer(y), p->i_stim, d);
  if (p->clamped) d[p->model->vm_state()] = 0.0;
  for (sunindextype i = 0; i < N_VGetLength(ydot); ++i)
    if (!std::isfinite(d[i])) return 1;  // recoverable: CVODE retries with a smaller step
  return 0;
}

void check(int flag, const char* what, double t) {
  if (flag < 0)
    throw RuntimeError(fmt::format("single cell: CVODE {} failed at t = {:g} ms (flag {})", what, t, flag));
}

CellTrace solve_cvode(const CellModel& model, const CellIntegratorParameters& p, const CellPulse& pulse,
                      double end_time, double sample_interval) {
  const auto n = static_cast<sunindextype>(model.state_count());
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create", 0.0);
  const auto free_context = [](SUNContext* c) { SUNContext_Free(c); };
  std::unique_ptr<SUNContext, decltype(free_context)> context_guard(&ctx, free_context);
  N_Vector y = N_VNew_Serial(n, ctx);
  const auto destroy_vector = [](N_Vector v) { N_VDestroy(v); };
  std::unique_ptr<std::remove_pointer_t<N_Vector>, decltype(destroy_vector)> y_guard(y, destroy_vector);
  const std::vector<double>& start = model.initial_state();
  std::copy(start.begin(), start.end(), N_VGetArrayPointer(y));
  SUNMatrix jacobian = SUNDenseMatrix(n, n, ctx);
  SUNLinearSolver solver = SUNLinSol_Dense(y, jacobian, ctx);
  void* cvode = CVodeCreate(CV_BDF, ctx);
  struct Release {
    void* cvode;
    SUNLinearSolver solver;
    SUNMatrix jacobian;
    ~Release() {
      CVodeFree(&cvode);
      SUNLinSolFree(solver);
      SUNMatDestroy(jacobian);
    }
  } release{cvode, solver, jacobian};

  CvodeProblem problem{&model};
  check(CVodeInit(cvode, cvode_rhs, 0.0, y), "CVodeInit", 0.0);
  check(CVodeSStolerances(cvode, p.rtol, p.atol), "CVodeSStolerances", 0.0);
  check(CVodeSetUserData(cvode, &problem), "CVodeSetUserData", 0.0);
  check(CVodeSetLinearSolver(cvode, solver, jacobian), "CVodeSetLinearSolver", 0.0);
  check(CVodeSetMaxNumSteps(cvode, 10000000), "CVodeSetMaxNumSteps", 0.0);

  CellTrace trace;
  auto sample = [&](double t) {
    const double* s = N_VGetArrayPointer(y);
    trace.times.push_back(t);
    trace.states.emplace_back(s, s + n);
  };
  sample(0.0);
  const auto samples = static_cast<long>(std::ceil(end_time / sample_interval - 1e-9));
  auto sample_time = [&](long k) {
    return k == samples ? end_time : static_cast<double>(k) * sample_interval;
  };
  // Segments between the pulse's edges; CVODE restarts at each (the right-hand side jumps).
  const double edges[] = {pulse.start, pulse.start + pulse.duration, end_time};
  double t = 0.0;
  long next = 1;
  for (int segment = 0; segment < 3 && next <= samples; ++segment) {
    const double segment_end = std::clamp(edges[segment], t, end_time);
    if (segment_end <= t) continue;
    const bool on = segment == 1;
    problem.i_stim = on && !pulse.clamp ? pulse.amplitude : 0.0;
    problem.clamped = on && pulse.clamp;
    if (problem.clamped) N_VGetArrayPointer(y)[model.vm_state()] = pulse.amplitude;
    check(CVodeReInit(cvode, t, y), "CVodeReInit", t);
    check(CVodeSetStopTime(cvode, segment_end), "CVodeSetStopTime", t);
    while (t < segment_end) {
      const double target = std::min(sample_time(next), segment_end);
      double reached = t;
      check(CVode(cvode, target, y, &reached, CV_NORMAL), "CVode", t);
      t = target;
      if (next <= samples && std::abs(sample_time(next) - t) <= 1e-12 * std::max(1.0, t)) {
        sample(sample_time(next));
        ++next;
      }
    }
  }
  return trace;
}

}  // namespace

CellTrace solve_single_cell(const CellModel& model, const CellIntegratorParameters& integrator,
                            const CellPulse& pulse, double end_time, double dt, double sample_interval) {
  MUSCLE_EMG_VERIFY(end_time > 0 && dt > 0 && sample_interval > 0, "single cell: times must be positive");
  if (integrator.kind == CellIntegratorParameters::Kind::cvode)
    return solve_cvode(model, integrator, pulse, end_time, sample_interval);
  return solve_heun(model, pulse, end_time, dt, sample_interval);
}

}  // namespace muscle_emg
