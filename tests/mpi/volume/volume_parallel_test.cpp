// The 3D part on 1 and 2 ranks: a centred fiber gives a symmetric phi_e that equals the
// one-rank solution to solver tolerance; the fiber-to-volume map keeps constants and linear
// fields across rank boundaries; electrodes sample linear fields exactly where they are.
#include <petscdmda.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "../../unit/volume/fiber_values.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"
#include "muscle_emg/volume/fiber_to_volume.hpp"
#include "muscle_emg/volume/potential_flow.hpp"
#include "volume_setup.hpp"

using namespace muscle_emg;

namespace {

// A Vec of `dm` in natural order, on every rank.
std::vector<double> natural_everywhere(DM dm, Vec v) {
  PetscVec natural, all;
  PetscScatter scatter;
  MUSCLE_EMG_PETSC(DMDACreateNaturalVector(dm, natural.out()));
  MUSCLE_EMG_PETSC(DMDAGlobalToNaturalBegin(dm, v, INSERT_VALUES, natural));
  MUSCLE_EMG_PETSC(DMDAGlobalToNaturalEnd(dm, v, INSERT_VALUES, natural));
  MUSCLE_EMG_PETSC(VecScatterCreateToAll(natural, scatter.out(), all.out()));
  MUSCLE_EMG_PETSC(VecScatterBegin(scatter, natural, all, INSERT_VALUES, SCATTER_FORWARD));
  MUSCLE_EMG_PETSC(VecScatterEnd(scatter, natural, all, INSERT_VALUES, SCATTER_FORWARD));
  VecReadView a(all);
  return std::vector<double>(a.data(), a.data() + a.size());
}

MeshParameters centred_fiber_mesh() {
  MeshParameters p = test::cuboid_mesh(2.0, 1.0, 1.0, 3, 6, 6, 12);
  p.layers.push_back({"fat", 0.2, 2, 0.4});
  return p;
}

// phi_e of a Gaussian action potential on the centre fiber, natural order, on every rank.
std::vector<double> centred_fiber_phi_e(MPI_Comm comm) {
  const MeshParameters p = centred_fiber_mesh();
  test::VolumeSetup s(p, 1e-11, comm);
  const MuscleMesh& mesh = s.mesh;
  ExtracellularPotential& potential = s.potential;
  Vec fiber_vm = s.fiber_vm, volume_vm = s.volume_vm;
  const PetscInt centre = (p.fibers_x - 1) / 2;
  test::fill_fibers(mesh, fiber_vm, [&](PetscInt i, PetscInt j, PetscInt, double z) {
    const double d = (z - 1.0) / 0.2;
    return -75.0 + ((i == centre && j == centre) ? 100.0 * std::exp(-d * d) : 0.0);
  });
  s.map.map(fiber_vm, volume_vm);
  potential.solve(volume_vm);
  potential.solve(volume_vm);  // a second solve from the first solution stays put
  return natural_everywhere(mesh.volume_dm(), potential.phi_e());
}

}  // namespace

TEST_CASE("a centred fiber gives a symmetric phi_e, equal on 1 and 2 ranks") {
  const std::vector<double> phi = centred_fiber_phi_e(PETSC_COMM_WORLD);
  const std::vector<double> serial = centred_fiber_phi_e(PETSC_COMM_SELF);
  const MeshSizes m = MeshSizes::of(centred_fiber_mesh());
  const PetscInt M = m.volume_x, N = m.volume_y, P = m.volume_z;
  REQUIRE(phi.size() == static_cast<std::size_t>(M * N * P));
  double scale = 0.0, asymmetry = 0.0, rank_difference = 0.0;
  auto at = [&](PetscInt i, PetscInt j, PetscInt k) { return phi[i + M * (j + N * k)]; };
  for (PetscInt k = 0; k < P; ++k)
    for (PetscInt j = 0; j < N; ++j)
      for (PetscInt i = 0; i < M; ++i) {
        const double v = at(i, j, k);
        scale = std::max(scale, std::abs(v));
        for (double mirror : {at(M - 1 - i, j, k), at(i, N - 1 - j, k), at(i, j, P - 1 - k), at(j, i, k)})
          asymmetry = std::max(asymmetry, std::abs(v - mirror));
        rank_difference = std::max(rank_difference, std::abs(v - serial[i + M * (j + N * k)]));
      }
  INFO("max |phi_e| " << scale << " mV, asymmetry " << asymmetry << ", difference to one rank "
                      << rank_difference);
  CHECK(scale > 1.0);
  CHECK(asymmetry < 1e-7 * scale);
  CHECK(rank_difference < 1e-7 * scale);
}

