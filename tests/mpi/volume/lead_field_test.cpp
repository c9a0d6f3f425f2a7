// Lead-field electrodes (reciprocity) against the full phi_e solve: at every volume step of a
// travelling, spreading activity, each electrode's lead-field sample equals the full solve
// interpolated at the electrode, to the solvers' tolerance; on a cuboid with two tissue
// layers and on a curved spindle with a fat layer, at 1 and 2 ranks. Bipolar channels (row
// differences) included: they are the differences of two lead vectors.
#include <petscdmda.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "../../unit/volume/fiber_values.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"
#include "muscle_emg/volume/fiber_to_volume.hpp"
#include "muscle_emg/volume/lead_fields.hpp"
#include "muscle_emg/volume/potential_flow.hpp"

using namespace muscle_emg;

namespace {

// Runs `steps` volume steps of a pulse travelling from the middle to both ends on a few
// fibers (different start times and widths) and compares the two ways of sampling.
void compare_lead_fields_with_full_solves(const MeshParameters& p, const ElectrodeParameters& e, int steps) {
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);
  VolumeParameters v;
  v.solver.rtol = 1e-12;
  const PotentialFlow flow(mesh);
  ExtracellularPotential potential(mesh, v, flow.directions());
  const FiberToVolume map(mesh);
  const Electrodes electrodes(mesh, e);
  const LeadFields leads(mesh, electrodes, potential, map, 1e-12);
  REQUIRE(leads.size() == electrodes.size());
  PetscVec fiber_vm, volume_vm;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.fiber_dm(), fiber_vm.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.volume_dm(), volume_vm.out()));
  const double L = p.geometry.length;
  double worst = 0.0, worst_bipolar = 0.0, scale = 0.0;
  for (int step = 0; step < steps; ++step) {
    const double t = 1.0 + 0.5 * step;  // [ms]
    test::fill_fibers(mesh, fiber_vm, [&](PetscInt i, PetscInt j, PetscInt, double z) {
      double vm = -75.0;
      const int unit = static_cast<int>((3 * i + 5 * j) % 4);  // four "motor units"
      if (unit == 3) return vm;
      const double front = 0.4 * (t - unit);  // [cm] from the middle, 4 m/s
      if (front <= 0) return vm;
      for (double zc : {0.5 * L - front, 0.5 * L + front}) {
        const double d = (z - zc) / (0.1 + 0.05 * unit);
        vm += 100.0 * std::exp(-d * d);
      }
      return vm;
    });
    const std::vector<double> lead = leads.sample(fiber_vm);
    map.map(fiber_vm, volume_vm);
    potential.solve(volume_vm);
    const std::vector<double> full = electrodes.sample(potential.phi_e());
    double step_scale = 0.0;
    for (double x : full) step_scale = std::max(step_scale, std::abs(x));
    scale = std::max(scale, step_scale);
    for (std::size_t n = 0; n < full.size(); ++n)
      worst = std::max(worst, std::abs(lead[n] - full[n]) / step_scale);
    // Bipolar channels of the grids: neighbouring rows.
    for (std::size_t g = 0; g < e.grids.size(); ++g) {
      const std::size_t first = electrodes.grid_offset(g), C = static_cast<std::size_t>(e.grids[g].columns);
      for (std::size_t n = first; n + C < first + C * static_cast<std::size_t>(e.grids[g].rows); ++n) {
        const double b_full = full[n + C] - full[n], b_lead = lead[n + C] - lead[n];
        worst_bipolar = std::max(worst_bipolar, std::abs(b_lead - b_full) / step_scale);
      }
    }
  }
  INFO("max |phi_e| at the electrodes " << scale << " mV; worst relative difference " << worst << ", bipolar "
                                        << worst_bipolar);
  CHECK(scale > 1e-3);
  CHECK(worst < 1e-6);
  CHECK(worst_bipolar < 1e-6);
}

}  // namespace

TEST_CASE("lead fields equal the full phi_e solve at every volume step: cuboid with fat and skin") {
  MeshParameters p;
  p.geometry.shape = Shape::cuboid;
  p.geometry.length = 2.0;
  p.geometry.width = 0.6;
  p.geometry.height = 0.4;
  p.stride_across = p.stride_along = 2;
  p.fibers_x = 2 * 6 + 1;
  p.fibers_y = 2 * 4 + 1;
  p.fiber_elements = 2 * 20;
  p.layers.push_back({"fat", 0.2, 2, 0.4});
  p.layers.push_back({"skin", 0.1, 1, 1.0});
  ElectrodeParameters e;
  e.needles.push_back({"centre", {0.02, 0.01, 1.1}});
  e.needles.push_back({"fat", {0.1, 0.3, 0.7}});
  ElectrodeParameters::Grid g;
  g.name = "top";
  g.rows = 6;
  g.columns = 3;
  g.spacing = 0.25;
  g.centre_along = 1.0;
  e.grids.push_back(g);
  g.name = "side";
  g.face = "x-";
  g.rows = 4;
  g.columns = 2;
  g.spacing = 0.3;
  g.orientation = 15.0;
  e.grids.push_back(g);
  compare_lead_fields_with_full_solves(p, e, 6);
}

TEST_CASE("lead fields equal the full phi_e solve at every volume step: curved spindle with fat") {
  MeshParameters p;
  p.geometry.shape = Shape::spindle;
  p.geometry.length = 4.0;
  p.geometry.radius_max = 0.8;
  p.geometry.radius_end = 0.4;
  p.stride_across = p.stride_along = 2;
  p.fibers_x = p.fibers_y = 2 * 5 + 1;
  p.fiber_elements = 2 * 20;
  p.layers.push_back({"fat", 0.2, 2, 0.4});
  ElectrodeParameters e;
  e.needles.push_back({"belly", {0.13, -0.21, 2.07}});
  ElectrodeParameters::Grid g;
  g.name = "top";
  g.rows = 5;
  g.columns = 3;
  g.spacing = 0.2;
  g.centre_along = 2.2;
  e.grids.push_back(g);
  compare_lead_fields_with_full_solves(p, e, 6);
}
