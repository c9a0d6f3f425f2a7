#include "muscle_emg/io/grid_series.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "muscle_emg/io/hdf5_file.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

void FiberOutputStride::declare(ParameterRegistry& r) {
  r.integer("output.fiber_stride", 1, Range::at_least(1, 65536),
            "fibers.h5 keeps every k-th fiber in x and in y (fibers 0, k, 2k, ... of each axis; 1: all), "
            "so that a large run writes what will be looked at: 3 keeps 1/9 of the fibers. At most 65,536, "
            "the most fibers an axis has. Probes are not affected; a restart keeps the run's value.");
  r.integer("output.node_stride", 1, Range::at_least(1, 1000000),
            "fibers.h5 keeps every k-th node along each fiber (nodes 0, k, 2k, ...; 1: all; a k that "
            "divides fibers.elements keeps both fiber ends). At most fibers.elements (two nodes kept). "
            "Probes are not affected; a restart keeps the run's value.");
}

FiberOutputStride FiberOutputStride::from(const ScenarioView& s, const MeshParameters& mesh) {
  FiberOutputStride p;
  p.fibers = static_cast<int>(s.integer("output.fiber_stride"));
  p.nodes = static_cast<int>(s.integer("output.node_stride"));
  if (p.nodes > mesh.fiber_elements) {
    s.fail("output.node_stride",
           fmt::format("{} keeps one node of the {} along each fiber, no element", p.nodes,
                       mesh.fiber_elements + 1),
           fmt::format("at most fibers.elements = {}", mesh.fiber_elements));
  }
  return p;
}

namespace {

std::string step_name(std::size_t step) { return fmt::format("{:06d}", step); }

// The owned nodes of a Vec of `dm` as a contiguous array (components interleaved).
std::vector<double> owned_values(Vec v) {
  VecReadView view(v);
  return std::vector<double>(view.data(), view.data() + view.size());
}

}  // namespace

GridSeries::GridSeries(const std::string& directory, const std::string& name, DM dm, Topology topology,
                       MPI_Comm comm, long resume_steps, const std::array<PetscInt, 3>& stride)
    : directory_(directory), name_(name), dm_(dm), topology_(topology), comm_(comm), stride_(stride) {
  PetscInt dm_nodes[3] = {0, 0, 0};
  MUSCLE_EMG_PETSC(DMDAGetInfo(dm, nullptr, &dm_nodes[0], &dm_nodes[1], &dm_nodes[2], nullptr, nullptr,
                               nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr));
  MUSCLE_EMG_PETSC(
      DMDAGetCorners(dm, &dm_box_.xs, &dm_box_.ys, &dm_box_.zs, &dm_box_.nx, &dm_box_.ny, &dm_box_.nz));
  // The written grid: nodes 0, k, 2k, ... per axis; this rank writes those of its owned range
  // [s, s + n), the written indices [ceil(s / k), ceil((s + n) / k)).
  PetscInt* starts[3] = {&box_.xs, &box_.ys, &box_.zs};
  PetscInt* counts[3] = {&box_.nx, &box_.ny, &box_.nz};
  const PetscInt dm_starts[3] = {dm_box_.xs, dm_box_.ys, dm_box_.zs};
  const PetscInt dm_counts[3] = {dm_box_.nx, dm_box_.ny, dm_box_.nz};
  for (int a = 0; a < 3; ++a) {
    const PetscInt k = stride_[static_cast<std::size_t>(a)];
    MUSCLE_EMG_VERIFY(k >= 1, "GridSeries: a stride below 1");
    nodes_[static_cast<std::size_t>(a)] = FiberOutputStride::kept(dm_nodes[a], k);
    *starts[a] = (dm_starts[a] + k - 1) / k;
    *counts[a] = dm_counts[a] == 0 ? 0 : (dm_starts[a] + dm_counts[a] + k - 1) / k - *starts[a];
  }
  const PetscInt M = static_cast<PetscInt>(nodes_[0]), N = static_cast<PetscInt>(nodes_[1]),
                 P = static_cast<PetscInt>(nodes_[2]);
  // Elements owned by this rank: those whose lowest-index node it owns.
  auto clip = [](PetscInt start, PetscInt count, PetscInt last) {
    return std::max<PetscInt>(0, std::min(start + count, last) - start);
  };
  if (topology_ == Topology::fibers) {
    element_counts_ = {M, N, P - 1};
    element_box_ = {box_.xs, box_.ys, box_.zs, box_.nx, box_.ny, clip(box_.zs, box_.nz, P - 1)};
  } else {
    element_counts_ = {M - 1, N - 1, P - 1};
    element_box_ = {box_.xs,
                    box_.ys,
                    box_.zs,
                    clip(box_.xs, box_.nx, M - 1),
                    clip(box_.ys, box_.ny, N - 1),
                    clip(box_.zs, box_.nz, P - 1)};
  }
  const std::string path = directory + "/" + name + ".h5";
  if (resume_steps >= 0) {
    file_ = std::make_unique<Hdf5File>(path, Hdf5File::Mode::append, comm);
    resume(resume_steps);
  } else {
    file_ = std::make_unique<Hdf5File>(path, Hdf5File::Mode::create, comm);
    write_mesh();
  }
}

