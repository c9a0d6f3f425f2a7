#include "muscle_emg/app/simulation.hpp"

#include <petscsys.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "muscle_emg/app/scenario_keys.hpp"
#include "muscle_emg/io/grid_series.hpp"
#include "muscle_emg/io/motor_unit_record.hpp"
#include "muscle_emg/io/run_report.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/util/phase_timer.hpp"

namespace muscle_emg {

// Memory per fiber node and per 3D node used by --dry-run's estimate [bytes]: 4 states,
// the 1D system and its work vectors, output buffers; the 3D matrix (27 entries per row),
// the preconditioner's hierarchy and the Krylov basis.
constexpr double fiber_node_bytes = 160.0;
constexpr double volume_node_bytes = 2500.0;

void RunParameters::declare(ParameterRegistry& r) {
  r.real("simulation.end_time", Dimension::time, 1.0, Range::positive(), "Simulated time span.");
  r.real("output.interval", Dimension::time, 0.1, Range::positive(),
         "Time between output steps of fibers.h5 and volume.h5.");
  r.string("output.directory", std::string("output"), "Output directory (the command line's --output wins).");
  r.boolean("output.fibers", true, "Write fibers.h5/.xdmf (node fields on every fiber).");
  r.boolean("output.volume", true, "Write volume.h5/.xdmf (node fields on the 3D mesh).");
}

RunParameters RunParameters::from(const ScenarioView& s) {
  RunParameters p;
  p.end_time = s.real("simulation.end_time");
  p.output_interval = s.real("output.interval");
  p.directory = s.string("output.directory");
  p.write_fibers = s.boolean("output.fibers");
  p.write_volume = s.boolean("output.volume");
  if (p.directory.empty()) s.fail("output.directory", "empty directory name", "a path");
  return p;
}

namespace {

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

Simulation::Simulation(const CommandLine& command_line, MPI_Comm comm)
    : comm_(comm),
      command_line_(command_line),
      scenario_(Scenario::from_file(command_line.scenario_file, command_line.overrides, scenario_registry())),
      mesh_parameters_(MeshParameters::from(scenario_)),
      run_parameters_(RunParameters::from(scenario_)),
      motor_parameters_(MotorUnitParameters::from(scenario_)) {
  MPI_Comm_size(comm, &ranks_);
  if (!command_line.output_dir.empty()) run_parameters_.directory = command_line.output_dir;
  int planned_ranks = ranks_;
  int per_node = mesh_parameters_.ranks_per_node;
  if (command_line.dry_run_ranks > 0) {
    planned_ranks = command_line.dry_run_ranks;
    if (per_node == 0) per_node = planned_ranks;
  } else if (per_node == 0) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm node;
    MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &per_node);
    MPI_Comm_free(&node);
    MPI_Allreduce(MPI_IN_PLACE, &per_node, 1, MPI_INT, MPI_MIN, comm);
  }
  try {
    decomposition_ = MuscleMesh::plan(mesh_parameters_, planned_ranks, per_node);
  } catch (const RuntimeError& e) {
    throw InputError(std::string(command_line.scenario_file) + ": parallel: " + e.what());
  }
}

Simulation::~Simulation() = default;

void Simulation::report_dry_run(std::ostream& out) const {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank != 0) return;
  const MeshSizes m = MeshSizes::of(mesh_parameters_);
  const RankLoad load = rank_load(mesh_parameters_, decomposition_);
  const int ranks = decomposition_.ranks();
  const double fiber_dofs = 4.0 * static_cast<double>(m.fiber_grid_nodes());
  out << fmt::format("scenario     {} (valid)\n", scenario_.file());
  out << fmt::format("ranks        {}\n", ranks);
  out << fmt::format("decomposition {} (x * y * z, z along the fibers)\n", decomposition_.text());
  out << fmt::format("fibers       {} x {} = {} fibers of {} nodes\n", m.fibers_x, m.fibers_y,
                     m.fibers_x * m.fibers_y, m.fiber_nodes);
  out << fmt::format("3D mesh      {} x {} x {} nodes ({} tissue element layers per side)\n", m.volume_x,
                     m.volume_y, m.volume_z, m.layer_elements);
  out << fmt::format("DOFs         0D: {:.0f} (4 states per fiber node), 1D: {}, 3D: {}\n", fiber_dofs,
                     m.fiber_grid_nodes(), m.volume_nodes());
  out << fmt::format("per rank     fiber nodes {}..{}, 3D nodes {}..{}\n", load.fiber_min, load.fiber_max,
                     load.volume_min, load.volume_max);
  const double peak = fiber_node_bytes * static_cast<double>(load.fiber_max) +
                      volume_node_bytes * static_cast<double>(load.volume_max);
  out << fmt::format("memory       about {} per rank at most (estimate: {:.0f} B per fiber node, {:.0f} B per 3D node)\n",
                     bytes_text(peak), fiber_node_bytes, volume_node_bytes);
}

