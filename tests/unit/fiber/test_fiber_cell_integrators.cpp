// The fiber solver with either cell integrator (cell.integrator): the Heun kernel at the
// paper's 1.5 us and CVODE per cell (BDF, rtol 1e-8, restarted every 0D step) give the same
// propagated action potential: the arrival times a quarter and half way along a 1 cm
// fiber agree within 1 us, i.e. the conduction velocity within 0.2 %. CVODE is the independent
// integrator here; the 1D solve and the splitting are the same in both runs.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/fiber/operator_splitting.hpp"
#include "stimulated_fibers.hpp"

using namespace muscle_emg;

namespace {

// Times [ms] at which Vm of nodes 25 and 50 of a 100-element fiber first exceed the threshold.
std::array<double, 2> arrivals(const CellIntegratorParameters& integrator) {
  StimuliParameters stimuli;
  StimulusSpec spec;
  spec.times = {0.0};
  spec.position = 0.0;
  stimuli.stimuli.push_back(spec);
  const CellModel cell = hodgkin_huxley_cell_model();
  test::StimulatedFibers f;
  f.dm = test::straight_fibers(PETSC_COMM_SELF, 1, 1, 101, 0.01, 1);
  f.stimulation = std::make_unique<Stimulation>(GridBox{0, 0, 0, 1, 1, 101}, 101, 0.01);
  f.stimulation->schedule(stimuli);
  f.solver = std::make_unique<OperatorSplitting>(f.dm, cell, MonodomainParameters{}, SplittingParameters{},
                                                 *f.stimulation, nullptr, integrator);
  std::array<double, 2> t{NAN, NAN};
  const double threshold = cell.firing_threshold();
  while (f.solver->time() < 4.0 && std::isnan(t[1])) {
    double old[2];
    {
      VecReadView v(f.solver->vm());
      old[0] = v[25];
      old[1] = v[50];
    }
    const double t0 = f.solver->time();
    f.solver->step();
    VecReadView v(f.solver->vm());
    const double now[2] = {v[25], v[50]};
    for (int k = 0; k < 2; ++k)
      if (std::isnan(t[k]) && now[k] > threshold)
        t[k] = t0 + (threshold - old[k]) / (now[k] - old[k]) * (f.solver->time() - t0);
  }
  return t;
}

}  // namespace

TEST_CASE("fiber: Heun and CVODE cells give the same propagated action potential", "[fiber]") {
  const auto heun = arrivals({});
  const auto cvode = arrivals({CellIntegratorParameters::Kind::cvode, 1e-8, 1e-8});
  INFO("Heun arrivals " << heun[0] << ", " << heun[1] << " ms; CVODE " << cvode[0] << ", " << cvode[1]
                        << " ms");
  REQUIRE(std::isfinite(heun[1]));
  REQUIRE(std::isfinite(cvode[1]));
  CHECK(std::abs(heun[0] - cvode[0]) < 1e-3);
  CHECK(std::abs(heun[1] - cvode[1]) < 1e-3);
  const double cv_heun = 0.25 / (heun[1] - heun[0]), cv_cvode = 0.25 / (cvode[1] - cvode[0]);  // [cm/ms]
  CHECK(std::abs(cv_heun / cv_cvode - 1) < 2e-3);
}
