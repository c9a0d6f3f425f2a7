#include "muscle_emg/app/job_estimate.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <ostream>

namespace muscle_emg {

namespace {

// Memory per fiber node and per 3D node used by --dry-run's estimate [bytes]: 4 states,
// the 1D system and its work vectors, output buffers; the 3D matrix (27 entries per row),
// the preconditioner's hierarchy and the Krylov basis.
constexpr double fiber_node_bytes = 160.0;
constexpr double volume_node_bytes = 2500.0;
// What a rank holds before any of that: the libraries (MPI, PETSc, HDF5) and their buffers,
// measured as the peak of a 4 x 4 fiber run (51 MiB).
constexpr double process_baseline_bytes = 51.0 * 1024 * 1024;

// Max and min over ranks of the owned node counts of the fiber grid and the 3D mesh.
struct RankLoad {
  PetscInt fiber_min, fiber_max, volume_min, volume_max;
};

RankLoad rank_load(const MeshParameters& p, const Decomposition& d) {
  auto axis = [&](int parts, int axis_index) {
    PetscInt fmin = -1, fmax = 0, vmin = -1, vmax = 0;
    for (int r = 0; r < parts; ++r) {
      const int ix = axis_index == 0 ? r : 0, iy = axis_index == 1 ? r : 0, iz = axis_index == 2 ? r : 0;
      const auto b = MuscleMesh::boxes(p, d, ix, iy, iz);
      const PetscInt f = axis_index == 0 ? b[0].nx : axis_index == 1 ? b[0].ny : b[0].nz;
      const PetscInt v = axis_index == 0 ? b[1].nx : axis_index == 1 ? b[1].ny : b[1].nz;
      fmin = fmin < 0 ? f : std::min(fmin, f);
      vmin = vmin < 0 ? v : std::min(vmin, v);
      fmax = std::max(fmax, f);
      vmax = std::max(vmax, v);
    }
    return std::array<PetscInt, 4>{fmin, fmax, vmin, vmax};
  };
  const auto x = axis(d.px, 0), y = axis(d.py, 1), z = axis(d.pz, 2);
  return {x[0] * y[0] * z[0], x[1] * y[1] * z[1], x[2] * y[2] * z[2], x[3] * y[3] * z[3]};
}

std::string bytes_text(double b) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (b >= 1024.0 && u < 4) {
    b /= 1024.0;
    ++u;
  }
  return fmt::format("{:.1f} {}", b, units[u]);
}

}  // namespace

void report_job_estimate(std::ostream& out, const Scenario& scenario, const MeshParameters& mesh,
                         const Decomposition& decomposition) {
  const MeshSizes m = MeshSizes::of(mesh);
  const RankLoad load = rank_load(mesh, decomposition);
  const int ranks = decomposition.ranks();
  const double fiber_dofs = 4.0 * static_cast<double>(m.fiber_grid_nodes());
  out << fmt::format("scenario     {} (valid)\n", scenario.file());
  out << fmt::format("ranks        {}\n", ranks);
  out << fmt::format("decomposition {} (x * y * z, z along the fibers)\n", decomposition.text());
  out << fmt::format("fibers       {} x {} = {} fibers of {} nodes\n", m.fibers_x, m.fibers_y,
                     m.fibers_x * m.fibers_y, m.fiber_nodes);
  out << fmt::format("3D mesh      {} x {} x {} nodes ({} tissue element layers per side)\n", m.volume_x,
                     m.volume_y, m.volume_z, m.layer_elements);
  out << fmt::format("DOFs         0D: {:.0f} (4 states per fiber node), 1D: {}, 3D: {}\n", fiber_dofs,
                     m.fiber_grid_nodes(), m.volume_nodes());
  out << fmt::format("per rank     fiber nodes {}..{}, 3D nodes {}..{}\n", load.fiber_min, load.fiber_max,
                     load.volume_min, load.volume_max);
  const double peak = process_baseline_bytes + fiber_node_bytes * static_cast<double>(load.fiber_max) +
                      volume_node_bytes * static_cast<double>(load.volume_max);
  out << fmt::format(
      "memory       about {} per rank at most (estimate: {:.0f} MiB of libraries, {:.0f} B per fiber node, "
      "{:.0f} B per 3D node)\n",
      bytes_text(peak), process_baseline_bytes / 1048576.0, fiber_node_bytes, volume_node_bytes);
}

}  // namespace muscle_emg