TEST_CASE("a muscle back at rest after an action potential: phi_e 0, no divergence from the warm start") {
  // At rest the right-hand side is B v ~ 1e-16 (rounding): the previous solution's residual is
  // 10^5 times that or more, which KSP's divergence test took for a divergence (a ramp that ends
  // silent failed its last solve).
  const MeshParameters p = centred_fiber_mesh();
  test::VolumeSetup s(p, 1e-8);
  const PetscInt centre = (p.fibers_x - 1) / 2;
  test::fill_fibers(s.mesh, s.fiber_vm, [&](PetscInt i, PetscInt j, PetscInt, double z) {
    const double d = (z - 1.0) / 0.2;
    return -75.0 + ((i == centre && j == centre) ? 100.0 * std::exp(-d * d) : 0.0);
  });
  s.map.map(s.fiber_vm, s.volume_vm);
  s.potential.solve(s.volume_vm);
  PetscReal active = 0.0, rest = 0.0;
  MUSCLE_EMG_PETSC(VecNorm(s.potential.phi_e(), NORM_INFINITY, &active));
  test::fill_fibers(s.mesh, s.fiber_vm, [](PetscInt, PetscInt, PetscInt, double) { return -75.0; });
  s.map.map(s.fiber_vm, s.volume_vm);
  REQUIRE_NOTHROW(s.potential.solve(s.volume_vm));
  MUSCLE_EMG_PETSC(VecNorm(s.potential.phi_e(), NORM_INFINITY, &rest));
  INFO("max |phi_e| " << active << " mV with the action potential, " << rest << " mV at rest");
  CHECK(active > 1.0);
  CHECK(rest < 1e-10 * active);
}

TEST_CASE("fiber-to-volume map: constants everywhere and linear fields inside are kept across ranks") {
  const MeshParameters p = centred_fiber_mesh();
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);
  const FiberToVolume map(mesh);
  PetscVec fiber, volume;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.fiber_dm(), fiber.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.volume_dm(), volume.out()));
  const MeshSizes& m = mesh.sizes();
  const PetscInt L = m.layer_elements, s = p.stride_across, sz = p.stride_along;
  double constant_error = 0.0, linear_error = 0.0, outside = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    // Pass 0: Vm = -75; pass 1: Vm linear in the fiber-grid indices.
    auto f = [&](double i, double j, double k) {
      return pass == 0 ? -75.0 : 2.0 * i - 3.0 * j + 0.5 * k + 1.0;
    };
    test::fill_fibers(mesh, fiber, [&](PetscInt i, PetscInt j, PetscInt k, double) { return f(i, j, k); });
    map.map(fiber, volume);
    const PetscScalar*** v = nullptr;
    MUSCLE_EMG_PETSC(DMDAVecGetArrayRead(mesh.volume_dm(), volume, &v));
    const GridBox& b = mesh.volume_box();
    for (PetscInt k = b.zs; k < b.zs + b.nz; ++k)
      for (PetscInt j = b.ys; j < b.ys + b.ny; ++j)
        for (PetscInt i = b.xs; i < b.xs + b.nx; ++i) {
          const PetscInt a = i - L, c = j - L;  // muscle node indices
          const bool muscle = a >= 0 && a <= m.elements_x && c >= 0 && c <= m.elements_y;
          if (!muscle) {
            outside = std::max(outside, std::abs(v[k][j][i]));
            continue;
          }
          const double expected = f(s * a, s * c, sz * k);
          const bool interior =
              a > 0 && a < m.elements_x && c > 0 && c < m.elements_y && k > 0 && k < m.volume_z - 1;
          if (pass == 0) constant_error = std::max(constant_error, std::abs(v[k][j][i] - expected));
          if (pass == 1 && interior) linear_error = std::max(linear_error, std::abs(v[k][j][i] - expected));
        }
    MUSCLE_EMG_PETSC(DMDAVecRestoreArrayRead(mesh.volume_dm(), volume, &v));
  }
  double worst[3] = {constant_error, linear_error, outside};
  MPI_Allreduce(MPI_IN_PLACE, worst, 3, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  CHECK(worst[0] < 1e-12);
  CHECK(worst[1] < 1e-10);
  CHECK(worst[2] == 0.0);
}

