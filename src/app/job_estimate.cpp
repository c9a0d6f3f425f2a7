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
#include "muscle_emg/cell/cell_model_keys.hpp"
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
  if (!std::isfinite(s)) return "unbounded";
  if (s < 120) return fmt::format("{:.2g} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

// ---------------------------------------------------------------- run-time model
//
// Seconds per simulated ms on the most loaded rank, low / central / high, term by term
// (docs/performance.md, "Model"): each constant is measured here (bench/, tests/mpi/comm),
// counted, or assumed, as its comment says.
struct TimeRange {
  double low = 0, central = 0, high = 0;
  TimeRange& operator+=(const TimeRange& o) {
    low += o.low;
    central += o.central;
    high += o.high;
    return *this;
  }
};
TimeRange scaled(double x, TimeRange r) { return {x * r.low, x * r.central, x * r.high}; }

// Fiber columns (px py of them, pz consecutive ranks each under block placement) whose ranks
// span two nodes of `per_node` ranks.
int columns_spanning_nodes(const Decomposition& d, int per_node) {
  int split = 0;
  for (int column = 0; column < d.px * d.py; ++column)
    split += (column * d.pz) / per_node != (column * d.pz + d.pz - 1) / per_node ? 1 : 0;
  return split;
}

struct RunTimeModel {
  TimeRange fibers, fiber_messages, volume, init, output;  // [s per ms] except init, output [s]
  bool columns_on_one_node = true;  // every fiber column's ranks on one node (block placement)
  TimeRange per_ms() const {
    TimeRange r = fibers;
    r += fiber_messages;
    r += volume;
    return r;
  }
};

RunTimeModel run_time_model(const MeshParameters& mesh, const Decomposition& d, const RankLoad& load,
                            const SplittingParameters& splitting, const VolumeParameters& volume,
                            double seconds_per_fiber_node_step, double seconds_per_volume_node_solve,
                            double output_bytes) {
  RunTimeModel m;
  const double steps_per_ms = 1.0 / splitting.dt_splitting;
  const double diffusion_steps = std::round(splitting.dt_splitting / splitting.dt_1d);  // 3 at the paper's
  // 0D + 1D per node-step: measured 26.8-33.4 ns around the calibration's 29.5 (bench/scaling);
  // high: 24 ranks sharing a node's memory bandwidth, assumed 1.6x.
  m.fibers = scaled(steps_per_ms * static_cast<double>(load.fiber_max) * seconds_per_fiber_node_step,
                    {0.9, 1.0, 1.6});
  // Block placement puts ranks r..r+pz-1 of a column on one node when ranks_per_node is a
  // multiple of pz; otherwise some columns span two nodes.
  const int per_node = mesh.ranks_per_node > 0 ? mesh.ranks_per_node : d.ranks();
  m.columns_on_one_node = d.pz == 1 || columns_spanning_nodes(d, per_node) == 0;
  if (d.pz > 1) {
    // Per diffusion step: one Allgather among pz ranks (counted: 4 x 8 B per fiber out, pz times
    // that in; tests/mpi/comm), latency alpha log2 pz + bytes in / bandwidth (alpha 0.5/1/3 us
    // within a node, 2/5/10 us across nodes; 8/4/2 GB/s per rank: assumed), and the O(pz) reduced
    // solve, 2.6/3.5/5 ns per interface and fiber (measured 2.6-3.7, bench_fiber reduced).
    const double fibers = static_cast<double>(load.fiber_max) /
                          std::max(1.0, std::ceil(static_cast<double>(mesh.fiber_elements + 1) / d.pz));
    const double bytes_in = 32.0 * fibers * d.pz, hops = std::ceil(std::log2(static_cast<double>(d.pz)));
    const TimeRange alpha =
        m.columns_on_one_node ? TimeRange{0.5e-6, 1e-6, 3e-6} : TimeRange{2e-6, 5e-6, 10e-6};
    const TimeRange bandwidth{8e9, 4e9, 2e9}, reduced{2.6e-9, 3.5e-9, 5e-9};
    auto per_step = [&](double a, double b, double c) {
      return a * hops + bytes_in / b + c * (d.pz - 1) * fibers;
    };
    m.fiber_messages =
        scaled(steps_per_ms * diffusion_steps, {per_step(alpha.low, bandwidth.low, reduced.low),
                                                per_step(alpha.central, bandwidth.central, reduced.central),
                                                per_step(alpha.high, bandwidth.high, reduced.high)});
  }
  if (volume.dt > 0) {
    // The calibration's seconds per 3D node and solve hold its 105 GMRES iterations (row 1);
    // rows with near-cubic elements need 18-34 (issue 15's counts): low/central/high 18/34/105.
    // Per iteration 11 reductions (counted, tests/mpi/comm) of alpha_net log2 P, alpha_net
    // 1/2/5 us (assumed; Aries latency ~1.3 us).
    const double solves_per_ms = 1.0 / volume.dt, ranks = d.ranks();
    const double per_iteration = seconds_per_volume_node_solve / 105.0 * static_cast<double>(load.volume_max);
    const double levels = ranks > 1 ? std::ceil(std::log2(ranks)) : 0.0;
    // Point-to-point: 187 messages per iteration on the busiest of 24 ranks (counted), ~640 on an
    // interior rank at 27,744 (issue 15's count): 187/400/640 of 0.3/0.5/1 us each (assumed).
    auto solve = [&](double its, double alpha, double messages, double per_message) {
      return its * (per_iteration + 11.0 * alpha * levels + (ranks > 1 ? messages * per_message : 0.0));
    };
    const TimeRange one{solve(18, 1e-6, 187, 0.3e-6), solve(34, 2e-6, 400, 0.5e-6),
                        solve(105, 5e-6, 640, 1e-6)};
    m.volume = scaled(solves_per_ms, one);
    // Init: the AMG set-up, 2/5/10 solves' worth (assumed), once.
    m.init = {2 * one.low, 5 * one.central, 10 * one.high};
  }
  // Output: the job's bytes at 5/1/0.2 GB/s of file-system bandwidth (assumed).
  m.output = {output_bytes / 5e9, output_bytes / 1e9, output_bytes / 0.2e9};
  return m;
}

void report_placement(std::ostream& out, const MeshParameters& mesh, const Decomposition& d) {
  const int per_node = mesh.ranks_per_node > 0 ? mesh.ranks_per_node : d.ranks();
  const int nodes = (d.ranks() + per_node - 1) / per_node;
  out << fmt::format(
      "nodes        {} of {} ranks ({})\n", nodes, per_node,
      mesh.ranks_per_node > 0 ? "parallel.ranks_per_node" : "parallel.ranks_per_node not given: one node");
  if (d.pz == 1) {
    out << "placement    every fiber on one rank: no fiber spans ranks\n";
    return;
  }
  const int split = columns_spanning_nodes(d, per_node);
  if (split == 0) {
    out << fmt::format(
        "placement    each fiber's {} ranks share a node under block placement (consecutive ranks on a node, "
        "SLURM's default); round-robin (cyclic) placement would put them on {} nodes (the paper's Fig. 3b: "
        "25x "
        "slower 1D)\n",
        d.pz, std::min(d.pz, nodes));
  } else {
    out << fmt::format(
        "placement    warning: {} of {} fiber columns span two nodes: {} ranks per node is not a multiple of "
        "pz = {}; their 1D Allgather crosses the network at every step (choose ranks per node as a multiple "
        "of "
        "{})\n",
        split, d.px * d.py, per_node, d.pz, d.pz);
  }
}

}  // namespace

