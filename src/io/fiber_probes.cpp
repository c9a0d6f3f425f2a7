#include "muscle_emg/io/fiber_probes.hpp"

#include <petscdmda.h>

#include <cmath>

#include <hdf5.h>

#include <algorithm>

#include "muscle_emg/cell/cell_model_keys.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"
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
  r.strings("fiber.probes[].states", {"Vm"},
            "The states recorded at this node: Vm, or the cell model's state names (component/variable, or "
            "the variable alone where unique, e.g. m, h, n of Hodgkin-Huxley); all: every state.");
}

ProbeParameters ProbeParameters::from(const ScenarioView& s, long fibers_x, long fibers_y,
                                      const CellModel& cell) {
  ProbeParameters p;
  for (const auto& item : s.records("fiber.probes")) {
    Probe probe{item.integer("i"), item.integer("j"), item.real("position"),
                output_state_indices(item, "states", cell)};
    if (probe.i >= fibers_x)
      item.fail("i", "fiber index outside the grid", "< fibers.count_x = " + std::to_string(fibers_x));
    if (probe.j >= fibers_y)
      item.fail("j", "fiber index outside the grid", "< fibers.count_y = " + std::to_string(fibers_y));
    p.probes.push_back(probe);
  }
  return p;
}

namespace {

// Rank 0's serial HDF5 helpers for probes.h5.
void check(bool ok, const std::string& what) {
  if (!ok) throw RuntimeError("probes.h5: " + what + " failed");
}

void write_fixed(hid_t file, const std::string& path, hid_t type, const void* data,
                 std::vector<hsize_t> dims) {
  const hid_t links = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(links, 1);
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t set = H5Dcreate2(file, path.c_str(), type, space, links, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = set >= 0 && H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  H5Pclose(links);
  check(ok, "write " + path);
}

void create_series(hid_t file, const std::string& path) {
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = 4096;
  const hid_t links = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(links, 1);
  const hid_t layout = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(layout, 1, &chunk);
  const hid_t space = H5Screate_simple(1, &zero, &unlimited);
  const hid_t set = H5Dcreate2(file, path.c_str(), H5T_NATIVE_DOUBLE, space, links, layout, H5P_DEFAULT);
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  H5Pclose(layout);
  H5Pclose(links);
  check(set >= 0, "create " + path);
}

// Sets the length of the 1D series `path` to `rows` and writes `values` from row `from` on.
void write_series(hid_t file, const std::string& path, hsize_t rows, hsize_t from, const double* values,
                  hsize_t count) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  bool ok = set >= 0 && H5Dset_extent(set, &rows) >= 0;
  if (ok && count > 0) {
    const hid_t space = H5Dget_space(set);
    H5Sselect_hyperslab(space, H5S_SELECT_SET, &from, nullptr, &count, nullptr);
    const hid_t memory = H5Screate_simple(1, &count, nullptr);
    ok = H5Dwrite(set, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, values) >= 0;
    H5Sclose(memory);
    H5Sclose(space);
  }
  if (set >= 0) H5Dclose(set);
  check(ok, "append to " + path);
}

std::string series_path(std::size_t probe, const std::string& field) {
  return "/probes/" + std::to_string(probe) + "/" + field;
}

}  // namespace

