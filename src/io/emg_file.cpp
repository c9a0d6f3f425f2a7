#include "muscle_emg/io/emg_file.hpp"

#include "muscle_emg/io/hdf5_file.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

EmgFile::EmgFile(const std::string& path, const Electrodes& electrodes, MPI_Comm comm, long resume_samples)
    : electrodes_(electrodes),
      file_(std::make_unique<Hdf5File>(
          path, resume_samples >= 0 ? Hdf5File::Mode::append : Hdf5File::Mode::create, comm)) {
  Hdf5File& file = *file_;
  if (resume_samples >= 0) {
    file.truncate_rows(static_cast<std::size_t>(resume_samples));
    samples_ = static_cast<std::size_t>(resume_samples);
    file.flush();
    return;
  }
  const ElectrodeParameters& p = electrodes.parameters();
  const auto E = static_cast<std::int64_t>(electrodes.size());
  file.write_attribute("generator", std::string("muscle-emg ") + MUSCLE_EMG_VERSION);
  std::string needles, grids, faces;
  for (const auto& n : p.needles) needles += (needles.empty() ? "" : ",") + n.name;
  for (const auto& g : p.grids) {
    grids += (grids.empty() ? "" : ",") + g.name;
    faces += (faces.empty() ? "" : ",") + g.face;
  }
  file.write_attribute("needle_names", needles);
  file.write_attribute("grid_names", grids);
  file.write_attribute("grid_faces", faces);
  file.write_attribute("time_unit", std::string("ms"));
  file.write_attribute("phi_e_unit", std::string("mV"));
  file.write_attribute("position_unit", std::string("cm"));
  if (E == 0) return;  // HDF5's collective write of a zero-size dataset fails: leave them out

  std::vector<double> xyz;
  std::vector<std::int64_t> grid(E, -1), row(E, -1), column(E, -1);
  for (const Point3& x : electrodes.positions()) xyz.insert(xyz.end(), x.begin(), x.end());
  file.write_replicated("/electrodes/position", xyz, {E, 3});
  for (std::size_t g = 0; g < p.grids.size(); ++g) {
    const std::size_t first = electrodes.grid_offset(g);
    const std::int64_t R = p.grids[g].rows, C = p.grids[g].columns;
    std::vector<double> positions;
    for (std::int64_t n = 0; n < R * C; ++n) {
      grid[first + n] = static_cast<std::int64_t>(g);
      row[first + n] = n / C;
      column[first + n] = n % C;
      const Point3& x = electrodes.positions()[first + n];
      positions.insert(positions.end(), x.begin(), x.end());
    }
    file.write_replicated("/grids/" + std::to_string(g) + "/position", positions, {R, C, 3});
  }
  file.write_replicated("/electrodes/grid", grid, {E});
  file.write_replicated("/electrodes/row", row, {E});
  file.write_replicated("/electrodes/column", column, {E});
  file.flush();
}

EmgFile::~EmgFile() {
  try {
    close();
  } catch (...) {
    // Destructors do not throw; close() explicitly to see errors.
  }
}

void EmgFile::record(double time, const std::vector<double>& values) { record_rows({time}, values); }

void EmgFile::record_rows(const std::vector<double>& times, const std::vector<double>& values) {
  MUSCLE_EMG_VERIFY(file_ != nullptr, "EMG sample after close");
  const std::size_t E = electrodes_.size(), T = times.size();
  MUSCLE_EMG_VERIFY(values.size() == T * E, "one EMG sample per electrode and time expected");
  if (T == 0) return;
  Hdf5File& file = *file_;
  file.append_row("/time", times, {});
  samples_ += T;
  if (E == 0) return;
  file.append_row("/phi_e", values, {static_cast<std::int64_t>(E)});
  const ElectrodeParameters& p = electrodes_.parameters();
  for (std::size_t g = 0; g < p.grids.size(); ++g) {
    const std::int64_t R = p.grids[g].rows, C = p.grids[g].columns;
    const std::string group = "/grids/" + std::to_string(g);
    std::vector<double> monopolar, bipolar;
    for (std::size_t t = 0; t < T; ++t) {
      const double* sample = values.data() + t * E + electrodes_.grid_offset(g);
      monopolar.insert(monopolar.end(), sample, sample + R * C);
      for (std::int64_t r = 0; r + 1 < R; ++r)
        for (std::int64_t c = 0; c < C; ++c) bipolar.push_back(sample[(r + 1) * C + c] - sample[r * C + c]);
    }
    file.append_row(group + "/phi_e", monopolar, {R, C});
    if (p.grids[g].bipolar && R >= 2) file.append_row(group + "/bipolar", bipolar, {R - 1, C});
  }
}

void EmgFile::record_per_unit_rows(std::size_t rows, int buckets, const std::vector<double>& values) {
  MUSCLE_EMG_VERIFY(file_ != nullptr, "EMG sample after close");
  const std::size_t E = electrodes_.size();
  MUSCLE_EMG_VERIFY(values.size() == rows * E * static_cast<std::size_t>(buckets),
                    "one per-unit sample per unit, electrode and time expected");
  if (rows == 0 || E == 0) return;
  file_->append_row("/per_unit/phi_e", values, {buckets, static_cast<std::int64_t>(E)});
}

void EmgFile::flush() {
  if (file_) file_->flush();
}

void EmgFile::close() {
  if (!file_) return;
  file_->flush();
  file_.reset();
}

}  // namespace muscle_emg
