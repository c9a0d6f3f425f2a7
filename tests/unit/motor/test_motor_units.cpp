// Innervation zones and the stimulation events of the assembled motor layer.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "muscle_emg/motor/motor_units.hpp"

using namespace muscle_emg;

namespace {

FiberColumns columns(PetscInt fx, PetscInt fy, PetscInt nodes, PetscInt zs, PetscInt nz) {
  FiberColumns c;
  c.fibers_x = fx;
  c.fibers_y = fy;
  c.fiber_nodes = nodes;
  c.box = {0, 0, zs, fx, fy, nz};
  return c;
}

}  // namespace

TEST_CASE("junctions scatter uniformly over the requested central part of the fibers", "[motor]") {
  InnervationParameters p;
  p.centre = 0.5;
  p.spread = 0.1;
  const int fibers = 20000;
  double sum = 0.0, sum2 = 0.0, lo = 1.0, hi = 0.0;
  int bins[10] = {};
  for (PetscInt f = 0; f < fibers; ++f) {
    const double s = p.junction_fraction(3, f);
    sum += s;
    sum2 += s * s;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    ++bins[std::min(9, static_cast<int>((s - 0.45) / 0.01))];
  }
  const double mean = sum / fibers, var = sum2 / fibers - mean * mean;
  CHECK(lo >= 0.45);
  CHECK(hi < 0.55);
  CHECK(lo < 0.4502);  // the zone is filled to its edges
  CHECK(hi > 0.5498);
  CHECK(mean == Approx(0.5).margin(4.0 * 0.1 / std::sqrt(12.0 * fibers)));
  CHECK(var == Approx(0.01 / 12.0).epsilon(0.05));  // uniform: spread^2 / 12
  for (int b : bins) CHECK(std::abs(b - fibers / 10) < 5.0 * std::sqrt(fibers / 10.0));  // flat
  // Nodes: round(s (Nz - 1)) within the zone; a pure function of (seed, fiber).
  for (PetscInt f = 0; f < 200; ++f) {
    const PetscInt k = p.junction_node(3, f, 1481);
    CHECK(k >= 666);
    CHECK(k <= 814);
    CHECK(k == p.junction_node(3, f, 1481));
  }
  CHECK(p.junction_node(3, 0, 1481) != p.junction_node(4, 0, 1481));
  p.spread = 0.0;
  CHECK(p.junction_node(3, 17, 101) == 50);
}

TEST_CASE("every firing of a MU stimulates all its local fibers at their junctions", "[motor]") {
  MotorUnitParameters p;
  p.enabled = true;
  p.pool.count = 12;
  p.pool.seed = 5;
  p.excitation = {{0.0, 0.0}, {300.0, 1.0}};
  const FiberColumns c = columns(13, 13, 61, 0, 61);
  const MotorUnits units(p, c, 400.0, PETSC_COMM_SELF);
  const auto events = units.events_between(0.0, 400.0);
  std::size_t expected = 0;
  for (int m = 0; m < 12; ++m) {
    expected += units.firing_times()[static_cast<std::size_t>(m)].size() *
                static_cast<std::size_t>(units.pool().fiber_counts()[static_cast<std::size_t>(m)]);
  }
  REQUIRE(events.size() == expected);
  REQUIRE(expected > 0);
  std::map<std::pair<int, double>, int> fibers_per_firing;
  for (std::size_t e = 0; e < events.size(); ++e) {
    const StimulationEvent& ev = events[e];
    CHECK(ev.mu == units.pool().motor_unit_of(ev.i, ev.j));
    CHECK(ev.k == units.junction_node(ev.i, ev.j));
    const auto& times = units.firing_times()[static_cast<std::size_t>(ev.mu)];
    CHECK(std::find(times.begin(), times.end(), ev.time) != times.end());
    if (e > 0) CHECK(events[e - 1].time <= ev.time);
    ++fibers_per_firing[{ev.mu, ev.time}];
  }
  for (const auto& [key, n] : fibers_per_firing)
    CHECK(n == units.pool().fiber_counts()[static_cast<std::size_t>(key.first)]);
  // A window holds exactly the events of its firings.
  const auto window = units.events_between(100.0, 200.0);
  std::size_t in_window = 0;
  for (const auto& ev : events) in_window += ev.time >= 100.0 && ev.time < 200.0;
  CHECK(window.size() == in_window);
}

TEST_CASE("a rank that does not own a fiber's junction node gets none of its events", "[motor]") {
  MotorUnitParameters p;
  p.pool.count = 5;
  p.source = FiringSource::csv;
  p.firing_file = std::string(MUSCLE_EMG_SOURCE_DIR) + "/tests/data/firings_sample.csv";
  p.innervation.spread = 0.0;  // every junction at node 30 of 61
  p.stimulus.length = 0.001;   // below one element (100 um): the junction node
  const MotorUnits low(p, columns(7, 7, 61, 0, 30), 300.0, PETSC_COMM_SELF);    // nodes 0..29
  const MotorUnits high(p, columns(7, 7, 61, 30, 31), 300.0, PETSC_COMM_SELF);  // nodes 30..60
  CHECK(low.events_between(0.0, 300.0).empty());
  const auto events = high.events_between(0.0, 300.0);
  CHECK_FALSE(events.empty());
  for (const auto& ev : events) CHECK(ev.k == 30);
  // Three nodes, 29..31, cross the cut: both ranks get the events (each schedules its nodes).
  p.stimulus.length = 0.03;  // three elements of 100 um
  const MotorUnits low3(p, columns(7, 7, 61, 0, 30), 300.0, PETSC_COMM_SELF);
  CHECK(low3.stimulated_nodes(30) == std::array<PetscInt, 2>{29, 31});
  // Shifted onto the fiber: [0, 3h] covers node 0's half element, nodes 1 and 2, half of node 3's.
  CHECK(low3.stimulated_nodes(0) == std::array<PetscInt, 2>{0, 3});
  CHECK(low3.stimulated_nodes(60) == std::array<PetscInt, 2>{57, 60});
  const MotorUnits whole3(p, columns(7, 7, 61, 0, 61), 300.0, PETSC_COMM_SELF);  // the same pool: zs = 0
  CHECK_FALSE(low3.events_between(0.0, 300.0).empty());
  CHECK(low3.events_between(0.0, 300.0) == whole3.events_between(0.0, 300.0));
}
