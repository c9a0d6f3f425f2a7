#include "muscle_emg/cell/cvode_cell_integrator.hpp"

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

struct CvodeCellIntegrator::Impl {
  const CellModel* model;
  double i_stim = 0.0;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver solver = nullptr;
  void* cvode = nullptr;

  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (solver) SUNLinSolFree(solver);
    if (jacobian) SUNMatDestroy(jacobian);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }

  static int rhs(double t, N_Vector y, N_Vector ydot, void* data) {
    const auto* self = static_cast<const Impl*>(data);
    double* d = N_VGetArrayPointer(ydot);
    self->model->rhs(t, N_VGetArrayPointer(y), self->i_stim, d);
    for (sunindextype i = 0; i < N_VGetLength(ydot); ++i)
      if (!std::isfinite(d[i])) return 1;  // recoverable: CVODE retries with a smaller step
    return 0;
  }
};

namespace {

void check(int flag, const char* what) {
  if (flag < 0) throw RuntimeError(fmt::format("CVODE {} failed (flag {})", what, flag));
}

}  // namespace

CvodeCellIntegrator::CvodeCellIntegrator(const CellModel& model, double rtol, double atol)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.model = &model;
  const auto n = static_cast<sunindextype>(model.state_count());
  check(SUNContext_Create(nullptr, &m.context), "SUNContext_Create");
  m.y = N_VNew_Serial(n, m.context);
  MUSCLE_EMG_VERIFY(m.y != nullptr, "CVODE: no memory for a state vector");
  const std::vector<double>& start = model.initial_state();
  std::copy(start.begin(), start.end(), N_VGetArrayPointer(m.y));
  m.jacobian = SUNDenseMatrix(n, n, m.context);
  m.solver = SUNLinSol_Dense(m.y, m.jacobian, m.context);
  m.cvode = CVodeCreate(CV_BDF, m.context);
  MUSCLE_EMG_VERIFY(m.jacobian && m.solver && m.cvode, "CVODE: no memory for the solver");
  check(CVodeInit(m.cvode, Impl::rhs, 0.0, m.y), "CVodeInit");
  check(CVodeSStolerances(m.cvode, rtol, atol), "CVodeSStolerances");
  check(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
  check(CVodeSetLinearSolver(m.cvode, m.solver, m.jacobian), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(m.cvode, 1000000), "CVodeSetMaxNumSteps");
}

CvodeCellIntegrator::~CvodeCellIntegrator() = default;

void CvodeCellIntegrator::advance(double t0, double t1, std::size_t count, double* const* states,
                                  const double* i_stim) {
  Impl& m = *impl_;
  const auto n = static_cast<std::size_t>(m.model->state_count());
  double* y = N_VGetArrayPointer(m.y);
  for (std::size_t c = 0; c < count; ++c) {
    for (std::size_t s = 0; s < n; ++s) y[s] = states[s][c];
    m.i_stim = i_stim ? i_stim[c] : 0.0;
    double reached = t0;
    int flag = CVodeReInit(m.cvode, t0, m.y);
    if (flag >= 0) flag = CVodeSetStopTime(m.cvode, t1);
    if (flag >= 0) flag = CVode(m.cvode, t1, m.y, &reached, CV_NORMAL);
    if (flag < 0)
      throw RuntimeError(
          fmt::format("CVODE failed on cell {} between t = {:g} and {:g} ms (flag {}, at {:g} ms): "
                      "the model's states left its domain",
                      c, t0, t1, flag, reached));
    for (std::size_t s = 0; s < n; ++s) states[s][c] = y[s];
  }
}

}  // namespace muscle_emg
