// The motor layer is identical on any number of ranks: each rank's fibers get the MU and the
// junction that a one-rank reference (the whole fiber grid on one rank) gives them, the MU
// table and firings agree exactly, every stimulation event lands on exactly one rank, and
// motor_units.h5 holds the reference in natural order.
#include <hdf5.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "../../support/over_ranks.hpp"
#include "muscle_emg/io/motor_unit_record.hpp"
#include "muscle_emg/motor/motor_unit_stimulation.hpp"
#include "muscle_emg/motor/motor_units.hpp"

using namespace muscle_emg;

namespace {

int rank() {
  int r = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &r);
  return r;
}

MeshParameters mesh_parameters(Decomposition d) {
  MeshParameters p;
  p.geometry.length = 2.0;
  p.fibers_x = 19;
  p.fibers_y = 13;
  p.fiber_elements = 30;
  p.requested = d;
  p.ranks_per_node = 2;
  return p;
}

MotorUnitParameters motor_parameters() {
  MotorUnitParameters p;
  p.enabled = true;
  p.pool.count = 25;
  p.pool.seed = 42;
  p.excitation = {{0.0, 0.0}, {200.0, 0.7}, {300.0, 0.7}};
  p.innervation.spread = 0.4;  // junctions on both sides of a cut along z
  return p;
}

FiberColumns whole(const MeshParameters& m) {
  const MeshSizes s = MeshSizes::of(m);
  const auto fx = static_cast<PetscInt>(s.fibers_x), fy = static_cast<PetscInt>(s.fibers_y),
             nz = static_cast<PetscInt>(s.fiber_nodes);
  return {fx, fy, nz, GridBox{0, 0, 0, fx, fy, nz},
          m.geometry.length / static_cast<double>(s.fiber_nodes - 1)};
}

std::vector<Decomposition> decompositions() {
  if (test::ranks() == 1) return {{1, 1, 1}};
  return {{2, 1, 1}, {1, 2, 1}, {1, 1, 2}};  // cuts across the fibers, and along them
}

}  // namespace

TEST_CASE("the same seed gives the same pool, firings and junctions on any ranks", "[motor][mpi]") {
  for (const Decomposition& d : decompositions()) {
    const MeshParameters mp = mesh_parameters(d);
    const MuscleMesh mesh(mp, PETSC_COMM_WORLD);
    const MotorUnits distributed(motor_parameters(), FiberColumns::of(mesh), 300.0, PETSC_COMM_WORLD);
    const MotorUnits reference(motor_parameters(), whole(mp), 300.0, PETSC_COMM_SELF);
    const FiberColumns& c = distributed.columns();
    long mismatches = 0;
    for (PetscInt j = c.box.ys; j < c.box.ys + c.box.ny && c.local_count() > 0; ++j) {
      for (PetscInt i = c.box.xs; i < c.box.xs + c.box.nx; ++i) {
        mismatches += distributed.pool().motor_unit_of(i, j) != reference.pool().motor_unit_of(i, j);
        mismatches += distributed.junction_node(i, j) != reference.junction_node(i, j);
      }
    }
    mismatches += distributed.pool().fiber_counts() != reference.pool().fiber_counts();
    mismatches += distributed.pool().expected_counts() != reference.pool().expected_counts();
    mismatches += distributed.firing_times() != reference.firing_times();
    for (int m = 0; m < 25; ++m) {
      const auto& a = distributed.pool().territories()[static_cast<std::size_t>(m)];
      const auto& b = reference.pool().territories()[static_cast<std::size_t>(m)];
      mismatches += a.x != b.x || a.y != b.y || a.radius != b.radius;
    }
    CHECK(test::sum_over_ranks(mismatches) == 0);

    // Every event of the reference lands on the ranks owning a node of its stimulated span:
    // with one node (the junction) on exactly one rank.
    for (const int nodes : {1, 3}) {
      MotorUnitParameters mp_nodes = motor_parameters();
      mp_nodes.stimulus.length = nodes * FiberColumns::of(mesh).element_length;
      const MotorUnits spread(mp_nodes, FiberColumns::of(mesh), 300.0, PETSC_COMM_WORLD);
      const MotorUnits single(mp_nodes, whole(mp), 300.0, PETSC_COMM_SELF);
      const auto all = single.events_between(0.0, 300.0);
      const auto mine = spread.events_between(0.0, 300.0);
      std::vector<StimulationEvent> expected;
      for (const auto& e : all) {
        const auto [first, last] = single.stimulated_nodes(e.k);
        if (c.local_count() > 0 && e.i >= c.box.xs && e.i < c.box.xs + c.box.nx && e.j >= c.box.ys &&
            e.j < c.box.ys + c.box.ny && first < c.box.zs + c.box.nz && last >= c.box.zs) {
          expected.push_back(e);
        }
      }
      CHECK(test::sum_over_ranks(mine != expected) == 0);
      if (nodes == 1)
        CHECK(test::sum_over_ranks(static_cast<long>(mine.size())) == static_cast<long>(all.size()));
      // Handed to the fiber layer, every stimulated node is scheduled once over all ranks.
      Stimulation stimulation(mesh.fiber_box(), mesh.sizes().fiber_nodes,
                              FiberColumns::of(mesh).element_length);
      MotorUnitStimulation hookup(spread, stimulation);
      const auto scheduled = static_cast<long>(hookup.schedule_until(150.0) + hookup.schedule_until(300.0));
      CHECK(test::sum_over_ranks(scheduled) == nodes * static_cast<long>(all.size()));
      CHECK(all.size() > 100);
    }
  }
}

