#include "muscle_emg/io/emg_file.hpp"

#include "muscle_emg/io/hdf5_file.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

EmgFile::EmgFile(std::string path, const Electrodes& electrodes, MPI_Comm comm)
    : path_(std::move(path)), electrodes_(electrodes), comm_(comm) {}

EmgFile::~EmgFile() {
  try {
    close();
  } catch (...) {
    // Destructors do not throw; close() explicitly to see errors.
  }
}

void EmgFile::record(double time, const std::vector<double>& values) {
  MUSCLE_EMG_VERIFY(values.size() == electrodes_.size(), "one EMG sample per electrode expected");
  times_.push_back(time);
  values_.insert(values_.end(), values.begin(), values.end());
}

void EmgFile::close() {
  if (closed_) return;
  closed_ = true;
  const auto T = static_cast<std::int64_t>(times_.size());
  const auto E = static_cast<std::int64_t>(electrodes_.size());
  const ElectrodeParameters& p = electrodes_.parameters();
  Hdf5File file(path_, Hdf5File::Mode::create, comm_);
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
  // Empty datasets (no electrodes, or no samples) are left out: HDF5's collective write of a
  // zero-size contiguous dataset fails.
  auto put = [&file](const std::string& path, const auto& data, const std::vector<std::int64_t>& shape) {
    if (!data.empty()) file.write_replicated(path, data, shape);
  };
  put("/time", times_, {T});
  put("/phi_e", values_, {T, E});

  std::vector<double> xyz;
  std::vector<std::int64_t> grid(E, -1), row(E, -1), column(E, -1);
  for (const Point3& x : electrodes_.positions()) xyz.insert(xyz.end(), x.begin(), x.end());
  put("/electrodes/position", xyz, {E, 3});
  for (std::size_t g = 0; g < p.grids.size(); ++g) {
    const auto& spec = p.grids[g];
    const std::size_t first = electrodes_.grid_offset(g);
    const std::int64_t R = spec.rows, C = spec.columns;
    std::vector<double> signals, bipolar, positions;
    for (std::int64_t t = 0; t < T; ++t) {
      const double* sample = values_.data() + t * E + first;
      signals.insert(signals.end(), sample, sample + R * C);
      for (std::int64_t r = 0; r + 1 < R; ++r)
        for (std::int64_t c = 0; c < C; ++c) bipolar.push_back(sample[(r + 1) * C + c] - sample[r * C + c]);
    }
    for (std::int64_t n = 0; n < R * C; ++n) {
      grid[first + n] = static_cast<std::int64_t>(g);
      row[first + n] = n / C;
      column[first + n] = n % C;
      const Point3& x = electrodes_.positions()[first + n];
      positions.insert(positions.end(), x.begin(), x.end());
    }
    const std::string group = "/grids/" + std::to_string(g);
    put(group + "/phi_e", signals, {T, R, C});
    put(group + "/position", positions, {R, C, 3});
    if (spec.bipolar && R > 1) put(group + "/bipolar", bipolar, {T, R - 1, C});
  }
  put("/electrodes/grid", grid, {E});
  put("/electrodes/row", row, {E});
  put("/electrodes/column", column, {E});
  file.flush();
}

}  // namespace muscle_emg
