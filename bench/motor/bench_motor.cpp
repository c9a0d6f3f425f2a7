// Set-up cost of the motor layer on one rank, at the paper's largest fiber grid (523 x 523 =
// 273,529 fibers, 100 MUs) and a smaller one, against a baseline in the same run: one pass that
// only computes every fiber's distance to every territory centre (the least any territory
// assignment must do). Also the Fuglevand spike trains of 100 MUs over 10 s.
#include <petscsys.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "muscle_emg/motor/fuglevand_recruitment.hpp"
#include "muscle_emg/motor/motor_unit_pool.hpp"

using namespace muscle_emg;
using Clock = std::chrono::steady_clock;

static double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int main(int argc, char** argv) {
  PetscInitialize(&argc, &argv, nullptr, nullptr);
  for (const PetscInt f : {61, 523}) {
    FiberColumns c;
    c.fibers_x = c.fibers_y = f;
    c.fiber_nodes = 1481;
    c.box = {0, 0, 0, f, f, c.fiber_nodes};
    MotorUnitPoolParameters p;
    auto t0 = Clock::now();
    const MotorUnitPool pool(p, c, PETSC_COMM_SELF);
    const double pool_time = seconds_since(t0);
    // Baseline: distances of all fibers to all centres, once.
    t0 = Clock::now();
    double checksum = 0.0;
    for (PetscInt j = 0; j < f; ++j)
      for (PetscInt i = 0; i < f; ++i) {
        const auto [x, y] = c.logical_position(i, j);
        for (const auto& t : pool.territories()) checksum += std::hypot(x - t.x, y - t.y) < t.radius;
      }
    const double base = seconds_since(t0);
    std::printf(
        "pool %3d x %3d fibers, 100 MUs: %.3f s (%d fit sweeps, %lld uncovered); one distance pass %.3f s; "
        "ratio %.1f (checksum %.0f)\n",
        static_cast<int>(f), static_cast<int>(f), pool_time, pool.fit_iterations(),
        static_cast<long long>(pool.uncovered_fibers()), base, pool_time / base, checksum);
  }
  const FuglevandRecruitment model(FuglevandParameters{}, 100);
  const ExcitationProfile ramp({{0.0, 0.0}, {5000.0, 0.8}, {10000.0, 0.8}});
  auto t0 = Clock::now();
  const auto trains = model.firing_times(ramp, 10000.0, 1);
  std::size_t spikes = 0;
  for (const auto& t : trains) spikes += t.size();
  std::printf("spike trains: 100 MUs over 10 s, %zu spikes in %.4f s\n", spikes, seconds_since(t0));
  PetscFinalize();
  return 0;
}
