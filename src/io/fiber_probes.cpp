#include "muscle_emg/io/fiber_probes.hpp"

#include <petscdmda.h>

#include <cmath>

#include "muscle_emg/io/hdf5_file.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/petsc.hpp"

namespace muscle_emg {

void ProbeParameters::declare(ParameterRegistry& r) {
  r.records("fiber.probes", "Fiber nodes whose Vm is written at every splitting step into probes.h5.");
  r.integer("fiber.probes[].i", std::nullopt, Range::non_negative(65535),
            "Fiber index i (x direction), below fibers.count_x (at most 65,536).");
  r.integer("fiber.probes[].j", std::nullopt, Range::non_negative(65535),
            "Fiber index j (y direction), below fibers.count_y (at most 65,536).");
  r.real("fiber.probes[].position", Dimension::fraction, 0.5, Range::between(0, 1),
         "Position along the fiber as a fraction of its nodes.");
}

ProbeParameters ProbeParameters::from(const ScenarioView& s, long fibers_x, long fibers_y) {
  ProbeParameters p;
  for (const auto& item : s.records("fiber.probes")) {
    Probe probe{item.integer("i"), item.integer("j"), item.real("position")};
    if (probe.i >= fibers_x)
      item.fail("i", "fiber index outside the grid", "< fibers.count_x = " + std::to_string(fibers_x));
    if (probe.j >= fibers_y)
      item.fail("j", "fiber index outside the grid", "< fibers.count_y = " + std::to_string(fibers_y));
    p.probes.push_back(probe);
  }
  return p;
}

FiberProbes::FiberProbes(const ProbeParameters& parameters, DM fiber_dm) : dm_(fiber_dm) {
  PetscInt P = 0, xs, ys, zs, nx, ny, nz;
  MUSCLE_EMG_PETSC(DMDAGetInfo(fiber_dm, nullptr, nullptr, nullptr, &P, nullptr, nullptr, nullptr, nullptr,
                               nullptr, nullptr, nullptr, nullptr, nullptr));
  MUSCLE_EMG_PETSC(DMDAGetCorners(fiber_dm, &xs, &ys, &zs, &nx, &ny, &nz));
  for (const auto& probe : parameters.probes) {
    const long k = std::lround(probe.position * static_cast<double>(P - 1));
    nodes_.push_back({probe.i, probe.j, k});
    const bool mine =
        probe.i >= xs && probe.i < xs + nx && probe.j >= ys && probe.j < ys + ny && k >= zs && k < zs + nz;
    local_.push_back(mine ? (probe.i - xs) + nx * ((probe.j - ys) + ny * (k - zs)) : -1);
  }
  values_.resize(nodes_.size());
}

void FiberProbes::record(double t, Vec vm) {
  if (nodes_.empty()) return;
  times_.push_back(t);
  VecReadView v(vm);
  for (std::size_t p = 0; p < nodes_.size(); ++p)
    if (local_[p] >= 0) values_[p].push_back(v[local_[p]]);
}

void FiberProbes::write(const std::string& directory, MPI_Comm comm) const {
  if (nodes_.empty()) return;
  const auto P = static_cast<std::int64_t>(nodes_.size()), steps = static_cast<std::int64_t>(times_.size());
  std::vector<std::int64_t> nodes;
  std::vector<double> positions(3 * nodes_.size(), 0.0);
  Vec coordinates = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(dm_, &coordinates));
  VecReadView c(coordinates);
  for (std::size_t p = 0; p < nodes_.size(); ++p) {
    for (int d = 0; d < 3; ++d) nodes.push_back(nodes_[p][d]);
    if (local_[p] >= 0)
      for (int d = 0; d < 3; ++d) positions[3 * p + d] = c[3 * local_[p] + d];
  }
  MPI_Allreduce(MPI_IN_PLACE, positions.data(), static_cast<int>(positions.size()), MPI_DOUBLE, MPI_SUM,
                comm);
  Hdf5File file(directory + "/probes.h5", Hdf5File::Mode::create, comm);
  file.write_replicated("/time", times_, {steps});
  file.write_replicated("/probes/nodes", nodes, {P, 3});
  file.write_replicated("/probes/position", positions, {P, 3});
  // One collective write per probe: its owner gives the whole series, the others nothing.
  const std::vector<double> none;
  for (std::size_t p = 0; p < nodes_.size(); ++p)
    file.write_pieces("/probes/" + std::to_string(p) + "/Vm", steps, 0, local_[p] >= 0 ? values_[p] : none);
}

}  // namespace muscle_emg
