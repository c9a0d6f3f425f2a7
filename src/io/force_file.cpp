#include "muscle_emg/io/force_file.hpp"

#include <cmath>
#include <sstream>

#include "muscle_emg/io/hdf5_file.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/motor/motor_unit_pool.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

ForceNodes force_nodes(const MuscleMesh& mesh, const MotorUnitPool* pool) {
  const GridBox& box = mesh.fiber_box();
  ForceNodes nodes;
  nodes.fibers = mesh.sizes().fibers_x * mesh.sizes().fibers_y;
  nodes.units = pool != nullptr ? pool->count() : 0;
  nodes.fiber.reserve(static_cast<std::size_t>(box.count()));
  nodes.unit.reserve(static_cast<std::size_t>(box.count()));
  for (PetscInt k = box.zs; k < box.zs + box.nz; ++k)
    for (PetscInt j = box.ys; j < box.ys + box.ny; ++j)
      for (PetscInt i = box.xs; i < box.xs + box.nx; ++i) {
        nodes.fiber.push_back(i + mesh.sizes().fibers_x * j);
        nodes.unit.push_back(pool != nullptr ? pool->motor_unit_of(i, j) : -1);
      }
  return nodes;
}

ForceFile::ForceFile(const std::string& path, ForceNodes nodes, const std::string& source, MPI_Comm comm,
                     long resume_samples)
    : comm_(comm), unit_(std::move(nodes.unit)), units_(nodes.units) {
  MUSCLE_EMG_VERIFY(nodes.fiber.size() == unit_.size(), "force.h5: one fiber and one unit per node expected");
  // Nodes per fiber and each fiber's unit, over all ranks (a fiber may be split along its length).
  std::vector<std::int64_t> fiber_nodes(static_cast<std::size_t>(nodes.fibers), 0);
  std::vector<int> fiber_unit(static_cast<std::size_t>(nodes.fibers), -1);
  for (std::size_t n = 0; n < unit_.size(); ++n) {
    const std::int64_t f = nodes.fiber[n];
    MUSCLE_EMG_VERIFY(f >= 0 && f < nodes.fibers, "force.h5: a node's fiber is out of range");
    MUSCLE_EMG_VERIFY(unit_[n] >= -1 && unit_[n] < units_, "force.h5: a node's motor unit is out of range");
    ++fiber_nodes[static_cast<std::size_t>(f)];
    fiber_unit[static_cast<std::size_t>(f)] = unit_[n];
  }
  MPI_Allreduce(MPI_IN_PLACE, fiber_nodes.data(), static_cast<int>(fiber_nodes.size()), MPI_INT64_T, MPI_SUM,
                comm);
  MPI_Allreduce(MPI_IN_PLACE, fiber_unit.data(), static_cast<int>(fiber_unit.size()), MPI_INT, MPI_MAX, comm);
  weight_.resize(unit_.size());
  for (std::size_t n = 0; n < unit_.size(); ++n)
    weight_[n] = 1.0 / static_cast<double>(fiber_nodes[static_cast<std::size_t>(nodes.fiber[n])]);
  std::vector<std::int64_t> unit_fibers(static_cast<std::size_t>(units_), 0);
  std::int64_t fibers_with_nodes = 0;
  for (std::size_t f = 0; f < fiber_nodes.size(); ++f) {
    if (fiber_nodes[f] == 0) continue;
    ++fibers_with_nodes;
    if (fiber_unit[f] >= 0) ++unit_fibers[static_cast<std::size_t>(fiber_unit[f])];
  }

  file_ = std::make_unique<Hdf5File>(
      path, resume_samples >= 0 ? Hdf5File::Mode::append : Hdf5File::Mode::create, comm);
  if (resume_samples >= 0) {
    file_->truncate_rows(static_cast<std::size_t>(resume_samples));
    samples_ = written_ = resume_samples;
    file_->flush();
    return;
  }
  file_->write_attribute("generator", std::string("muscle-emg ") + MUSCLE_EMG_VERSION);
  file_->write_attribute(
      "quantity",
      "activation: the normalized active stress gamma of the cell model (in [0, 1]), averaged "
      "over each fiber's nodes and summed over a motor unit's fibers (unit_activation) or all "
      "fibers (muscle_activation)");
  file_->write_attribute("units",
                         "time: ms; unit_activation, muscle_activation: dimensionless, fully activated fiber "
                         "equivalents (not Newtons)");
  file_->write_attribute("source", source);
  file_->write_attribute("fibers", std::to_string(fibers_with_nodes));
  if (units_ > 0) file_->write_replicated("/unit_fibers", unit_fibers, {units_});
  file_->flush();
}

ForceFile::~ForceFile() {
  try {
    close();
  } catch (...) {
    // Destructors do not throw; close() explicitly to see errors.
  }
}

void ForceFile::record(double time, const double* activation) {
  MUSCLE_EMG_VERIFY(file_ != nullptr, "force.h5: a sample after close");
  const std::size_t width = static_cast<std::size_t>(units_) + 1;
  partial_.resize(partial_.size() + width, 0.0);
  double* row = partial_.data() + partial_.size() - width;
  double muscle = 0.0;
  for (std::size_t n = 0; n < unit_.size(); ++n) {
    const double share = weight_[n] * activation[n];
    muscle += share;
    if (unit_[n] >= 0) row[unit_[n]] += share;
  }
  row[units_] = muscle;
  times_.push_back(time);
  ++samples_;
  if (times_.size() >= block) write_buffer();
}

void ForceFile::write_buffer() {
  const std::size_t width = static_cast<std::size_t>(units_) + 1;
  const std::size_t T = times_.size();
  if (T == 0) return;
  MPI_Allreduce(MPI_IN_PLACE, partial_.data(), static_cast<int>(partial_.size()), MPI_DOUBLE, MPI_SUM, comm_);
  std::vector<double> units, muscle(T);
  units.reserve(T * static_cast<std::size_t>(units_));
  for (std::size_t t = 0; t < T; ++t) {
    const double* row = partial_.data() + t * width;
    if (!std::isfinite(row[units_])) {
      std::ostringstream message;
      message << "force.h5: the activation is not finite at t = " << times_[t]
              << " ms (the cell model's output blew up)";
      throw CollectiveError(message.str());  // every rank sees the same reduced sums
    }
    units.insert(units.end(), row, row + units_);
    muscle[t] = row[units_];
  }
  file_->append_row("/time", times_, {});
  file_->append_row("/muscle_activation", muscle, {});
  if (units_ > 0) file_->append_row("/unit_activation", units, {units_});
  written_ += static_cast<long>(T);
  times_.clear();
  partial_.clear();
}

void ForceFile::flush() {
  if (!file_) return;
  write_buffer();
  file_->flush();
}

void ForceFile::close() {
  if (!file_) return;
  flush();
  file_.reset();
}

}  // namespace muscle_emg
