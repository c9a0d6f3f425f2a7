// The 1D diffusion step against the Gaussian solution of the heat equation on a long fiber,
//   u(x, t) = sqrt(t0 / (t0 + t)) exp(-(x - x0)^2 / (4 c (t0 + t))),  c = sigma / (Am Cm),
// whose tails are negligible at the no-flux ends. Observed orders from errors at successive
// refinements: 2 in space, 2 in time (Crank-Nicolson), 1 in time (implicit Euler).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "fiber_grid.hpp"
#include "muscle_emg/fiber/monodomain_1d.hpp"

using namespace muscle_emg;

namespace {

constexpr double length = 1.0, x0 = 0.5, t0 = 0.08, end_time = 0.2;  // [cm], [cm], [ms], [ms]

MonodomainParameters heat(double theta, MonodomainParameters::Mass mass,
                          MonodomainParameters::Solver solver) {
  MonodomainParameters p;
  p.theta = theta;
  p.mass = mass;
  p.solver = solver;
  return p;
}

double gaussian(double x, double t, double c) {
  return std::sqrt(t0 / (t0 + t)) * std::exp(-(x - x0) * (x - x0) / (4 * c * (t0 + t)));
}

// Max nodal error at end_time on `dm`, with arc length s(k) of node k.
double heat_error(DM dm, const MonodomainParameters& p, double dt, const std::vector<double>& arc) {
  const double c = p.conductivity / p.surface_to_volume;  // Cm = 1
  Monodomain1D solver(dm, p, 1.0, dt);
  PetscVec v;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, v.out()));
  PetscInt xs, ys, zs, nx, ny, nz;
  MUSCLE_EMG_PETSC(DMDAGetCorners(dm, &xs, &ys, &zs, &nx, &ny, &nz));
  auto fill_or_compare = [&](double t, bool fill) {
    VecWriteView a(v);
    double e = 0;
    for (PetscInt k = 0; k < nz; ++k)
      for (PetscInt f = 0; f < nx * ny; ++f) {
        const double exact = gaussian(arc[zs + k], t, c);
        if (fill) a[f + nx * ny * k] = exact;
        e = std::max(e, std::abs(a[f + nx * ny * k] - exact));
      }
    return e;
  };
  fill_or_compare(0, true);
  const long steps = std::lround(end_time / dt);
  for (long s = 0; s < steps; ++s) solver.step(v);
  double e = fill_or_compare(end_time, false);
  MPI_Allreduce(MPI_IN_PLACE, &e, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return e;
}

std::vector<double> uniform_arc(PetscInt nz) {
  std::vector<double> s(nz);
  for (PetscInt k = 0; k < nz; ++k) s[k] = length * static_cast<double>(k) / static_cast<double>(nz - 1);
  return s;
}

double straight_error(PetscInt elements, double dt, const MonodomainParameters& p, PetscInt fibers = 1) {
  PetscDm dm = test::straight_fibers(PETSC_COMM_WORLD, fibers, 1, elements + 1,
                                     length / static_cast<double>(elements));
  return heat_error(dm, p, dt, uniform_arc(elements + 1));
}

double order(double coarse, double fine, double ratio = 2.0) {
  return std::log(coarse / fine) / std::log(ratio);
}

}  // namespace

TEST_CASE("diffusion: Crank-Nicolson is 2nd order in space against the Gaussian", "[fiber][diffusion]") {
  for (auto mass : {MonodomainParameters::Mass::lumped, MonodomainParameters::Mass::consistent}) {
    const auto p = heat(0.5, mass, MonodomainParameters::Solver::thomas);
    const double dt = 1e-4;  // time error ~1e-8, far below the space errors
    const double e1 = straight_error(50, dt, p), e2 = straight_error(100, dt, p),
                 e3 = straight_error(200, dt, p);
    INFO("errors " << e1 << " " << e2 << " " << e3);
    CHECK(e1 < 2e-2);
    CHECK(order(e1, e2) > 1.9);
    CHECK(order(e2, e3) > 1.9);
  }
}

TEST_CASE("diffusion: Crank-Nicolson 2nd and implicit Euler 1st order in time", "[fiber][diffusion]") {
  const auto cn = heat(0.5, MonodomainParameters::Mass::lumped, MonodomainParameters::Solver::thomas);
  const auto ie = heat(1.0, MonodomainParameters::Mass::lumped, MonodomainParameters::Solver::thomas);
  const PetscInt fine = 2000;  // space error ~1e-7
  const double c1 = straight_error(fine, 0.04, cn), c2 = straight_error(fine, 0.02, cn),
               c3 = straight_error(fine, 0.01, cn);
  const double i1 = straight_error(fine, 0.02, ie), i2 = straight_error(fine, 0.01, ie),
               i3 = straight_error(fine, 0.005, ie);
  INFO("CN " << c1 << " " << c2 << " " << c3 << ", IE " << i1 << " " << i2 << " " << i3);
  CHECK(order(c1, c2) > 1.9);
  CHECK(order(c2, c3) > 1.9);
  CHECK(order(i1, i2) > 0.9);
  CHECK(order(i2, i3) > 0.9);
  CHECK(order(i2, i3) < 1.1);
}

