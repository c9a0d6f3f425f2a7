#include "muscle_emg/io/grid_series.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>

#include "muscle_emg/io/hdf5_file.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

std::string step_name(std::size_t step) { return fmt::format("{:06d}", step); }

// The owned nodes of a Vec of `dm` as a contiguous array (components interleaved).
std::vector<double> owned_values(Vec v) {
  VecReadView view(v);
  return std::vector<double>(view.data(), view.data() + view.size());
}

}  // namespace

GridSeries::GridSeries(const std::string& directory, const std::string& name, DM dm, Topology topology,
                       MPI_Comm comm)
    : directory_(directory), name_(name), dm_(dm), topology_(topology), comm_(comm) {
  PetscInt M = 0, N = 0, P = 0;
  MUSCLE_EMG_PETSC(DMDAGetInfo(dm, nullptr, &M, &N, &P, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                               nullptr, nullptr, nullptr));
  nodes_ = {M, N, P};
  MUSCLE_EMG_PETSC(DMDAGetCorners(dm, &box_.xs, &box_.ys, &box_.zs, &box_.nx, &box_.ny, &box_.nz));
  file_ = std::make_unique<Hdf5File>(directory + "/" + name + ".h5", Hdf5File::Mode::create, comm);
  file_->write_attribute("generator", std::string("muscle-emg ") + MUSCLE_EMG_VERSION);

  Vec coordinates = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(dm, &coordinates));
  const std::vector<double> xyz = owned_values(coordinates);
  file_->write_box("/mesh/coordinates", nodes_, box_, 3, xyz.data());

  // Elements owned by this rank: those whose lowest-index node it owns.
  auto clip = [](PetscInt start, PetscInt count, PetscInt last) {
    return std::max<PetscInt>(0, std::min(start + count, last) - start);
  };
  std::vector<std::int64_t> connectivity;
  if (topology_ == Topology::fibers) {
    element_counts_ = {M, N, P - 1};
    element_box_ = {box_.xs, box_.ys, box_.zs, box_.nx, box_.ny, clip(box_.zs, box_.nz, P - 1)};
    const GridBox& e = element_box_;
    for (PetscInt k = e.zs; k < e.zs + e.nz; ++k)
      for (PetscInt j = e.ys; j < e.ys + e.ny; ++j)
        for (PetscInt i = e.xs; i < e.xs + e.nx; ++i) {
          const std::int64_t n = i + M * (j + N * k);
          connectivity.push_back(n);
          connectivity.push_back(n + M * N);
        }
    file_->write_box("/mesh/topology", element_counts_, element_box_, 2, connectivity.data());
  } else {
    element_counts_ = {M - 1, N - 1, P - 1};
    element_box_ = {box_.xs,
                    box_.ys,
                    box_.zs,
                    clip(box_.xs, box_.nx, M - 1),
                    clip(box_.ys, box_.ny, N - 1),
                    clip(box_.zs, box_.nz, P - 1)};
    const GridBox& e = element_box_;
    for (PetscInt k = e.zs; k < e.zs + e.nz; ++k)
      for (PetscInt j = e.ys; j < e.ys + e.ny; ++j)
        for (PetscInt i = e.xs; i < e.xs + e.nx; ++i) {
          const std::int64_t n = i + M * (j + N * k);
          const std::int64_t up = M * N;
          for (const std::int64_t base : {n, n + up}) {
            connectivity.insert(connectivity.end(), {base, base + 1, base + 1 + M, base + M});
          }
        }
    file_->write_box("/mesh/topology", element_counts_, element_box_, 8, connectivity.data());
  }
  file_->flush();
}

GridSeries::~GridSeries() {
  try {
    file_->write_replicated("/time", times_, {static_cast<std::int64_t>(times_.size())});
    publish();
  } catch (...) {
    // Destructors do not throw; the steps themselves are already on disk.
  }
}

void GridSeries::write_cell_field(const std::string& name, const std::vector<double>& values,
                                  int components) {
  MUSCLE_EMG_VERIFY(static_cast<PetscInt>(values.size()) == element_box_.count() * components,
                    "cell field " + name + " has the wrong local size");
  file_->write_box("/mesh/" + name, element_counts_, element_box_, components, values.data());
  cell_fields_.emplace_back(name, components);
  file_->flush();
}

void GridSeries::write_step(double time, const std::vector<Field>& fields) {
  const std::string group = "/steps/" + step_name(times_.size()) + "/";
  std::vector<std::pair<std::string, int>> names;
  for (const auto& f : fields) {
    const std::vector<double> values = owned_values(f.values);
    MUSCLE_EMG_VERIFY(static_cast<PetscInt>(values.size()) == box_.count() * f.components,
                      "field " + f.name + " does not live on the " + name_ + " grid");
    file_->write_box(group + f.name, nodes_, box_, f.components, values.data());
    names.emplace_back(f.name, f.components);
  }
  MUSCLE_EMG_VERIFY(times_.empty() || names == step_fields_, "output fields changed between steps");
  step_fields_ = names;
  times_.push_back(time);
  // A flush is an MPI file sync: costly when taken every step. Flush every few steps (and at
  // the end), and list in the XDMF only steps already on disk.
  if (times_.size() % flush_every == 0) publish();
}

void GridSeries::publish() {
  file_->flush();
  published_ = times_.size();
  write_xdmf();
}

void GridSeries::write_xdmf() const {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank != 0) return;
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
  const std::string tmp = directory_ + "/" + name_ + ".xdmf.tmp";
  {
    std::ofstream x(tmp);
    x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n <Domain>\n"
      << "  <Grid Name=\"" << name_ << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t s = 0; s < published_; ++s) {
      x << "   <Grid Name=\"" << name_ << "_" << s << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << times_[s] << "\"/>\n";
      if (topology_ == Topology::fibers) {
        x << "    <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << e
          << "\">";
      } else {
        x << "    <Topology TopologyType=\"Hexahedron\" NumberOfElements=\"" << e << "\">";
      }
      x << item(dims(e, per_element), "Int", h5 + "/mesh/topology") << "</Topology>\n"
        << "    <Geometry GeometryType=\"XYZ\">" << item(dims(n, 3), "Float", h5 + "/mesh/coordinates")
        << "</Geometry>\n";
      for (const auto& [field, c] : cell_fields_) {
        x << "    <Attribute Name=\"" << field << "\" AttributeType=\"" << (c == 1 ? "Scalar" : "Vector")
          << "\" Center=\"Cell\">" << item(dims(e, c), "Float", h5 + "/mesh/" + field) << "</Attribute>\n";
      }
      for (const auto& [field, c] : step_fields_) {
        x << "    <Attribute Name=\"" << field << "\" AttributeType=\"" << (c == 1 ? "Scalar" : "Vector")
          << "\" Center=\"Node\">" << item(dims(n, c), "Float", h5 + "/steps/" + step_name(s) + "/" + field)
          << "</Attribute>\n";
      }
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  std::rename(tmp.c_str(), (directory_ + "/" + name_ + ".xdmf").c_str());
}

}  // namespace muscle_emg
