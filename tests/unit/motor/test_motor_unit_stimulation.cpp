// The hookup: every firing of a MU stimulates all its fibers at their junctions, checked on the
// stimulus currents and on the fiber state (Vm of the junction node, Hodgkin-Huxley fibers).
#include <catch2/catch.hpp>
#include <set>
#include <tuple>

#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/fiber/operator_splitting.hpp"
#include "muscle_emg/motor/motor_unit_stimulation.hpp"

using namespace muscle_emg;

namespace {

const std::string csv = std::string(MUSCLE_EMG_SOURCE_DIR) + "/tests/data/firings_sample.csv";

MotorUnitParameters motor_parameters() {
  MotorUnitParameters p;
  p.enabled = true;
  p.pool.count = 3;  // the sample CSV fires MU 0 at 3.25 ms, MU 2 at 4 and 15.5 ms, MU 1 at 100 ms
  p.source = FiringSource::csv;
  p.firing_file = csv;
  p.innervation.spread = 0.3;
  p.stimulus = {StimulusProtocol::Kind::current, 400.0, 0.25, 0.05};  // 5 nodes of 100 um, 0.25 ms
  return p;
}

}  // namespace

TEST_CASE("MU firings reach the stimulus currents of exactly their fibers' junction nodes", "[motor]") {
  FiberColumns c;
  c.fibers_x = c.fibers_y = 7;
  c.fiber_nodes = 41;
  c.box = {0, 0, 0, 7, 7, 41};
  const MotorUnits units(motor_parameters(), c, 50.0, PETSC_COMM_SELF);
  Stimulation stimulation(c.box, c.fiber_nodes, c.element_length);
  MotorUnitStimulation hookup(units, stimulation);
  // Each firing schedules stimulus.nodes (5) nodes per fiber.
  CHECK(hookup.schedule_until(10.0) == 5 * units.events_between(0.0, 10.0).size());
  CHECK(hookup.schedule_until(50.0) == 5 * units.events_between(10.0, 50.0).size());
  // Expected: the mean current of each step, 400 uA/cm^2 for 0.25 ms after each firing, on
  // the stimulated nodes of the MU's fibers and nowhere else.
  const double dt = 0.05;
  std::vector<double> i_stim(static_cast<std::size_t>(c.box.count()), 0.0);
  long wrong = 0, hits = 0;
  for (int s = 0; s < 1000; ++s) {
    const double t0 = s * dt, t1 = t0 + dt;
    stimulation.current(t0, t1, i_stim.data());
    for (PetscInt j = 0; j < 7; ++j) {
      for (PetscInt i = 0; i < 7; ++i) {
        const int mu = units.pool().motor_unit_of(i, j);
        double expected_charge = 0.0;
        for (double tf : units.firing_times()[static_cast<std::size_t>(mu)]) {
          expected_charge += 400.0 * std::max(0.0, std::min(t1, tf + 0.25) - std::max(t0, tf));
        }
        for (PetscInt k = 0; k < 41; ++k) {
          const double got = i_stim[static_cast<std::size_t>(i + 7 * (j + 7 * k))];
          const auto [first, last] = units.stimulated_nodes(units.junction_node(i, j));
          const double expected = k >= first && k <= last ? expected_charge / dt : 0.0;
          wrong += std::abs(got - expected) > 1e-9;
          hits += got > 0.0;
        }
      }
    }
  }
  CHECK(wrong == 0);
  CHECK(hits > 0);
}

TEST_CASE("a MU's fibers fire action potentials at its firing times (fiber state)", "[motor]") {
  MeshParameters mp;
  mp.geometry.length = 1.0;
  mp.fibers_x = mp.fibers_y = 4;
  mp.fiber_elements = 99;  // 101 um elements, about the paper's 100 um
  const MuscleMesh mesh(mp, PETSC_COMM_SELF);
  const FiberColumns c = FiberColumns::of(mesh);
  const MotorUnits units(motor_parameters(), c, 8.0, PETSC_COMM_SELF);
  Stimulation stimulation(mesh.fiber_box(), c.fiber_nodes, c.element_length);
  MotorUnitStimulation hookup(units, stimulation);
  hookup.schedule_until(8.0);
  OperatorSplitting fibers(mesh.fiber_dm(), hodgkin_huxley_cell_model(), MonodomainParameters{},
                           SplittingParameters{}, stimulation);
  // The first time each fiber's junction node exceeds 0 mV.
  std::vector<double> upstroke(16, -1.0);
  while (fibers.time() < 8.0 - 1e-12) {
    fibers.step();
    VecReadView vm(fibers.vm());
    for (PetscInt j = 0; j < 4; ++j) {
      for (PetscInt i = 0; i < 4; ++i) {
        const auto f = static_cast<std::size_t>(i + 4 * j);
        const PetscInt k = units.junction_node(i, j);
        if (upstroke[f] < 0.0 && vm[static_cast<std::size_t>(i + 4 * (j + 4 * k))] > 0.0)
          upstroke[f] = fibers.time();
      }
    }
  }
  for (PetscInt j = 0; j < 4; ++j) {
    for (PetscInt i = 0; i < 4; ++i) {
      const auto& times = units.firing_times()[static_cast<std::size_t>(units.pool().motor_unit_of(i, j))];
      const double first = times.empty() || times.front() >= 8.0 ? -1.0 : times.front();
      const double got = upstroke[static_cast<std::size_t>(i + 4 * j)];
      if (first < 0.0) {
        CHECK(got < 0.0);  // an MU that does not fire before 8 ms leaves its fibers at rest
      } else {
        CHECK(got > first);  // the upstroke follows the firing within a millisecond
        CHECK(got < first + 1.0);
      }
    }
  }
}