TEST_CASE("diffusion: curved fibers with graded elements use the real arc length", "[fiber][diffusion]") {
  // Nodes on a helix of radius 0.3 cm and pitch 0.5 cm per turn, graded spacing
  // s(q) = L (q + 0.15 sin(2 pi q) / (2 pi)); the exact solution is in the helix arc length.
  const double radius = 0.3, pitch = 0.5 / (2 * M_PI), speed = std::sqrt(radius * radius + pitch * pitch);
  auto run = [&](PetscInt elements) {
    std::vector<double> arc(elements + 1);
    for (PetscInt k = 0; k <= elements; ++k) {
      const double q = static_cast<double>(k) / static_cast<double>(elements);
      arc[k] = length * (q + 0.15 * std::sin(2 * M_PI * q) / (2 * M_PI));
    }
    PetscDm dm = test::fiber_grid(
        PETSC_COMM_WORLD, 2, 1, elements + 1, PETSC_DECIDE, [&](PetscInt i, PetscInt, PetscInt k) {
          const double phi = arc[k] / speed;  // helix parameter
          return std::array<double, 3>{radius * std::cos(phi) + static_cast<double>(i),
                                       radius * std::sin(phi), pitch * phi};
        });
    // The polyline's lengths are chords: their sums converge to the arc length at O(h^2) too.
    return heat_error(dm, heat(0.5, MonodomainParameters::Mass::lumped, MonodomainParameters::Solver::thomas),
                      1e-4, arc);
  };
  const double e1 = run(50), e2 = run(100), e3 = run(200);
  INFO("errors " << e1 << " " << e2 << " " << e3);
  CHECK(order(e1, e2) > 1.8);
  CHECK(order(e2, e3) > 1.8);
}

TEST_CASE("diffusion: thomas and petsc_cg agree, petsc_cg converges in one iteration", "[fiber][diffusion]") {
  const auto thomas = heat(0.5, MonodomainParameters::Mass::lumped, MonodomainParameters::Solver::thomas);
  const auto cg = heat(0.5, MonodomainParameters::Mass::lumped, MonodomainParameters::Solver::petsc_cg);
  PetscDm dm = test::straight_fibers(PETSC_COMM_WORLD, 3, 2, 101, 0.01);
  Monodomain1D a(dm, thomas, 1.0, 0.001), b(dm, cg, 1.0, 0.001);
  PetscVec va, vb;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, va.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, vb.out()));
  {
    VecWriteView w(va);
    for (PetscInt n = 0; n < w.size(); ++n) w[n] = -75.0 + (n % 6 == 0 && (n / 6) % 17 == 0 ? 100.0 : 0.0);
  }
  MUSCLE_EMG_PETSC(VecCopy(va, vb));
  for (int s = 0; s < 20; ++s) {
    a.step(va);
    b.step(vb);
    CHECK(b.last_iterations() == 1);
  }
  MUSCLE_EMG_PETSC(VecAXPY(vb, -1.0, va));
  PetscReal diff = 0;
  MUSCLE_EMG_PETSC(VecNorm(vb, NORM_INFINITY, &diff));
  CHECK(diff < 1e-10);
}

TEST_CASE("diffusion: the lumped mass keeps a maximum principle at the paper's step, consistent does not",
          "[fiber][diffusion]") {
  // A sharp front (-75 mV | +25 mV) on 100 um elements, CN at dt = 1 us < h^2 / (6 theta c):
  // lumped: every value stays in [-75, 25]; consistent: M + theta dt c K has positive
  // off-diagonals, so its inverse has negative entries and the front undershoots.
  auto range_after = [](MonodomainParameters::Mass mass) {
    PetscDm dm = test::straight_fibers(PETSC_COMM_WORLD, 1, 1, 101, 0.01);
    Monodomain1D solver(dm, heat(0.5, mass, MonodomainParameters::Solver::thomas), 1.0, 0.001);
    PetscVec v;
    MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, v.out()));
    {
      VecWriteView w(v);
      for (PetscInt k = 0; k < w.size(); ++k) w[k] = k < 50 ? -75.0 : 25.0;
    }
    solver.step(v);
    PetscReal lo = 0, hi = 0;
    MUSCLE_EMG_PETSC(VecMin(v, nullptr, &lo));
    MUSCLE_EMG_PETSC(VecMax(v, nullptr, &hi));
    return std::array<double, 2>{lo, hi};
  };
  const auto lumped = range_after(MonodomainParameters::Mass::lumped);
  const auto consistent = range_after(MonodomainParameters::Mass::consistent);
  INFO("lumped [" << lumped[0] << ", " << lumped[1] << "], consistent [" << consistent[0] << ", "
                  << consistent[1] << "]");
  CHECK(lumped[0] >= -75.0 - 1e-12);
  CHECK(lumped[1] <= 25.0 + 1e-12);
  CHECK(consistent[0] < -75.0 - 1e-3);
}