TEST_CASE("electrodes in a curved spindle with a fat layer: located, on the surface, linear fields exact") {
  const MeshParameters p = test::spindle_mesh(4.0, 1.0, 0.5, 1, 8, 16);
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);
  ElectrodeParameters e;
  e.needles.push_back({"belly", {0.13, -0.21, 2.07}});
  e.needles.push_back({"edge", {0.7, 0.1, 1.5}});
  e.grids.push_back(test::electrode_grid("top", "y+", 5, 3, 0.2, 0.05, 2.0, 10.0));
  const Electrodes electrodes(mesh, e);
  REQUIRE(electrodes.size() == 2 + 15);
  for (int n = 0; n < 2; ++n)
    for (int i = 0; i < 3; ++i)
      CHECK(electrodes.positions()[n][i] == Approx(e.needles[n].position[i]).margin(1e-10));
  // Grid electrodes: on the outer surface (radius R(z) + 0.2 up to the bilinear facets).
  double facet = 0.0;
  for (std::size_t n = 2; n < electrodes.size(); ++n) {
    const Point3& x = electrodes.positions()[n];
    facet = std::max(facet, std::abs(std::hypot(x[0], x[1]) - (mesh.geometry().radius(x[2]) + 0.2)));
    CHECK(x[1] > 0.0);
  }
  CHECK(facet < 0.01);
  // Orientation: row 1 - row 0 is the spacing turned by 10 degrees in the (x, z) plane.
  const Point3 &a = electrodes.positions()[2], &b = electrodes.positions()[2 + 3];
  CHECK(b[0] - a[0] == Approx(-0.2 * std::sin(10.0 * M_PI / 180)).margin(1e-10));
  CHECK(b[2] - a[2] == Approx(0.2 * std::cos(10.0 * M_PI / 180)).margin(1e-10));

  // phi = c . x + d sampled at every electrode equals the formula at its position.
  PetscVec phi;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.volume_dm(), phi.out()));
  Vec coordinates = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(mesh.volume_dm(), &coordinates));
  {
    VecReadView c(coordinates);
    VecWriteView v(phi);
    for (PetscInt n = 0; n < v.size(); ++n)
      v[n] = 1.5 * c[3 * n] - 0.7 * c[3 * n + 1] + 0.3 * c[3 * n + 2] + 2.0;
  }
  const std::vector<double> values = electrodes.sample(phi);
  for (std::size_t n = 0; n < electrodes.size(); ++n) {
    const Point3& x = electrodes.positions()[n];
    CHECK(values[n] == Approx(1.5 * x[0] - 0.7 * x[1] + 0.3 * x[2] + 2.0).margin(1e-10));
  }
  ElectrodeParameters outside;
  outside.needles.push_back({"far", {5.0, 0.0, 1.0}});
  CHECK_THROWS_AS(Electrodes(mesh, outside), muscle_emg::InputError);
}
