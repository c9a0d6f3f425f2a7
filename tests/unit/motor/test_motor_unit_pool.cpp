// The motor-unit pool: sizes, one MU per fiber, compact territories, intermixing, seeds.
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "muscle_emg/motor/motor_unit_pool.hpp"

using namespace muscle_emg;

namespace {

FiberColumns whole_grid(PetscInt fx, PetscInt fy) {
  FiberColumns c;
  c.fibers_x = fx;
  c.fibers_y = fy;
  c.fiber_nodes = 11;
  c.box = {0, 0, 0, fx, fy, c.fiber_nodes};
  return c;
}

MotorUnitPoolParameters parameters(int n, double ratio, std::uint64_t seed = 7) {
  MotorUnitPoolParameters p;
  p.count = n;
  p.size_ratio = ratio;
  p.seed = seed;
  return p;
}

}  // namespace

TEST_CASE("MU sizes grow exponentially with the requested ratio or basis", "[motor]") {
  const auto sizes = MotorUnitPool::relative_sizes(parameters(50, 10.0));
  REQUIRE(sizes.size() == 50);
  CHECK(sizes.back() / sizes.front() == Approx(10.0).epsilon(1e-12));
  for (std::size_t m = 1; m < sizes.size(); ++m)
    CHECK(sizes[m] / sizes[m - 1] == Approx(std::pow(10.0, 1.0 / 49)));
  MotorUnitPoolParameters b = parameters(100, 10.0);
  b.size_basis = 1.02;  // opendihu's basis replaces the ratio
  const auto basis_sizes = MotorUnitPool::relative_sizes(b);
  CHECK(basis_sizes.back() / basis_sizes.front() == Approx(std::pow(1.02, 99)).epsilon(1e-12));
}

TEST_CASE("realized fiber counts follow the exponential size distribution", "[motor]") {
  const int n = 30;
  const double ratio = 10.0;
  const FiberColumns c = whole_grid(61, 61);  // 3721 fibers
  const MotorUnitPool pool(parameters(n, ratio), c, PETSC_COMM_SELF);
  const double fibers = static_cast<double>(c.fibers());
  double chi2 = 0.0;
  for (int m = 0; m < n; ++m) {
    const double target = pool.share(m) * fibers;
    // The fitted weights give every MU its target as the expected count ...
    CHECK(pool.expected_counts()[static_cast<std::size_t>(m)] == Approx(target).epsilon(1e-3));
    // ... and the realized counts scatter about it like multinomial draws (at most binomial).
    const double count = static_cast<double>(pool.fiber_counts()[static_cast<std::size_t>(m)]);
    CHECK(std::abs(count - target) <= 4.0 * std::sqrt(target) + 1.0);
    chi2 += (count - target) * (count - target) / target;
  }
  // chi^2 with n - 1 = 29 degrees of freedom: the 99.9 % quantile is 58.3.
  CHECK(chi2 < 58.3);
  // The least-squares slope of log(count) over m recovers ln(R) / (n - 1) within 15 %.
  double sm = 0, sl = 0, smm = 0, sml = 0;
  for (int m = 0; m < n; ++m) {
    const double l = std::log(static_cast<double>(pool.fiber_counts()[static_cast<std::size_t>(m)]));
    sm += m, sl += l, smm += m * m, sml += m * l;
  }
  const double slope = (n * sml - sm * sl) / (n * smm - sm * sm);
  CHECK(slope == Approx(std::log(ratio) / (n - 1)).epsilon(0.15));
}

TEST_CASE("every fiber belongs to exactly one MU", "[motor]") {
  const FiberColumns c = whole_grid(31, 25);
  const MotorUnitPool pool(parameters(100, 10.0), c, PETSC_COMM_SELF);
  REQUIRE(pool.local_motor_units().size() == static_cast<std::size_t>(31 * 25));
  for (int mu : pool.local_motor_units()) {
    REQUIRE(mu >= 0);
    REQUIRE(mu < 100);
  }
  const auto& counts = pool.fiber_counts();
  CHECK(std::accumulate(counts.begin(), counts.end(), std::int64_t{0}) == 31 * 25);
}

TEST_CASE("territories are compact: a MU's fibers lie within its radius of its centre", "[motor]") {
  const FiberColumns c = whole_grid(41, 41);
  const MotorUnitPool pool(parameters(50, 10.0), c, PETSC_COMM_SELF);
  const auto& territories = pool.territories();
  std::int64_t outside = 0;
  for (PetscInt j = 0; j < c.fibers_y; ++j) {
    for (PetscInt i = 0; i < c.fibers_x; ++i) {
      const auto [x, y] = c.logical_position(i, j);
      const MotorUnitTerritory& t = territories[static_cast<std::size_t>(pool.motor_unit_of(i, j))];
      if (std::hypot(x - t.x, y - t.y) <= t.radius) continue;
      // Only a fiber that no territory covers may lie outside its MU's territory.
      ++outside;
      for (const MotorUnitTerritory& other : territories)
        REQUIRE(std::hypot(x - other.x, y - other.y) > other.radius);
    }
  }
  CHECK(outside == pool.uncovered_fibers());
  CHECK(static_cast<double>(outside) < 0.02 * static_cast<double>(c.fibers()));
  // Territory areas are proportional to the sizes: r^2 / share is the same for all MUs.
  for (std::size_t m = 0; m < territories.size(); ++m) {
    CHECK(territories[m].radius * territories[m].radius / pool.share(static_cast<int>(m)) ==
          Approx(6.0 * 4.0 / M_PI));
  }
}

TEST_CASE("territories overlap: neighbouring fibers mostly belong to different MUs", "[motor]") {
  const FiberColumns c = whole_grid(41, 41);
  const MotorUnitPool pool(parameters(100, 10.0), c, PETSC_COMM_SELF);
  int same = 0, pairs = 0;
  for (PetscInt j = 0; j < c.fibers_y; ++j) {
    for (PetscInt i = 0; i + 1 < c.fibers_x; ++i, ++pairs)
      same += pool.motor_unit_of(i, j) == pool.motor_unit_of(i + 1, j);
  }
  // With about 6 territories over each point, a neighbour shares the MU roughly 1 time in 6
  // (more for the large MUs); a non-overlapping tiling would give ~90 %.
  CHECK(static_cast<double>(same) / pairs < 0.5);
  CHECK(same > 0);
}

TEST_CASE("the pool is a pure function of the seed", "[motor]") {
  const FiberColumns c = whole_grid(25, 25);
  const MotorUnitPool a(parameters(40, 10.0, 3), c, PETSC_COMM_SELF);
  const MotorUnitPool b(parameters(40, 10.0, 3), c, PETSC_COMM_SELF);
  const MotorUnitPool d(parameters(40, 10.0, 4), c, PETSC_COMM_SELF);
  CHECK(a.local_motor_units() == b.local_motor_units());
  CHECK(a.local_motor_units() != d.local_motor_units());
  CHECK(a.territories()[5].x != d.territories()[5].x);
}
