// One active fiber in a large homogeneous block: phi_e against the analytical potential of
// the same membrane current as a line source in an infinite medium,
//   phi(x) = 1/(4 pi sigma) int lambda(z') / |x - (x0, y0, z')| dz',
//   lambda(z) = sigma_i,along V''(z) a,
// with V(z) the fiber's Vm profile (a Gaussian, V'' analytic) and a the fiber's share of the
// cross-section (the fiber-grid spacing squared). sigma is the medium's total conductivity
// sigma_i + sigma_e: the resting fibers conduct along z too. With sigma_i across = 0 (no
// lateral intracellular coupling, the physical single-fiber case) and sigma_e chosen so that
// the total is isotropic, the formula is the classical 1/(4 pi sigma r) sum; for an
// anisotropic total diag(s_t, s_t, s_l) the Green's function is
// 1/(4 pi s_t sqrt(s_l) sqrt(rho^2/s_t + z^2/s_l)). (With sigma_i isotropic the continuum
// solution is phi = -sigma_i/(sigma_i+sigma_e) (Vm - mean), zero away from the fiber: no line
// source at all, so that case is not a test of this formula.) The whole chain runs:
// fiber-grid Vm -> FiberToVolume -> ExtracellularPotential -> needle electrodes.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "fiber_values.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"
#include "muscle_emg/volume/fiber_to_volume.hpp"
#include "muscle_emg/volume/potential_flow.hpp"

using namespace muscle_emg;

namespace {

// Largest deviation of phi_e from the line-source potential at probes 3..6 elements away from
// the fiber, relative to the largest reference value there; and the fitted constant shift.
std::array<double, 2> line_source_deviation(double si_along, double si_across, double se_along,
                                            double se_across) {
  MeshParameters p;
  p.geometry.shape = Shape::cuboid;
  p.geometry.length = 8.0;
  p.geometry.width = p.geometry.height = 4.0;
  p.stride_across = 2;
  p.stride_along = 2;
  const int elements_across = 24, elements_along = 48;
  p.fibers_x = p.fibers_y = 2 * elements_across + 1;
  p.fiber_elements = 2 * elements_along;
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);

  VolumeParameters v;
  v.sigma_i_along = si_along;
  v.sigma_i_across = si_across;
  v.sigma_e_along = se_along;
  v.sigma_e_across = se_across;
  v.solver.rtol = 1e-10;
  const PotentialFlow flow(mesh);
  ExtracellularPotential potential(mesh, v, flow.directions());

  // The centre fiber carries V(z) = rest + A exp(-((z - z0)/w)^2), every other fiber rests.
  const double rest = -75.0, A = 100.0, z0 = 4.0, w = 0.5;
  const PetscInt centre = (p.fibers_x - 1) / 2;
  PetscVec fiber_vm, volume_vm;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.fiber_dm(), fiber_vm.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.volume_dm(), volume_vm.out()));
  test::fill_fibers(mesh, fiber_vm, [&](PetscInt i, PetscInt j, PetscInt, double z) {
    const double d = (z - z0) / w;
    return rest + ((i == centre && j == centre) ? A * std::exp(-d * d) : 0.0);
  });
  FiberToVolume(mesh).map(fiber_vm, volume_vm);
  potential.solve(volume_vm);

  ElectrodeParameters e;
  for (double r : {0.5, 0.75, 1.0})
    for (double z : {3.0, 3.5, 4.0, 4.5, 5.0}) e.needles.push_back({"probe", {r, 0.0, z}});
  const Electrodes probes(mesh, e);
  const std::vector<double> phi = probes.sample(potential.phi_e());

  const double spacing = p.geometry.width / (p.fibers_x - 1);
  const double s_t = si_across + se_across, s_l = si_along + se_along;
  auto reference = [&](const Point3& x) {
    const int n = 8000;
    const double dz = p.geometry.length / n;
    double sum = 0.0;
    for (int q = 0; q < n; ++q) {
      const double z = (q + 0.5) * dz, u = (z - z0) / w;
      const double lambda = si_along * spacing * spacing * A * std::exp(-u * u) * (4 * u * u - 2) / (w * w);
      sum += lambda * dz / std::sqrt((x[0] * x[0] + x[1] * x[1]) / s_t + (x[2] - z) * (x[2] - z) / s_l);
    }
    return sum / (4 * std::numbers::pi * s_t * std::sqrt(s_l));
  };
  // phi_e has zero volume mean, the reference vanishes at infinity: compare up to the best
  // constant shift.
  std::vector<double> ref;
  double shift = 0.0, scale = 0.0;
  for (std::size_t n = 0; n < probes.size(); ++n) {
    ref.push_back(reference(probes.positions()[n]));
    shift += (phi[n] - ref[n]) / static_cast<double>(probes.size());
    scale = std::max(scale, std::abs(ref[n]));
  }
  double worst = 0.0;
  for (std::size_t n = 0; n < probes.size(); ++n) {
    const double error = std::abs(phi[n] - shift - ref[n]) / scale;
    worst = std::max(worst, error);
    UNSCOPED_INFO("at r = " << probes.positions()[n][0] << " z = " << probes.positions()[n][2] << ": phi_e "
                            << phi[n] - shift << " mV, line source " << ref[n] << " mV");
  }
  UNSCOPED_INFO("largest deviation " << worst << " of the largest reference value " << scale << " mV; shift "
                                     << shift);
  return {worst, std::abs(shift) / scale};
}

}  // namespace

// Tolerances: 5 % (isotropic) and 8 % (anisotropic) of the largest value at the probes, which
// sit 3 to 6 elements from the fiber (h = 1/6 cm) on a Gaussian of width 3 elements.
TEST_CASE("one active fiber in a large isotropic block: phi_e matches the line-source potential") {
  const auto [worst, shift] = line_source_deviation(8.93, 0.0, 15.63 - 8.93, 15.63);
  CHECK(worst < 0.05);
  CHECK(shift < 0.05);
}

TEST_CASE("one active fiber, anisotropic total conductivity: phi_e matches the anisotropic line source") {
  const auto [worst, shift] = line_source_deviation(8.93, 0.0, 6.7, 6.7);
  CHECK(worst < 0.08);  // the field is steeper across than along: larger discretization error
  CHECK(shift < 0.05);
}