std::string GridSeries::stride_text() const {
  return fmt::format("{} {} {}", stride_[0], stride_[1], stride_[2]);
}

std::vector<double> GridSeries::kept_values(Vec v, int components) const {
  std::vector<double> all = owned_values(v);
  MUSCLE_EMG_VERIFY(static_cast<PetscInt>(all.size()) == dm_box_.count() * components,
                    "a field does not live on the " + name_ + " grid");
  if (stride_ == std::array<PetscInt, 3>{1, 1, 1}) return all;
  std::vector<double> kept;
  kept.reserve(static_cast<std::size_t>(box_.count() * components));
  for (PetscInt c = box_.zs; c < box_.zs + box_.nz; ++c)
    for (PetscInt b = box_.ys; b < box_.ys + box_.ny; ++b)
      for (PetscInt a = box_.xs; a < box_.xs + box_.nx; ++a) {
        const PetscInt local =
            (stride_[0] * a - dm_box_.xs) +
            dm_box_.nx * ((stride_[1] * b - dm_box_.ys) + dm_box_.ny * (stride_[2] * c - dm_box_.zs));
        const auto first = all.begin() + static_cast<std::ptrdiff_t>(local * components);
        kept.insert(kept.end(), first, first + components);
      }
  return kept;
}

void GridSeries::write_mesh() {
  file_->write_attribute("generator", std::string("muscle-emg ") + MUSCLE_EMG_VERSION);
  file_->write_attribute("stride", stride_text());
  Vec coordinates = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(dm_, &coordinates));
  const std::vector<double> xyz = kept_values(coordinates, 3);
  file_->write_box("/mesh/coordinates", nodes_, box_, 3, xyz.data());
  const std::int64_t M = nodes_[0], N = nodes_[1];
  const GridBox& e = element_box_;
  std::vector<std::int64_t> connectivity;
  for (PetscInt k = e.zs; k < e.zs + e.nz; ++k)
    for (PetscInt j = e.ys; j < e.ys + e.ny; ++j)
      for (PetscInt i = e.xs; i < e.xs + e.nx; ++i) {
        const std::int64_t n = i + M * (j + N * k);
        if (topology_ == Topology::fibers) {
          connectivity.insert(connectivity.end(), {n, n + M * N});
        } else {
          for (const std::int64_t base : {n, n + M * N}) {
            connectivity.insert(connectivity.end(), {base, base + 1, base + 1 + M, base + M});
          }
        }
      }
  file_->write_box("/mesh/topology", element_counts_, element_box_, topology_ == Topology::fibers ? 2 : 8,
                   connectivity.data());
  file_->flush();
}

namespace {

// The datasets directly in `group` with their component counts (1 for [N], C for [N, C]).
std::vector<std::pair<std::string, int>> datasets_in(hid_t file, const std::string& group) {
  std::vector<std::pair<std::string, int>> found;
  const hid_t g = H5Gopen2(file, group.c_str(), H5P_DEFAULT);
  if (g < 0) return found;
  hsize_t count = 0;
  H5Gget_num_objs(g, &count);
  for (hsize_t n = 0; n < count; ++n) {
    const ssize_t length = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, n, nullptr, 0, H5P_DEFAULT);
    if (length <= 0) continue;
    std::string name(static_cast<std::size_t>(length) + 1, '\0');  // any length, no fixed buffer
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, n, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(length));
    const hid_t set = H5Dopen2(g, name.c_str(), H5P_DEFAULT);
    if (set < 0) continue;
    const hid_t space = H5Dget_space(set);
    hsize_t dims[2] = {0, 1};
    const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
    found.emplace_back(name, rank == 2 ? static_cast<int>(dims[1]) : 1);
    H5Sclose(space);
    H5Dclose(set);
  }
  H5Gclose(g);
  return found;
}

}  // namespace

