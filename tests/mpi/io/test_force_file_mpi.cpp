// force.h5 at 1 and 2 ranks: synthetic activations whose fiber means are known in closed form
// give the per-unit and muscle sums exactly (fibers split across ranks along their length
// too); the nodes of a real mesh and motor-unit pool map to the units a one-rank reference pool
// gives; a restart keeps its checkpoint's rows; a NaN is an error on every rank.
#include <hdf5.h>
#include <petscsys.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../../support/over_ranks.hpp"
#include "muscle_emg/io/force_file.hpp"
#include "muscle_emg/io/hdf5_file.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/motor/motor_units.hpp"
#include "muscle_emg/util/error.hpp"

using namespace muscle_emg;

namespace {

std::string output(const std::string& name) {
  return std::string(MUSCLE_EMG_BINARY_DIR) + "/" + name + "_np" + std::to_string(test::ranks()) + ".h5";
}

std::string root_attribute(const std::string& path, const std::string& name) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t attribute = H5Aopen(file, name.c_str(), H5P_DEFAULT);
  const hid_t type = H5Aget_type(attribute);
  std::string value(H5Tget_size(type), '\0');
  H5Aread(attribute, type, value.data());
  H5Tclose(type);
  H5Aclose(attribute);
  H5Fclose(file);
  return value.c_str();
}

// The synthetic muscle: 6 fibers of 5 nodes; fiber f belongs to unit f % 3, fiber 5 to none.
// Global node g = k F + f (k slowest, as the mesh stores them), cut into contiguous rank pieces,
// so that at 2 ranks fibers are split along their length.
constexpr int F = 6, N = 5, U = 3;
int unit_of(int f) { return f == 5 ? -1 : f % U; }
// The fiber mean of the activation at time t [ms] (the k-term below has zero mean over k).
double fiber_mean(int f, double t) { return 0.01 * (f + 1) * t; }
double activation(int f, int k, double t) { return fiber_mean(f, t) + 0.003 * (k - (N - 1) / 2.0) * (f + 1); }

struct Piece {
  int first = 0, count = 0;
};
Piece piece() {
  const int total = F * N, size = test::ranks(), r = test::rank();
  const int first = total * r / size, last = total * (r + 1) / size;
  return {first, last - first};
}

ForceNodes synthetic_nodes() {
  ForceNodes nodes;
  nodes.fibers = F;
  nodes.units = U;
  const Piece p = piece();
  for (int g = p.first; g < p.first + p.count; ++g) {
    nodes.fiber.push_back(g % F);
    nodes.unit.push_back(unit_of(g % F));
  }
  return nodes;
}

std::vector<double> synthetic_activation(double t) {
  std::vector<double> a;
  const Piece p = piece();
  for (int g = p.first; g < p.first + p.count; ++g) a.push_back(activation(g % F, g / F, t));
  return a;
}

}  // namespace

TEST_CASE("force.h5 holds the activation summed per motor unit and over the muscle", "[io][force][mpi]") {
  const std::string path = output("test_force_file");
  const int T = static_cast<int>(ForceFile::block) + 44;  // two blocks: a full one and a flushed rest
  {
    ForceFile file(path, synthetic_nodes(), "active_stress", PETSC_COMM_WORLD);
    for (int s = 0; s < T; ++s) file.record(0.1 * s, synthetic_activation(0.1 * s).data());
    REQUIRE(file.written_samples() == static_cast<long>(ForceFile::block));
    file.close();
  }
  const Hdf5File file(path, Hdf5File::Mode::read, PETSC_COMM_WORLD);
  const std::vector<double> time = file.read_all("/time"), units = file.read_all("/unit_activation"),
                            muscle = file.read_all("/muscle_activation"),
                            fibers = file.read_all("/unit_fibers");
  REQUIRE(time.size() == static_cast<std::size_t>(T));
  REQUIRE(units.size() == static_cast<std::size_t>(T * U));
  REQUIRE(fibers == std::vector<double>{2, 2, 1});  // fibers 0 and 3, 1 and 4, 2
  double worst = 0;
  for (int s = 0; s < T; ++s) {
    const double t = 0.1 * s;
    REQUIRE(time[s] == t);
    double expected_muscle = 0;
    for (int f = 0; f < F; ++f) expected_muscle += fiber_mean(f, t);
    worst = std::max(worst, std::abs(muscle[s] - expected_muscle));
    for (int u = 0; u < U; ++u) {
      const double expected =
          fiber_mean(u, t) + fiber_mean(u + U, t);  // fiber u and fiber u + 3 (none for 2)
      worst = std::max(worst, std::abs(units[s * U + u] - (u == 2 ? fiber_mean(2, t) : expected)));
    }
  }
  REQUIRE(worst < 1e-13);  // max value 0.01 * 21 * 30 = 6.3: rounding only
  if (test::rank() == 0) {
    REQUIRE_THAT(root_attribute(path, "units"), Catch::Contains("not Newtons"));
    REQUIRE(root_attribute(path, "source") == "active_stress");
    REQUIRE(root_attribute(path, "fibers") == "6");
  }
}

