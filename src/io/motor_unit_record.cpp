#include "muscle_emg/io/motor_unit_record.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <tuple>

#include "muscle_emg/io/hdf5_file.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

const char* source_name(FiringSource s) {
  switch (s) {
    case FiringSource::csv:
      return "csv";
    case FiringSource::table:
      return "table";
    case FiringSource::recruitment:
      break;
  }
  return "recruitment";
}

// The per-fiber datasets: the k = 0 slice of the fiber grid, [Fx Fy] in natural order.
void write_fiber_datasets(Hdf5File& file, const MotorUnits& units, const MuscleMesh& mesh) {
  const FiberColumns& c = units.columns();
  const std::array<std::int64_t, 3> global{c.fibers_x, c.fibers_y, 1};
  GridBox slice{c.box.xs, c.box.ys, 0, c.box.nx, c.box.ny, 1};
  if (!c.owns_first_slice()) slice = GridBox{};  // writes nothing, joins the collective call
  const auto local = static_cast<std::size_t>(slice.count());
  std::vector<std::int64_t> mu(local), node(local);
  std::vector<double> position(3 * local);
  std::size_t n = 0;
  for (PetscInt j = slice.ys; j < slice.ys + slice.ny; ++j) {
    for (PetscInt i = slice.xs; i < slice.xs + slice.nx; ++i, ++n) {
      mu[n] = units.pool().motor_unit_of(i, j);
      node[n] = units.junction_node(i, j);
      const Point3 p = mesh.fiber_point(i, j, static_cast<PetscInt>(node[n]));
      for (int d = 0; d < 3; ++d)
        position[3 * n + static_cast<std::size_t>(d)] = p[static_cast<std::size_t>(d)];
    }
  }
  file.write_box("/fibers/motor_unit", global, slice, 1, mu.data());
  file.write_box("/fibers/junction_node", global, slice, 1, node.data());
  file.write_box("/fibers/junction_position", global, slice, 3, position.data());
}

// Territory centres [cm] at mid-length: from the geometry's formula, or (mesh file) the nearest
// fiber's node, given by the rank that owns it (one Allreduce for all MUs).
std::vector<double> territory_centre_positions(const MotorUnits& units, const MuscleMesh& mesh,
                                               MPI_Comm comm) {
  const MotorUnitPool& pool = units.pool();
  const Geometry& geometry = mesh.geometry();
  std::vector<double> out(3 * static_cast<std::size_t>(pool.count()), 0.0);
  const FiberColumns& c = units.columns();
  const PetscInt k = (c.fiber_nodes - 1) / 2;
  for (int m = 0; m < pool.count(); ++m) {
    const MotorUnitTerritory& t = pool.territories()[static_cast<std::size_t>(m)];
    Point3 p{0.0, 0.0, 0.0};
    if (geometry.parameters().shape != Shape::file) {
      p = geometry.muscle_point(t.x, t.y, 0.5 * geometry.parameters().length);
    } else {
      auto nearest = [](double X, PetscInt n) {
        return static_cast<PetscInt>(std::lround(0.5 * (X + 1.0) * (n - 1)));
      };
      const PetscInt i = nearest(t.x, c.fibers_x), j = nearest(t.y, c.fibers_y);
      const GridBox& b = c.box;
      const bool mine =
          b.count() > 0 && i >= b.xs && i < b.xs + b.nx && j >= b.ys && j < b.ys + b.ny && c.owns_node(k);
      if (mine) p = mesh.fiber_point(i, j, k);
    }
    std::copy(p.begin(), p.end(), out.begin() + 3 * m);
  }
  if (geometry.parameters().shape == Shape::file) {
    MPI_Allreduce(MPI_IN_PLACE, out.data(), static_cast<int>(out.size()), MPI_DOUBLE, MPI_SUM, comm);
  }
  return out;
}

void write_motor_unit_table(Hdf5File& file, const MotorUnits& units, const MuscleMesh& mesh, MPI_Comm comm) {
  const MotorUnitPool& pool = units.pool();
  const auto n = static_cast<std::int64_t>(pool.count());
  std::vector<double> threshold, peak, centre, radius;
  const std::vector<double> centre_position = territory_centre_positions(units, mesh, comm);
  for (int m = 0; m < pool.count(); ++m) {
    threshold.push_back(units.recruitment().threshold(m));
    peak.push_back(units.recruitment().peak_rate(m));
    const MotorUnitTerritory& t = pool.territories()[static_cast<std::size_t>(m)];
    centre.insert(centre.end(), {t.x, t.y});
    radius.push_back(t.radius);
  }
  file.write_replicated("/motor_units/share", pool.shares(), {n});
  file.write_replicated("/motor_units/fiber_count", pool.fiber_counts(), {n});
  file.write_replicated("/motor_units/threshold", threshold, {n});
  file.write_replicated("/motor_units/peak_rate", peak, {n});
  file.write_replicated("/motor_units/territory_centre", centre, {n, 2});
  file.write_replicated("/motor_units/territory_radius", radius, {n});
  file.write_replicated("/motor_units/territory_centre_position", centre_position, {n, 3});
  file.write_replicated("/motor_units/maximal_excitation",
                        std::vector<double>{units.recruitment().maximal_excitation()}, {1});
}

void write_firings(Hdf5File& file, const FiringTimes& times) {
  std::vector<double> flat;
  std::vector<std::int64_t> offsets{0}, mu;
  for (std::size_t m = 0; m < times.size(); ++m) {
    flat.insert(flat.end(), times[m].begin(), times[m].end());
    mu.insert(mu.end(), times[m].size(), static_cast<std::int64_t>(m));
    offsets.push_back(static_cast<std::int64_t>(flat.size()));
  }
  const auto total = static_cast<std::int64_t>(flat.size());
  file.write_replicated("/firings/time", flat, {total});
  file.write_replicated("/firings/motor_unit", mu, {total});
  file.write_replicated("/firings/offsets", offsets, {static_cast<std::int64_t>(offsets.size())});
}

}  // namespace

void write_motor_units_h5(const std::string& path, const MotorUnits& units, const MuscleMesh& mesh,
                          MPI_Comm comm) {
  Hdf5File file(path, Hdf5File::Mode::create, comm);
  const MotorUnitParameters& p = units.parameters();
  file.write_attribute(
      "units", "time ms, rate Hz, position cm, threshold in excitation units, territory in logical [-1,1]");
  file.write_attribute("firing_source", source_name(p.source));
  file.write_attribute("seed", std::to_string(p.pool.seed));
  file.write_attribute("fiber_grid", fmt::format("{} x {} fibers of {} nodes", units.columns().fibers_x,
                                                 units.columns().fibers_y, units.columns().fiber_nodes));
  write_fiber_datasets(file, units, mesh);
  write_motor_unit_table(file, units, mesh, comm);
  write_firings(file, units.firing_times());
}

void write_firings_csv(const std::string& path, const FiringTimes& times, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  int ok = 1;
  if (rank == 0) {
    std::vector<std::pair<double, int>> all;
    for (std::size_t m = 0; m < times.size(); ++m) {
      for (double t : times[m]) all.emplace_back(t, static_cast<int>(m));
    }
    std::sort(all.begin(), all.end());
    std::ofstream out(path);
    out << "# motor-unit firings of muscle-emg: mu = 0-based MU index, time_ms = firing time [ms]\n";
    out << "mu,time_ms\n";
    for (const auto& [t, m] : all) out << fmt::format("{},{:.17g}\n", m, t);
    ok = static_cast<bool>(out);
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) throw RuntimeError("cannot write " + path);
}

}  // namespace muscle_emg