void Simulation::run() {
  PhaseTimer timer;
  RunLog log(comm_);
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  const std::string dir = run_parameters_.directory;

  std::unique_ptr<MuscleMesh> mesh;
  {
    auto scope = timer.scope("init");
    if (rank == 0) std::filesystem::create_directories(dir);
    MPI_Barrier(comm_);
    log.open(dir + "/run.log");
    log.info(fmt::format("muscle-emg {}: {} on {} ranks", MUSCLE_EMG_VERSION, scenario_.file(), ranks_));
    mesh = std::make_unique<MuscleMesh>(mesh_parameters_, comm_);
    log.info("decomposition " + mesh->decomposition().text());
  }
  std::unique_ptr<MotorUnits> motor_units;
  if (motor_parameters_.enabled) {
    {
      auto scope = timer.scope("init");
      motor_units = std::make_unique<MotorUnits>(motor_parameters_, FiberColumns::of(*mesh),
                                                 run_parameters_.end_time, comm_);
    }
    auto scope = timer.scope("output");
    write_motor_units_h5(dir + "/motor_units.h5", *motor_units, mesh->geometry(), comm_);
    write_firings_csv(dir + "/firings.csv", motor_units->firing_times(), comm_);
    log.info(fmt::format("motor units: {} MUs, ground truth in motor_units.h5 and firings.csv", motor_units->pool().count()));
  }

  // Until the physics lands, an analytic pattern exercises the writers: a pulse leaving the
  // fibers' middle towards both ends at 4 m/s, Vm = -75 + 100 exp(-((|z - L/2| - v t)/w)^2).
  const double L = mesh_parameters_.geometry.length;
  auto pattern = [L](double z, double t) {
    const double v = 0.4, w = 0.05 * L;  // [cm/ms], [cm]
    const double d = (std::abs(z - 0.5 * L) - v * t) / w;
    return -75.0 + 100.0 * std::exp(-d * d);
  };
  auto fill = [&](DM dm, Vec target, double t) {
    Vec coordinates = nullptr;
    MUSCLE_EMG_PETSC(DMGetCoordinates(dm, &coordinates));
    VecReadView c(coordinates);
    VecWriteView v(target);
    for (PetscInt n = 0; n < v.size(); ++n) v[n] = pattern(c[3 * n + 2], t);
  };

  std::unique_ptr<GridSeries> fibers_out, volume_out;
  PetscVec fiber_vm, volume_vm;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh->fiber_dm(), fiber_vm.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh->volume_dm(), volume_vm.out()));
  {
    auto scope = timer.scope("output");
    if (run_parameters_.write_fibers) {
      fibers_out = std::make_unique<GridSeries>(dir, "fibers", mesh->fiber_dm(), GridSeries::Topology::fibers, mesh->comm());
    }
    if (run_parameters_.write_volume) {
      volume_out = std::make_unique<GridSeries>(dir, "volume", mesh->volume_dm(), GridSeries::Topology::hexahedra, mesh->comm());
      std::vector<double> tissue;
      const GridBox& e = volume_out->element_box();
      for (PetscInt k = 0; k < e.nz; ++k)
        for (PetscInt j = e.ys; j < e.ys + e.ny; ++j)
          for (PetscInt i = e.xs; i < e.xs + e.nx; ++i) tissue.push_back(mesh->element_tissue(i, j));
      volume_out->write_cell_field("tissue", tissue, 1);
    }
  }

  const auto steps = static_cast<long>(std::llround(run_parameters_.end_time / run_parameters_.output_interval));
  for (long s = 0; s <= steps; ++s) {
    const double t = std::min(run_parameters_.end_time, s * run_parameters_.output_interval);
    auto scope = timer.scope("output");
    fill(mesh->fiber_dm(), fiber_vm, t);
    fill(mesh->volume_dm(), volume_vm, t);
    if (fibers_out) fibers_out->write_step(t, {{"Vm", fiber_vm, 1}});
    if (volume_out) volume_out->write_step(t, {{"Vm", volume_vm, 1}});
  }
  {
    auto scope = timer.scope("output");
    fibers_out.reset();
    volume_out.reset();
  }

  const MeshSizes& m = mesh->sizes();
  nlohmann::json summary;
  summary["version"] = MUSCLE_EMG_VERSION;
  summary["scenario_file"] = scenario_.file();
  summary["scenario"] = scenario_.resolved();
  summary["ranks"] = ranks_;
  summary["decomposition"] = {{"px", mesh->decomposition().px}, {"py", mesh->decomposition().py},
                              {"pz", mesh->decomposition().pz}};
  summary["dofs"] = {{"fiber_nodes", m.fiber_grid_nodes()}, {"0D", 4 * m.fiber_grid_nodes()},
                     {"1D", m.fiber_grid_nodes()}, {"3D", m.volume_nodes()}};
  summary["phase_seconds"] = phase_summary(timer, comm_);
  summary["peak_memory_bytes"] = reduce_stats(peak_memory_bytes(), comm_);
  write_json(dir + "/summary.json", summary, comm_);
  for (const auto& [phase, stats] : summary["phase_seconds"].items()) {
    log.info(fmt::format("time {:8s} {:9.3f} s (max over ranks)", phase, stats["max"].get<double>()));
  }
  log.info(fmt::format("output in {}: fibers.xdmf, volume.xdmf (ParaView: File > Open, pick the Xdmf3 reader)", dir));
}

}  // namespace muscle_emg