FiberProbes::FiberProbes(const ProbeParameters& parameters, const CellModel& cell, DM fiber_dm,
                         const std::string& directory, MPI_Comm comm, long resume_samples)
    : dm_(fiber_dm), comm_(comm) {
  MPI_Comm_rank(comm, &rank_);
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
    for (const int state : probe.states)
      series_.push_back({nodes_.size() - 1, state, series_path(nodes_.size() - 1, cell.field_name(state))});
  }
  values_.resize(series_.size());
  if (nodes_.empty()) return;

  std::vector<std::int64_t> nodes;
  std::vector<double> positions(3 * nodes_.size(), 0.0);
  Vec coordinates = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(dm_, &coordinates));
  {
    VecReadView c(coordinates);
    for (std::size_t p = 0; p < nodes_.size(); ++p) {
      for (int d = 0; d < 3; ++d) nodes.push_back(nodes_[p][d]);
      if (local_[p] >= 0)
        for (int d = 0; d < 3; ++d) positions[3 * p + d] = c[3 * local_[p] + d];
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, positions.data(), static_cast<int>(positions.size()), MPI_DOUBLE, MPI_SUM,
                comm);
  int failed = 0;
  if (rank_ == 0) {
    const std::string path = directory + "/probes.h5";
    const auto count = static_cast<hsize_t>(nodes_.size());
    if (resume_samples >= 0) {
      file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
      failed = file_ < 0;
      for (std::size_t p = 0; !failed && p <= series_.size(); ++p) {
        const hsize_t rows = static_cast<hsize_t>(resume_samples);
        try {
          write_series(file_, p == series_.size() ? "/time" : series_[p].path, rows, 0, nullptr, 0);
        } catch (const RuntimeError&) {
          failed = 1;
        }
      }
      flushed_ = resume_samples;
    } else {
      file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
      failed = file_ < 0;
      if (!failed) {
        write_fixed(file_, "/probes/nodes", H5T_NATIVE_INT64, nodes.data(), {count, 3});
        write_fixed(file_, "/probes/position", H5T_NATIVE_DOUBLE, positions.data(), {count, 3});
        create_series(file_, "/time");
        for (const Series& series : series_) create_series(file_, series.path);
        H5Fflush(file_, H5F_SCOPE_GLOBAL);
      }
    }
  }
  MPI_Bcast(&failed, 1, MPI_INT, 0, comm);
  if (failed)
    throw RuntimeError("cannot " + std::string(resume_samples >= 0 ? "continue " : "create ") + directory +
                       "/probes.h5");
  flushed_ = std::max(0L, resume_samples);
}

FiberProbes::~FiberProbes() {
  if (file_ >= 0) H5Fclose(file_);
}

void FiberProbes::record(double t, const std::vector<Vec>& states) {
  if (nodes_.empty()) return;
  times_.push_back(t);
  for (std::size_t q = 0; q < series_.size(); ++q) {
    const long node = local_[series_[q].probe];
    if (node < 0) continue;
    const PetscScalar* v = nullptr;  // one value: VecGetArrayRead is a pointer, no copy
    MUSCLE_EMG_PETSC(VecGetArrayRead(states[static_cast<std::size_t>(series_[q].state)], &v));
    values_[q].push_back(v[node]);
    MUSCLE_EMG_PETSC(VecRestoreArrayRead(states[static_cast<std::size_t>(series_[q].state)], &v));
  }
}

void FiberProbes::flush() {
  if (nodes_.empty()) return;
  const std::size_t T = times_.size(), P = series_.size();
  // Every series' samples to rank 0: its probe's owner gives them, the others zeros.
  std::vector<double> block(T * P, 0.0);
  for (std::size_t p = 0; p < P; ++p)
    if (local_[series_[p].probe] >= 0)
      std::copy(values_[p].begin(), values_[p].end(), block.begin() + static_cast<long>(p * T));
  MPI_Reduce(rank_ == 0 ? MPI_IN_PLACE : block.data(), block.data(), static_cast<int>(block.size()),
             MPI_DOUBLE, MPI_SUM, 0, comm_);
  int failed = 0;
  if (rank_ == 0 && T > 0) {
    const auto from = static_cast<hsize_t>(flushed_), rows = from + T;
    try {
      write_series(file_, "/time", rows, from, times_.data(), T);
      for (std::size_t p = 0; p < P; ++p)
        write_series(file_, series_[p].path, rows, from, block.data() + p * T, T);
      check(H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0, "flush");
    } catch (const RuntimeError&) {
      failed = 1;
    }
  }
  MPI_Bcast(&failed, 1, MPI_INT, 0, comm_);
  if (failed) throw RuntimeError("cannot write probes.h5 (is the disk full?)");
  flushed_ += static_cast<long>(T);
  times_.clear();
  for (auto& v : values_) v.clear();
}

}  // namespace muscle_emg