TEST_CASE("motor_units.h5 holds the MU of each fiber in natural order and the firings", "[motor][mpi]") {
  const MeshParameters mp = mesh_parameters(decompositions().back());
  const MuscleMesh mesh(mp, PETSC_COMM_WORLD);
  const MotorUnits units(motor_parameters(), FiberColumns::of(mesh), 300.0, PETSC_COMM_WORLD);
  const std::string dir =
      std::string(MUSCLE_EMG_BINARY_DIR) + "/test_output/motor_np" + std::to_string(test::ranks());
  if (rank() == 0) std::filesystem::create_directories(dir);
  MPI_Barrier(PETSC_COMM_WORLD);
  write_motor_units_h5(dir + "/motor_units.h5", units, mesh, PETSC_COMM_WORLD);
  write_firings_csv(dir + "/firings.csv", units.firing_times(), PETSC_COMM_WORLD);

  // Rank 0 reads the files back; failures are counted (no REQUIRE: the other rank waits in the sum).
  long bad = 0;
  if (rank() == 0)
    bad = [&]() -> long {
      long bad = 0;
      const MotorUnits reference(motor_parameters(), whole(mp), 300.0, PETSC_COMM_SELF);
      const hid_t file = H5Fopen((dir + "/motor_units.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      if (file < 0) return 1;
      auto read_ints = [&](const char* name) {
        const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
        const hid_t space = H5Dget_space(set);
        std::vector<std::int64_t> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
        H5Dread(set, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        H5Sclose(space);
        H5Dclose(set);
        return v;
      };
      auto read_reals = [&](const char* name) {
        const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
        const hid_t space = H5Dget_space(set);
        std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
        H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        H5Sclose(space);
        H5Dclose(set);
        return v;
      };
      const auto mu = read_ints("/fibers/motor_unit");
      const auto node = read_ints("/fibers/junction_node");
      if (mu.size() != 19u * 13u || node.size() != mu.size()) return 1;
      for (PetscInt j = 0; j < 13; ++j) {
        for (PetscInt i = 0; i < 19; ++i) {
          bad += mu[static_cast<std::size_t>(i + 19 * j)] != reference.pool().motor_unit_of(i, j);
          bad += node[static_cast<std::size_t>(i + 19 * j)] != reference.junction_node(i, j);
        }
      }
      const auto times = read_reals("/firings/time");
      const auto offsets = read_ints("/firings/offsets");
      if (offsets.size() != 26u || offsets.back() != static_cast<std::int64_t>(times.size())) return 1;
      for (std::size_t m = 0; m < 25; ++m) {
        const std::vector<double> t(times.begin() + offsets[m], times.begin() + offsets[m + 1]);
        bad += t != reference.firing_times()[m];
      }
      bad += read_ints("/motor_units/fiber_count") != reference.pool().fiber_counts();
      H5Fclose(file);
      // The CSV reads back to the same firings.
      bad += read_firing_csv(dir + "/firings.csv", 25, 1e9) != reference.firing_times();
      return bad;
    }();
  CHECK(test::sum_over_ranks(bad) == 0);
}

TEST_CASE("the census counts units with fibers and firing units, the same on any ranks", "[motor][mpi]") {
  // 7 x 7 fibers for 100 units: many units get no fiber (the case).
  MeshParameters m = mesh_parameters({0, 0, 0});
  m.fibers_x = m.fibers_y = 7;
  m.requested = test::ranks() == 1 ? Decomposition{1, 1, 1} : Decomposition{2, 1, 1};
  MotorUnitParameters p = motor_parameters();
  p.pool.count = 100;
  const MuscleMesh mesh(m, PETSC_COMM_WORLD);
  const MotorUnits units(p, FiberColumns::of(mesh), 300.0, PETSC_COMM_WORLD);
  const MotorUnits::Census c = units.census();
  // Independently: units that own a fiber, from a one-rank pool over the whole grid.
  const MotorUnits reference(p, whole(m), 300.0, PETSC_COMM_SELF);
  std::vector<bool> has(100, false);
  for (PetscInt j = 0; j < 7; ++j)
    for (PetscInt i = 0; i < 7; ++i)
      has[static_cast<std::size_t>(reference.pool().motor_unit_of(i, j))] = true;
  int with = 0, firing = 0, both = 0;
  for (int u = 0; u < 100; ++u) {
    const bool fires = !reference.firing_times()[static_cast<std::size_t>(u)].empty();
    with += has[static_cast<std::size_t>(u)];
    firing += fires;
    both += fires && has[static_cast<std::size_t>(u)];
  }
  CHECK(c.units == 100);
  CHECK(c.with_fibers == with);
  CHECK(c.with_fibers < 50);
  CHECK(c.firing == firing);
  CHECK(c.firing_with_fibers == both);
  CHECK(static_cast<int>(c.without_fibers.size()) == 100 - with);
  const auto lines = units.census_report();
  REQUIRE(lines.size() == 2);
  CHECK(lines[1].rfind("warning: ", 0) == 0);
}