void GridSeries::resume(long steps) {
  // Steps of another grid cannot be appended: the caller refuses changed strides (located at
  // their keys); this guards the file itself.
  std::string written = "1 1 1";  // files from before the strides held the whole grid
  if (H5Aexists(file_->id(), "stride") > 0) {
    const Hdf5Handle attribute(H5Aopen(file_->id(), "stride", H5P_DEFAULT));
    const Hdf5Handle type(H5Aget_type(attribute));
    written.assign(H5Tget_size(type), '\0');
    hdf5_check(H5Aread(attribute, type, written.data()), "read " + name_ + ".h5@stride");
    written = written.substr(0, written.find('\0'));
  }
  MUSCLE_EMG_VERIFY(written == stride_text(),
                    name_ + ".h5 was written with strides " + written + ", this run has " + stride_text());
  const auto keep = static_cast<std::size_t>(steps);
  std::vector<double> times = file_->exists("/time") ? file_->read_all("/time") : std::vector<double>{};
  MUSCLE_EMG_VERIFY(times.size() >= keep, name_ + ".h5 holds " + std::to_string(times.size()) +
                                              " flushed steps, fewer than the checkpoint's " +
                                              std::to_string(keep));
  times.resize(keep);
  times_ = times;
  published_ = keep;
  file_->truncate_rows(keep);
  for (std::size_t s = keep; file_->exists("/steps/" + step_name(s)); ++s)
    file_->remove("/steps/" + step_name(s));
  for (const auto& field : datasets_in(file_->id(), "/mesh")) {
    if (field.first != "coordinates" && field.first != "topology") cell_fields_.push_back(field);
  }
  if (keep > 0) step_fields_ = datasets_in(file_->id(), "/steps/" + step_name(0));
  std::sort(step_fields_.begin(), step_fields_.end());
  file_->flush();
  write_xdmf();  // list the kept steps only: later ones were just dropped
}

GridSeries::~GridSeries() {
  try {
    publish();
  } catch (...) {
    // Destructors do not throw; the steps themselves are already on disk.
  }
}

void GridSeries::write_cell_field(const std::string& name, const std::vector<double>& values,
                                  int components) {
  for (const auto& field : cell_fields_)
    if (field.first == name) return;  // a resumed series has it already
  MUSCLE_EMG_VERIFY(stride_ == (std::array<PetscInt, 3>{1, 1, 1}), "cell fields of a subsampled " + name_);
  MUSCLE_EMG_VERIFY(static_cast<PetscInt>(values.size()) == element_box_.count() * components,
                    "cell field " + name + " has the wrong local size");
  file_->write_box("/mesh/" + name, element_counts_, element_box_, components, values.data());
  cell_fields_.emplace_back(name, components);
  file_->flush();
  xdmf_current_ = false;  // every step lists the cell fields: write the XDMF anew
}

void GridSeries::write_step(double time, const std::vector<Field>& fields) {
  // Fault injection for the tests: the last rank fails alone, as a full disk or a broken node
  // would, while the others enter the collective write (which must not hang the job).
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm_, &rank);
  MPI_Comm_size(comm_, &ranks);
  if (times_.size() == 3 && rank == ranks - 1 && fault_requested("write-fails")) {
    throw RuntimeError(name_ + ".h5: injected write failure (MUSCLE_EMG_FAULT=write-fails)");
  }
  const std::string group = "/steps/" + step_name(times_.size()) + "/";
  std::vector<std::pair<std::string, int>> names;
  for (const auto& f : fields) {
    const std::vector<double> values = kept_values(f.values, f.components);
    try {
      file_->write_box(group + f.name, nodes_, box_, f.components, values.data());
    } catch (const RuntimeError& e) {
      throw RuntimeError(directory_ + "/" + name_ + ".h5: " + e.what());  // which file
    }
    names.emplace_back(f.name, f.components);
  }
  // The same fields as the steps before (a resumed series read them back in HDF5's name order).
  std::sort(names.begin(), names.end());
  MUSCLE_EMG_VERIFY(times_.empty() || names == step_fields_, "output fields changed between steps");
  step_fields_ = names;
  times_.push_back(time);
  // A flush is an MPI file sync: costly when taken every step. Flush every few steps (and at
  // the end), and list in the XDMF only steps already on disk.
  if (times_.size() % flush_every == 0) publish();
}