TEST_CASE("a restarted force.h5 keeps the rows of its checkpoint", "[io][force][mpi]") {
  const std::string path = output("test_force_file_restart");
  {
    ForceFile file(path, synthetic_nodes(), "active_stress", PETSC_COMM_WORLD);
    for (int s = 0; s < 10; ++s) file.record(s, synthetic_activation(s).data());
  }
  {
    ForceFile file(path, synthetic_nodes(), "active_stress", PETSC_COMM_WORLD, 4);
    REQUIRE(file.samples() == 4);
    for (int s = 4; s < 6; ++s) file.record(s, synthetic_activation(s).data());
  }
  const Hdf5File file(path, Hdf5File::Mode::read, PETSC_COMM_WORLD);
  REQUIRE(file.read_all("/time") == std::vector<double>{0, 1, 2, 3, 4, 5});
  REQUIRE(file.read_all("/unit_activation").size() == 6 * U);
}

TEST_CASE("a non-finite activation stops every rank with the time it appeared", "[io][force][mpi]") {
  ForceFile file(output("test_force_file_nan"), synthetic_nodes(), "active_stress", PETSC_COMM_WORLD);
  file.record(0.0, synthetic_activation(0.0).data());
  std::vector<double> bad = synthetic_activation(0.5);
  if (test::rank() == 0 && !bad.empty()) bad.back() = std::numeric_limits<double>::quiet_NaN();
  file.record(0.5, bad.data());
  REQUIRE_THROWS_WITH(file.flush(),
                      "force.h5: the activation is not finite at t = 0.5 ms (the cell model's "
                      "output blew up)");
}

TEST_CASE("a mesh's fiber nodes map to the motor units of its pool on any decomposition",
          "[io][force][mpi]") {
  MeshParameters mp;
  mp.geometry.length = 1.0;
  mp.fibers_x = 9;
  mp.fibers_y = 7;
  mp.fiber_elements = 12;
  mp.ranks_per_node = 2;
  MotorUnitParameters motor;
  motor.enabled = true;
  motor.pool.count = 6;
  motor.pool.seed = 7;
  motor.excitation = {{0.0, 0.0}, {10.0, 0.5}};
  const std::vector<Decomposition> cuts = test::ranks() == 1
                                              ? std::vector<Decomposition>{{1, 1, 1}}
                                              : std::vector<Decomposition>{{2, 1, 1}, {1, 1, 2}};
  for (const Decomposition& d : cuts) {
    mp.requested = d;
    const MuscleMesh mesh(mp, PETSC_COMM_WORLD);
    const MotorUnits units(motor, FiberColumns::of(mesh), 10.0, PETSC_COMM_WORLD);
    const ForceNodes nodes = force_nodes(mesh, &units.pool());
    REQUIRE(nodes.fiber.size() == static_cast<std::size_t>(mesh.fiber_box().count()));
    // Activation 1 on fiber f's nodes at k, scaled by f + 1: fiber means f + 1, known per unit
    // from the pool's own table of the owned fibers (reduced over ranks).
    std::vector<double> a(nodes.fiber.size());
    for (std::size_t n = 0; n < a.size(); ++n) a[n] = static_cast<double>(nodes.fiber[n] + 1);
    std::vector<double> expected(static_cast<std::size_t>(units.pool().count()), 0.0);
    const GridBox& box = mesh.fiber_box();
    if (box.zs == 0)  // one owner per fiber column: the ranks holding its first node
      for (PetscInt j = box.ys; j < box.ys + box.ny; ++j)
        for (PetscInt i = box.xs; i < box.xs + box.nx; ++i)
          if (const int m = units.pool().motor_unit_of(i, j); m >= 0)
            expected[static_cast<std::size_t>(m)] += static_cast<double>(i + mp.fibers_x * j + 1);
    MPI_Allreduce(MPI_IN_PLACE, expected.data(), static_cast<int>(expected.size()), MPI_DOUBLE, MPI_SUM,
                  PETSC_COMM_WORLD);
    const std::string path = output("test_force_file_mesh");
    {
      ForceFile file(path, nodes, "active_stress", PETSC_COMM_WORLD);
      file.record(0.0, a.data());
    }
    const Hdf5File file(path, Hdf5File::Mode::read, PETSC_COMM_WORLD);
    const std::vector<double> sums = file.read_all("/unit_activation");
    REQUIRE(sums.size() == expected.size());
    for (std::size_t m = 0; m < sums.size(); ++m) REQUIRE(sums[m] == Approx(expected[m]).epsilon(1e-13));
    const double all = 0.5 * (mp.fibers_x * mp.fibers_y) * (mp.fibers_x * mp.fibers_y + 1);
    REQUIRE(file.read_all("/muscle_activation")[0] == Approx(all).epsilon(1e-13));
  }
  // Without motor units: the muscle's sum only.
  const MuscleMesh mesh(mp, PETSC_COMM_WORLD);
  const ForceNodes nodes = force_nodes(mesh, nullptr);
  REQUIRE(nodes.units == 0);
  std::vector<double> ones(nodes.fiber.size(), 1.0);
  const std::string path = output("test_force_file_no_units");
  {
    ForceFile file(path, nodes, "active_stress", PETSC_COMM_WORLD);
    file.record(0.0, ones.data());
  }
  const Hdf5File file(path, Hdf5File::Mode::read, PETSC_COMM_WORLD);
  REQUIRE_FALSE(file.exists("/unit_activation"));
  REQUIRE(file.read_all("/muscle_activation")[0] == Approx(mp.fibers_x * mp.fibers_y).epsilon(1e-13));
}
