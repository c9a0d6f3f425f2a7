#pragma once
/// @file
/// SUNDIALS CVODE (BDF, dense Newton) for a block of cells, one cell at a time: the accurate
/// alternative to the Heun kernel (`cell.integrator: cvode`) for small fiber runs and the test
/// oracle. Each call of advance() restarts CVODE at t0 for each cell (the stimulus may jump at
/// every 0D step) and integrates to t1 with adaptive internal steps: exact to the tolerances and
/// far dearer than a Heun step (HH, rtol 1e-8, 1.5 us steps: about 7 us per cell-step measured on
/// a loaded machine, tests/unit/fiber/test_fiber_cell_integrators.cpp, against about 4 ns).
///
/// Serial; owns its CVODE memory (not thread-safe, not copyable).

#include <cstddef>
#include <memory>

#include "muscle_emg/cell/cell_model.hpp"

namespace muscle_emg {

class CvodeCellIntegrator {
 public:
  /// `model` must outlive this; rtol, atol: CVODE's scalar tolerances (atol in each state's units).
  CvodeCellIntegrator(const CellModel& model, double rtol, double atol);
  ~CvodeCellIntegrator();
  CvodeCellIntegrator(const CvodeCellIntegrator&) = delete;
  CvodeCellIntegrator& operator=(const CvodeCellIntegrator&) = delete;

  /// Advances `count` cells from t0 to t1 [ms] in place (struct of arrays as CellModel::heun_step);
  /// i_stim [uA/cm^2] per cell held over [t0, t1), or nullptr. Throws RuntimeError naming the
  /// cell and time when CVODE fails.
  void advance(double t0, double t1, std::size_t count, double* const* states, const double* i_stim);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace muscle_emg
