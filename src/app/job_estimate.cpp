#include "muscle_emg/app/job_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "muscle_emg/app/simulation.hpp"
#include "muscle_emg/fiber/operator_splitting.hpp"
#include "muscle_emg/io/grid_series.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"

namespace muscle_emg {

namespace {

// Max and min over ranks of the owned node counts of the fiber grid and the 3D mesh, and the
// most fiber nodes along one fiber on one rank (its column).
struct RankLoad {
  std::int64_t fiber_min, fiber_max, volume_min, volume_max;
};

RankLoad rank_load(const MeshParameters& p, const Decomposition& d) {
  auto axis = [&](int parts, int axis_index) {
    std::int64_t fmin = -1, fmax = 0, vmin = -1, vmax = 0;
    for (int r = 0; r < parts; ++r) {
      const int ix = axis_index == 0 ? r : 0, iy = axis_index == 1 ? r : 0, iz = axis_index == 2 ? r : 0;
      const auto b = MuscleMesh::boxes(p, d, ix, iy, iz);
      const std::int64_t f = axis_index == 0 ? b[0].nx : axis_index == 1 ? b[0].ny : b[0].nz;
      const std::int64_t v = axis_index == 0 ? b[1].nx : axis_index == 1 ? b[1].ny : b[1].nz;
      fmin = fmin < 0 ? f : std::min(fmin, f);
      vmin = vmin < 0 ? v : std::min(vmin, v);
      fmax = std::max(fmax, f);
      vmax = std::max(vmax, v);
    }
    return std::array<std::int64_t, 4>{fmin, fmax, vmin, vmax};
  };
  const auto x = axis(d.px, 0), y = axis(d.py, 1), z = axis(d.pz, 2);
  return {x[0] * y[0] * z[0], x[1] * y[1] * z[1], x[2] * y[2] * z[2], x[3] * y[3] * z[3]};
}

std::string bytes_text(double b) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  int u = 0;
  while (b >= 1024.0 && u < 5) {
    b /= 1024.0;
    ++u;
  }
  return fmt::format("{:.1f} {}", b, units[u]);
}

// "every", "every 2nd", "every 3rd", "every 11th", ...
std::string every(int k) {
  if (k == 1) return "every";
  const int last = k % 10, tens = k % 100;
  const char* suffix = (tens >= 11 && tens <= 13) ? "th"
                       : last == 1                ? "st"
                       : last == 2                ? "nd"
                       : last == 3                ? "rd"
                                                  : "th";
  return "every " + std::to_string(k) + suffix;
}

std::string seconds_text(double s) {
  if (s < 120) return fmt::format("{:.1f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

}  // namespace

// ---------------------------------------------------------------- memory

// What each part of a run allocates per owned node, read off its allocations (the file and
// call named) and checked against the measured peak by tests/system/estimate (within 25 %).
MemoryPerNode memory_per_node(const Scenario& scenario, const MeshParameters& /*mesh*/,
                              const Decomposition& d) {
  const RunParameters run = RunParameters::from(scenario);
  const MonodomainParameters diffusion = MonodomainParameters::from(scenario);
  MemoryPerNode m;
  // OperatorSplitting: 4 state Vecs and the stimulus current; Monodomain1D's arrays
  // (values_per_node: 4, Thomas 2 more, 2 more when a fiber spans ranks).
  const bool thomas = diffusion.solver == MonodomainParameters::Solver::thomas;
  m.fiber.push_back({"0D states + stimulus (operator_splitting.cpp)", 8.0 * 5});
  m.fiber.push_back({"1D system (monodomain_1d.cpp)", 8.0 * (4 + (thomas ? 2 + (d.pz > 1 ? 2 : 0) : 0))});
  // The fiber DMDA: coordinates as a global and a ghosted local Vec (3 doubles each), and its
  // local-to-global map and scatter indices (PETSc DMDA, ~2 x 8 B).
  m.fiber.push_back({"fiber DMDA coordinates + maps (muscle_mesh.cpp)", 8.0 * 6 + 16});
  if (run.write_fibers) {
    // GridSeries: the coordinates copied for /mesh/coordinates, the 2-node topology (int64) and
    // one field buffer while a step is written.
    m.fiber.push_back(
        {"fibers.h5 mesh + field buffers (grid_series.cpp)", 24.0 + 16 + 8 * (run.write_gates ? 4 : 1)});
  }
  // The 3D: ExtracellularPotential's two 27-point AIJ matrices (A, B: 27 x (8 B value + 4 B
  // column) per row), its Vecs (phi_e, rhs, the projected Vm, volume weights, ghosted copies:
  // ~10), the Krylov basis GMRES grows as it iterates (~10 vectors at the 8-9 iterations
  // typical), the coordinates (global + local) and the AMG hierarchy (hypre/GAMG, about one
  // more matrix).
  m.volume.push_back({"3D matrices A, B (extracellular_potential.cpp)", 2 * 27 * 12.0});
  m.volume.push_back({"3D vectors + Krylov basis", 8.0 * (10 + 10)});
  m.volume.push_back({"3D DMDA coordinates + maps", 8.0 * 6 + 16});
  m.volume.push_back({"AMG hierarchy (pure_neumann_solver.cpp)", 27 * 12.0});
  // Split over ranks, hypre's ParCSR copies keep off-process column blocks and communication
  // packages beside each matrix: about two more matrices (measured: 1,430 B per 3D node on 1
  // rank, 2,180 B on 2, tests/system/estimate).
  if (d.ranks() > 1) m.volume.push_back({"parallel AMG set-up (hypre ParCSR)", 2 * 27 * 12.0});
  if (run.write_volume) m.volume.push_back({"volume.h5 mesh + field buffers", 24.0 + 64 + 16});
  return m;
}

double MemoryPerNode::fiber_bytes() const {
  double b = 0;
  for (const auto& part : fiber) b += part.bytes;
  return b;
}

double MemoryPerNode::volume_bytes() const {
  double b = 0;
  for (const auto& part : volume) b += part.bytes;
  return b;
}

double estimated_peak_bytes(const Scenario& scenario, const MeshParameters& mesh, const Decomposition& d) {
  const MemoryPerNode m = memory_per_node(scenario, mesh, d);
  const RankLoad load = rank_load(mesh, d);
  return process_baseline_bytes + m.fiber_bytes() * static_cast<double>(load.fiber_max) +
         m.volume_bytes() * static_cast<double>(load.volume_max);
}

// ---------------------------------------------------------------- calibration

std::string calibration_path() {
  if (const char* env = std::getenv("MUSCLE_EMG_CALIBRATION")) return env;
#ifdef MUSCLE_EMG_CALIBRATION_FILE
  return MUSCLE_EMG_CALIBRATION_FILE;
#else
  return "bench/scaling/calibration.json";
#endif
}

// ---------------------------------------------------------------- report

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
  const MemoryPerNode per_node = memory_per_node(scenario, mesh, decomposition);
  const double peak = estimated_peak_bytes(scenario, mesh, decomposition);
  out << fmt::format(
      "memory       about {} per rank at most, {} in all ({:.0f} MiB of libraries, {:.0f} B per fiber node, "
      "{:.0f} B per 3D node as the solvers allocate)\n",
      bytes_text(peak), bytes_text(peak * ranks), process_baseline_bytes / 1048576.0, per_node.fiber_bytes(),
      per_node.volume_bytes());

  // Steps and output, as Simulation::run counts them.
  const RunParameters run = RunParameters::from(scenario);
  const SplittingParameters splitting = SplittingParameters::from(scenario);
  const VolumeParameters volume = VolumeParameters::from(scenario);
  const double steps = std::ceil(run.end_time / splitting.dt_splitting - 1e-9);
  const double solves = std::floor(run.end_time / volume.dt + 1e-9) + 1;
  const double outputs = std::ceil(run.end_time / run.output_interval - 1e-9) + 1;
  out << fmt::format(
      "steps        {:.0f} splitting steps of {:g} us, {:.0f} 3D solves, {:.0f} output steps\n", steps,
      1e3 * splitting.dt_splitting, solves, outputs);
  // fibers.h5 holds the nodes its strides keep (GridSeries: (N - 1) / k + 1 per axis).
  const FiberOutputStride stride = FiberOutputStride::from(scenario, mesh);
  const double fiber_nodes = static_cast<double>(FiberOutputStride::kept(m.fibers_x, stride.fibers)) *
                             static_cast<double>(FiberOutputStride::kept(m.fibers_y, stride.fibers)) *
                             static_cast<double>(FiberOutputStride::kept(m.fiber_nodes, stride.nodes));
  const double volume_nodes = static_cast<double>(m.volume_nodes());
  const double fiber_step = run.write_fibers ? 8.0 * fiber_nodes * (run.write_gates ? 4 : 1) : 0.0;
  const double volume_step = run.write_volume ? 2 * 8.0 * volume_nodes : 0.0;
  const double mesh_bytes =
      (run.write_fibers ? 40.0 * fiber_nodes : 0.0) + (run.write_volume ? 88.0 * volume_nodes : 0.0);
  const double volume_steps = std::min(outputs, solves);
  const double total = mesh_bytes + outputs * fiber_step + volume_steps * volume_step;
  out << fmt::format(
      "output       {} per fiber output step, {} per 3D output step, {} in total (meshes {})\n",
      bytes_text(fiber_step), bytes_text(volume_step), bytes_text(total), bytes_text(mesh_bytes));
  // emg.h5: one value per electrode and sample; with electrodes.per_unit, (units + 1) times that
  // more, and the dense per-unit weights (8 B per electrode and fiber node) in memory.
  const ElectrodeParameters electrodes = ElectrodeParameters::from(scenario);
  if (electrodes.size() > 0) {
    const double E = static_cast<double>(electrodes.size());
    const double samples = std::floor(run.end_time / electrodes.interval + 1e-9) + 1;
    std::string text = fmt::format("emg.h5       {:.0f} electrodes x {:.0f} samples: {}", E, samples,
                                   bytes_text(8.0 * (E + 1) * samples));
    if (electrodes.per_unit) {
      const double buckets = static_cast<double>(scenario.integer("motor_units.count")) + 1;
      text += fmt::format(
          "; per unit ({:.0f} units + fibers without one): {} more in /per_unit/phi_e, {} of weights per "
          "rank",
          buckets - 1, bytes_text(8.0 * buckets * E * samples),
          bytes_text(8.0 * E * static_cast<double>(load.fiber_max)));
    }
    out << text << "\n";
  }
  if (run.write_fibers) {
    const double share = fiber_nodes / static_cast<double>(m.fiber_grid_nodes());
    if (stride.fibers > 1 || stride.nodes > 1) {
      out << fmt::format(
          "fibers.h5    {} fiber in x and y, {} node along: {:.0f} of {} fiber nodes ({:.3g} %)\n",
          every(stride.fibers), every(stride.nodes), fiber_nodes, m.fiber_grid_nodes(), 100.0 * share);
    } else if (fiber_step > 1024.0 * 1024 * 1024) {
      out << "fibers.h5    every fiber node; output.fiber_stride and output.node_stride keep every k-th "
             "fiber "
             "and node\n";
    }
  }

  // Run time from the per-node costs measured by bench/scaling on some machine.
  std::ifstream in(calibration_path());
  nlohmann::json c;
  bool calibrated = false;
  if (in) {
    try {
      in >> c;
      calibrated = c.contains("seconds_per_fiber_node_step") && c.contains("seconds_per_volume_node_solve");
    } catch (const nlohmann::json::exception&) {
      calibrated = false;
    }
  }
  if (!calibrated) {
    out << fmt::format("run time     no calibration ({}; bench/scaling/run writes it)\n", calibration_path());
    return;
  }
  const double per_fiber_node = c["seconds_per_fiber_node_step"].get<double>();
  const double per_volume_node = c["seconds_per_volume_node_solve"].get<double>();
  const double compute = steps * per_fiber_node * static_cast<double>(load.fiber_max) +
                         solves * per_volume_node * static_cast<double>(load.volume_max);
  out << fmt::format(
      "run time     about {} for {:g} ms ({} per simulated ms) of computation per rank, from the per-node "
      "costs "
      "measured on {} ({}); communication, 3D iteration growth and output not included "
      "(docs/performance.md)\n",
      seconds_text(compute), run.end_time, seconds_text(compute / run.end_time), c.value("machine", "?"),
      c.value("date", "?"));
}

}  // namespace muscle_emg