void GridSeries::publish() {
  if (published_ == times_.size() && listed_ == published_ && xdmf_current_) return;
  for (std::size_t s = published_; s < times_.size(); ++s) file_->append_row("/time", {times_[s]}, {});
  file_->flush();
  published_ = times_.size();
  write_xdmf();
}

std::string GridSeries::xdmf_step(std::size_t s) const {
  const std::int64_t n = nodes_[0] * nodes_[1] * nodes_[2];
  const std::int64_t e = element_counts_[0] * element_counts_[1] * element_counts_[2];
  const int per_element = topology_ == Topology::fibers ? 2 : 8;
  const std::string h5 = name_ + ".h5:";
  auto item = [](const std::string& dims, const std::string& type, const std::string& path) {
    return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type +
           "\" Precision=\"8\" Format=\"HDF\">" + path + "</DataItem>";
  };
  auto dims = [](std::int64_t count, int components) {
    return components == 1 ? std::to_string(count) : std::to_string(count) + " " + std::to_string(components);
  };
  std::string x = fmt::format("   <Grid Name=\"{}_{}\" GridType=\"Uniform\">\n    <Time Value=\"{}\"/>\n",
                              name_, s, times_[s]);
  if (topology_ == Topology::fibers) {
    x += fmt::format("    <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"{}\">",
                     e);
  } else {
    x += fmt::format("    <Topology TopologyType=\"Hexahedron\" NumberOfElements=\"{}\">", e);
  }
  x += item(dims(e, per_element), "Int", h5 + "/mesh/topology") + "</Topology>\n" +
       "    <Geometry GeometryType=\"XYZ\">" + item(dims(n, 3), "Float", h5 + "/mesh/coordinates") +
       "</Geometry>\n";
  for (const auto& [field, c] : cell_fields_) {
    x += "    <Attribute Name=\"" + field + "\" AttributeType=\"" + (c == 1 ? "Scalar" : "Vector") +
         "\" Center=\"Cell\">" + item(dims(e, c), "Float", h5 + "/mesh/" + field) + "</Attribute>\n";
  }
  for (const auto& [field, c] : step_fields_) {
    x += "    <Attribute Name=\"" + field + "\" AttributeType=\"" + (c == 1 ? "Scalar" : "Vector") +
         "\" Center=\"Node\">" + item(dims(n, c), "Float", h5 + "/steps/" + step_name(s) + "/" + field) +
         "</Attribute>\n";
  }
  return x + "   </Grid>\n";
}

void GridSeries::write_xdmf() {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  const bool anew = !xdmf_current_;
  listed_ = published_;
  xdmf_current_ = true;
  if (rank != 0) return;
  static const std::string tail = "  </Grid>\n </Domain>\n</Xdmf>\n";
  const std::string path = directory_ + "/" + name_ + ".xdmf";
  if (anew) {
    // A new file, written whole to a temporary name and renamed over the old one.
    std::string text =
        "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
        "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n <Domain>\n"
        "  <Grid Name=\"" +
        name_ + "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t s = 0; s < published_; ++s) text += xdmf_step(s);
    const std::string tmp = path + ".tmp";
    {
      std::ofstream x(tmp, std::ios::binary);
      x << text << tail;
      if (!x) throw RuntimeError("cannot write " + tmp);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw RuntimeError("cannot rename " + tmp + " to " + path);
    xdmf_tail_ = static_cast<long>(text.size());
  } else if (xdmf_listed_ < published_) {
    // The new steps and the closing tags over the old closing tags, in one write: the file
    // never lists a step whose data is not flushed, and it only grows.
    std::string text;
    for (std::size_t s = xdmf_listed_; s < published_; ++s) text += xdmf_step(s);
    const std::string chunk = text + tail;
    std::FILE* f = std::fopen(path.c_str(), "r+b");
    if (f == nullptr) throw RuntimeError("cannot reopen " + path);
    const bool ok = std::fseek(f, xdmf_tail_, SEEK_SET) == 0 &&
                    std::fwrite(chunk.data(), 1, chunk.size(), f) == chunk.size() && std::fflush(f) == 0;
    std::fclose(f);
    if (!ok) throw RuntimeError("cannot write " + path);
    xdmf_tail_ += static_cast<long>(text.size());
  }
  xdmf_listed_ = published_;
}

}  // namespace muscle_emg