// ---------------------------------------------------------------- memory

// What each part of a run allocates per owned node, read off its allocations (the file and
// call named) and checked against the measured peak by tests/system/estimate (within 25 %).
MemoryPerNode memory_per_node(const Scenario& scenario, const MeshParameters& /*mesh*/,
                              const Decomposition& d) {
  const CellModel cell = make_cell_model(scenario);
  const RunParameters run = RunParameters::from(scenario, cell);
  const MonodomainParameters diffusion = MonodomainParameters::from(scenario);
  const auto states = static_cast<double>(cell.state_count());
  const auto written = static_cast<double>(run.output_states.size());
  MemoryPerNode m;
  // OperatorSplitting: the model's state Vecs and the stimulus current; Monodomain1D's arrays
  // (values_per_node: 4, Thomas 2 more, 2 more when a fiber spans ranks).
  const bool thomas = diffusion.solver == MonodomainParameters::Solver::thomas;
  m.fiber.push_back({"0D states + stimulus (operator_splitting.cpp)", 8.0 * (states + 1)});
  m.fiber.push_back({"1D system (monodomain_1d.cpp)", 8.0 * (4 + (thomas ? 2 + (d.pz > 1 ? 2 : 0) : 0))});
  // The fiber DMDA: coordinates as a global and a ghosted local Vec (3 doubles each), and its
  // local-to-global map and scatter indices (PETSc DMDA, ~2 x 8 B).
  m.fiber.push_back({"fiber DMDA coordinates + maps (muscle_mesh.cpp)", 8.0 * 6 + 16});
  if (run.write_fibers) {
    // GridSeries: the coordinates copied for /mesh/coordinates, the 2-node topology (int64) and
    // one field buffer while a step is written.
    m.fiber.push_back({"fibers.h5 mesh + field buffers (grid_series.cpp)", 24.0 + 16 + 8 * written});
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
  // What the peaks measured on 1 rank held beyond the parts above (tests/system/estimate: 24 MiB
  // for 1.4 M fiber nodes, 34 MiB for 286 k 3D nodes; allocator slack and PETSc's work arrays),
  // so that the estimate covers the peak rather than falling 6-7 % short of it.
  m.fiber.push_back({"allocator slack and work arrays (measured)", 18.0});
  m.volume.push_back({"allocator slack and work arrays (measured)", 125.0});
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

// HDF5 keeps about 10 kB per output step's group and datasets for as long as the file is open
// (measured with the demo: +5.6 MiB over 600 fibers.h5 steps, the same at 1/10 of the nodes per
// step, none without fibers.h5; not the open objects, which stay at 3-4, nor the metadata cache's
// size, which changed nothing when fixed at 1 MiB): the peak grows with the number of steps.
double output_steps_bytes(const Scenario& scenario) {
  const RunParameters run = RunParameters::from(scenario, make_cell_model(scenario));
  const VolumeParameters volume = VolumeParameters::from(scenario);
  const double outputs = std::ceil(run.end_time / run.output_interval - 1e-9) + 1;
  const double solves = volume.dt > 0 ? std::floor(run.end_time / volume.dt + 1e-9) + 1 : 0.0;
  return output_step_bytes *
         ((run.write_fibers ? outputs : 0.0) + (run.write_volume ? std::min(outputs, solves) : 0.0));
}

double estimated_peak_bytes(const Scenario& scenario, const MeshParameters& mesh, const Decomposition& d) {
  const MemoryPerNode m = memory_per_node(scenario, mesh, d);
  const RankLoad load = rank_load(mesh, d);
  return process_baseline_bytes + unitemized_bytes + m.fiber_bytes() * static_cast<double>(load.fiber_max) +
         m.volume_bytes() * static_cast<double>(load.volume_max) + output_steps_bytes(scenario);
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
  const CellModel cell = make_cell_model(scenario);
  const double fiber_dofs = cell.state_count() * static_cast<double>(m.fiber_grid_nodes());
  out << fmt::format("scenario     {} (valid)\n", scenario.file());
  out << fmt::format("ranks        {}\n", ranks);
  out << fmt::format("decomposition {} (x * y * z, z along the fibers)\n", decomposition.text());
  out << fmt::format("fibers       {} x {} = {} fibers of {} nodes\n", m.fibers_x, m.fibers_y,
                     m.fibers_x * m.fibers_y, m.fiber_nodes);
  out << fmt::format("3D mesh      {} x {} x {} nodes ({} tissue element layers per side)\n", m.volume_x,
                     m.volume_y, m.volume_z, m.layer_elements);
  out << fmt::format("DOFs         0D: {:.0f} ({} states per fiber node, cell model {}), 1D: {}, 3D: {}\n",
                     fiber_dofs, cell.state_count(), cell.name(), m.fiber_grid_nodes(), m.volume_nodes());
  out << fmt::format("per rank     fiber nodes {}..{}, 3D nodes {}..{}\n", load.fiber_min, load.fiber_max,
                     load.volume_min, load.volume_max);
  report_placement(out, mesh, decomposition);
  const MemoryPerNode per_node = memory_per_node(scenario, mesh, decomposition);
  const double peak = estimated_peak_bytes(scenario, mesh, decomposition);
  out << fmt::format(
      "memory       about {} per rank at most, {} in all ({:.0f} MiB of libraries and not itemized, {:.0f} B "
      "per "
      "fiber node, {:.0f} B per 3D node as the solvers allocate, {} for the output files' steps)\n",
      bytes_text(peak), bytes_text(peak * ranks), (process_baseline_bytes + unitemized_bytes) / 1048576.0,
      per_node.fiber_bytes(), per_node.volume_bytes(), bytes_text(output_steps_bytes(scenario)));

  // Steps and output, as Simulation::run counts them.
  const RunParameters run = RunParameters::from(scenario, cell);
  const SplittingParameters splitting = SplittingParameters::from(scenario);
  const VolumeParameters volume = VolumeParameters::from(scenario);
  const double steps = std::ceil(run.end_time / splitting.dt_splitting - 1e-9);
  const double solves = volume.dt > 0 ? std::floor(run.end_time / volume.dt + 1e-9) + 1 : 0.0;  // dt 0: none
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
  const auto written = static_cast<double>(run.output_states.size());
  const double fiber_step = run.write_fibers ? 8.0 * fiber_nodes * written : 0.0;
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
    std::string names;
    for (const int s : run.output_states) names += (names.empty() ? "" : ", ") + cell.field_name(s);
    // What every state would cost, when only some are written (output.states).
    const double all = 8.0 * fiber_nodes * cell.state_count();
    out << fmt::format(
        "fibers.h5    {} of the {} states ({}){}\n", run.output_states.size(), cell.state_count(),
        run.output_states.size() > 6 ? fmt::format("{} ...", cell.field_name(run.output_states[0])) : names,
        run.output_states.size() < static_cast<std::size_t>(cell.state_count())
            ? fmt::format("; all {} would be {} per output step (output.states: [all])", cell.state_count(),
                          bytes_text(all))
            : "");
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
  const RunTimeModel model =
      run_time_model(mesh, decomposition, load, splitting, volume, per_fiber_node, per_volume_node, total);
  const TimeRange per_ms = model.per_ms();
  const double ms = run.end_time;
  out << fmt::format(
      "run time     about {} ({} to {}) for {:g} ms: {} per simulated ms ({} to {}; fibers {}, 1D messages "
      "and "
      "reduced solve {}, 3D {}), init about {} ({} to {}), output about {} ({} to {}); from the per-node "
      "costs "
      "measured on {} ({}) and the model of docs/performance.md\n",
      seconds_text(ms * per_ms.central + model.init.central + model.output.central),
      seconds_text(ms * per_ms.low + model.init.low + model.output.low),
      seconds_text(ms * per_ms.high + model.init.high + model.output.high), ms, seconds_text(per_ms.central),
      seconds_text(per_ms.low), seconds_text(per_ms.high), seconds_text(model.fibers.central),
      seconds_text(model.fiber_messages.central), seconds_text(model.volume.central),
      seconds_text(model.init.central), seconds_text(model.init.low), seconds_text(model.init.high),
      seconds_text(model.output.central), seconds_text(model.output.low), seconds_text(model.output.high),
      c.value("machine", "?"), c.value("date", "?"));
}

}  // namespace muscle_emg
