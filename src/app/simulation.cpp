#include "muscle_emg/app/simulation.hpp"

#include <petscsys.h>

#include <fmt/format.h>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "muscle_emg/app/emg_phase.hpp"
#include "muscle_emg/app/job_estimate.hpp"
#include "muscle_emg/app/scenario_keys.hpp"
#include "muscle_emg/io/emg_file.hpp"
#include "muscle_emg/io/grid_series.hpp"
#include "muscle_emg/io/motor_unit_record.hpp"
#include "muscle_emg/io/run_report.hpp"
#include "muscle_emg/motor/motor_unit_stimulation.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/util/phase_timer.hpp"
#include "muscle_emg/volume/fiber_to_volume.hpp"
#include "muscle_emg/volume/potential_flow.hpp"

namespace muscle_emg {

void RunParameters::declare(ParameterRegistry& r) {
  r.real("simulation.end_time", Dimension::time, 1.0, Range::positive(), "Simulated time span.");
  r.real("output.interval", Dimension::time, 0.1, Range::positive(),
         "Time between output steps of fibers.h5 and volume.h5.");
  r.string("output.directory", std::string("output"), "Output directory (the command line's --output wins).");
  r.boolean("output.fibers", true, "Write fibers.h5/.xdmf (node fields on every fiber).");
  r.boolean("output.volume", true, "Write volume.h5/.xdmf (node fields on the 3D mesh).");
  r.boolean("output.gates", false, "Write the gating states m, h, n into fibers.h5 beside Vm.");
}

RunParameters RunParameters::from(const ScenarioView& s) {
  RunParameters p;
  p.end_time = s.real("simulation.end_time");
  p.output_interval = s.real("output.interval");
  p.directory = s.string("output.directory");
  p.write_fibers = s.boolean("output.fibers");
  p.write_volume = s.boolean("output.volume");
  p.write_gates = s.boolean("output.gates");
  if (p.directory.empty()) s.fail("output.directory", "empty directory name", "a path");
  return p;
}

FiberModelParameters FiberModelParameters::from(const ScenarioView& s, const MeshParameters& mesh) {
  FiberModelParameters p;
  p.cell = HodgkinHuxleyParameters::from(s);
  p.diffusion = MonodomainParameters::from(s);
  p.splitting = SplittingParameters::from(s);
  p.stimuli = StimuliParameters::from(s, mesh.fibers_x, mesh.fibers_y);
  p.probes = ProbeParameters::from(s, mesh.fibers_x, mesh.fibers_y);
  return p;
}

Simulation::Simulation(const CommandLine& command_line, MPI_Comm comm)
    : comm_(comm),
      command_line_(command_line),
      scenario_(Scenario::from_file(command_line.scenario_file, command_line.overrides, scenario_registry())),
      mesh_parameters_(MeshParameters::from(scenario_)),
      run_parameters_(RunParameters::from(scenario_)),
      fiber_parameters_(FiberModelParameters::from(scenario_, mesh_parameters_)),
      volume_parameters_(VolumeParameters::from(scenario_)),
      electrode_parameters_(ElectrodeParameters::from(scenario_)),
      motor_parameters_(MotorUnitParameters::from(scenario_)) {
  MPI_Comm_size(comm, &ranks_);
  if (!command_line.output_dir.empty()) run_parameters_.directory = command_line.output_dir;
  int planned_ranks = ranks_;
  int per_node = mesh_parameters_.ranks_per_node;
  if (command_line.dry_run_ranks > 0) {
    planned_ranks = command_line.dry_run_ranks;
    if (per_node == 0) per_node = planned_ranks;
  } else if (per_node == 0) {
    per_node = ranks_per_node(comm);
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
  if (rank == 0) report_job_estimate(out, scenario_, mesh_parameters_, decomposition_);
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
    log.info(fmt::format("motor units: {} MUs, ground truth in motor_units.h5 and firings.csv",
                         motor_units->pool().count()));
  }

  // The fibers: stimuli scheduled on each rank's own nodes, all nodes at rest at t = 0.
  std::unique_ptr<Stimulation> stimulation;
  std::unique_ptr<OperatorSplitting> fibers;
  {
    auto scope = timer.scope("init");
    stimulation = std::make_unique<Stimulation>(mesh->fiber_box(), mesh->sizes().fiber_nodes,
                                                FiberColumns::of(*mesh).element_length);
    stimulation->schedule(fiber_parameters_.stimuli);
    fibers = std::make_unique<OperatorSplitting>(mesh->fiber_dm(), fiber_parameters_.cell,
                                                 fiber_parameters_.diffusion, fiber_parameters_.splitting,
                                                 *stimulation, &timer);
  }
  // Motor units drive the fibers: each firing stimulates its MU's fibers at their junctions,
  // handed to the Stimulation in windows ahead of the time loop.
  std::unique_ptr<MotorUnitStimulation> motor_stimulation;
  if (motor_units) motor_stimulation = std::make_unique<MotorUnitStimulation>(*motor_units, *stimulation);
  constexpr double motor_window = 1.0;  // [ms]
  auto stimulate = [&](double t_next) {
    while (motor_stimulation && motor_stimulation->scheduled_until() <= t_next) {
      motor_stimulation->schedule_until(motor_stimulation->scheduled_until() + motor_window);
    }
  };
  FiberProbes probes(fiber_parameters_.probes, mesh->fiber_dm());

  std::unique_ptr<EmgPhase> emg;
  {
    auto scope = timer.scope("3D");
    emg = std::make_unique<EmgPhase>(*mesh, volume_parameters_, electrode_parameters_, dir);
    log.info(fmt::format("3D: potential flow in {} CG iterations; {} electrodes, a phi_e solve every {} ms",
                         emg->flow.iterations(), emg->electrodes.size(), volume_parameters_.dt));
  }
  std::unique_ptr<GridSeries> fibers_out, volume_out;
  {
    auto scope = timer.scope("output");
    if (run_parameters_.write_fibers) {
      fibers_out = std::make_unique<GridSeries>(dir, "fibers", mesh->fiber_dm(), GridSeries::Topology::fibers,
                                                mesh->comm());
    }
    if (run_parameters_.write_volume) {
      volume_out = std::make_unique<GridSeries>(dir, "volume", mesh->volume_dm(),
                                                GridSeries::Topology::hexahedra, mesh->comm());
      std::vector<double> tissue;
      const GridBox& e = volume_out->element_box();
      for (PetscInt k = 0; k < e.nz; ++k)
        for (PetscInt j = e.ys; j < e.ys + e.ny; ++j)
          for (PetscInt i = e.xs; i < e.xs + e.nx; ++i) tissue.push_back(mesh->element_tissue(i, j));
      volume_out->write_cell_field("tissue", tissue, 1);
      volume_out->write_cell_field("fiber_direction", emg->flow.directions_flat(), 3);
    }
  }
  long written = 0;
  bool solved_since_write = false;
  auto write = [&](double t) {
    auto scope = timer.scope("output");
    if (fibers_out) {
      std::vector<GridSeries::Field> fields{{"Vm", fibers->vm(), 1}};
      if (run_parameters_.write_gates) {
        for (int g = 1; g <= 3; ++g) fields.push_back({std::string(1, "Vmhn"[g]), fibers->state(g), 1});
      }
      fibers_out->write_step(t, fields);
    }
    // The 3D fields of the latest phi_e solve (and the Vm projected for it), once per solve:
    // when volume.dt exceeds output.interval, repeating an unchanged phi_e would only cost I/O.
    if (volume_out && solved_since_write) {
      volume_out->write_step(t, {{"Vm", emg->volume_vm, 1}, {"phi_e", emg->potential.phi_e(), 1}});
      solved_since_write = false;
    }
    if (++written % 10 == 0) emg->emg.flush();  // as GridSeries: an MPI file sync is dear
  };
  auto solve_phi_e = [&](double t) {
    fibers->check_blowup();  // a NaN Vm would fail the 3D solve and hide the fiber's own message
    auto scope = timer.scope("3D");
    emg->solve_phi_e(fibers->vm(), t);
    solved_since_write = true;
  };

  // The time loop, one splitting step at a time: stimulate, react (0D), diffuse (1D); solve
  // phi_e (3D) and sample the electrodes every volume.dt; write every output interval.
  const double dt = fiber_parameters_.splitting.dt_splitting;
  // Output times, 3D solve times and the end fall on the nearest splitting step (the end on
  // the next one), each written with its true time.
  const auto steps = static_cast<long>(std::ceil(run_parameters_.end_time / dt - 1e-9));
  auto output_step = [&](long k) {
    return std::llround(static_cast<double>(k) * run_parameters_.output_interval / dt);
  };
  auto solve_step = [&](long k) { return std::llround(static_cast<double>(k) * volume_parameters_.dt / dt); };
  long outputs = 1, solves = 1;
  log.info(fmt::format(
      "fibers: {} splitting, dt_0D {:g} us, dt_1D {:g} us, dt {:g} us, {} steps",
      fiber_parameters_.splitting.scheme == SplittingParameters::Scheme::strang ? "Strang" : "Godunov",
      1e3 * fiber_parameters_.splitting.dt_0d, 1e3 * fiber_parameters_.splitting.dt_1d, 1e3 * dt, steps));
  probes.record(0.0, fibers->vm());
  try {
    solve_phi_e(0.0);
    write(0.0);
    for (long n = 1; n <= steps; ++n) {
      stimulate(fibers->time() + dt);  // motor-unit firings of the coming step
      fibers->step();                  // stimulate + react (0D) + diffuse (1D), by the splitting scheme
      probes.record(fibers->time(), fibers->vm());
      if (n >= solve_step(solves)) {
        solve_phi_e(fibers->time());
        while (solve_step(solves) <= n) ++solves;
      }
      if (n >= output_step(outputs) || n == steps) {
        write(fibers->time());
        if (outputs % 10 == 0) log.info(fmt::format("t = {:g} ms", fibers->time()));
        while (output_step(outputs) <= n) ++outputs;
      }
    }
    fibers->check_blowup();
  } catch (const RuntimeError&) {
    probes.write(dir, comm_);  // the traces up to a blow-up are what its user needs
    throw;
  }
  {
    auto scope = timer.scope("output");
    probes.write(dir, comm_);
    fibers_out.reset();
    volume_out.reset();
    emg->emg.close();
  }

  const MeshSizes& m = mesh->sizes();
  nlohmann::json summary;
  summary["version"] = MUSCLE_EMG_VERSION;
  summary["scenario_file"] = scenario_.file();
  summary["scenario"] = scenario_.resolved();
  summary["ranks"] = ranks_;
  summary["decomposition"] = {
      {"px", mesh->decomposition().px}, {"py", mesh->decomposition().py}, {"pz", mesh->decomposition().pz}};
  summary["dofs"] = {{"fiber_nodes", m.fiber_grid_nodes()},
                     {"0D", 4 * m.fiber_grid_nodes()},
                     {"1D", m.fiber_grid_nodes()},
                     {"3D", m.volume_nodes()}};
  summary["phase_seconds"] = phase_summary(timer, comm_);
  summary["solver_iterations"] = {
      {"potential_flow", emg->flow.iterations()},
      {"phi_e",
       {{"solves", emg->potential.solves()},
        {"total", emg->potential.total_iterations()},
        {"mean", emg->potential.solves() ? static_cast<double>(emg->potential.total_iterations()) /
                                               static_cast<double>(emg->potential.solves())
                                         : 0.0}}}};
  summary["peak_memory_bytes"] = reduce_stats(peak_memory_bytes(), comm_);
  const bool cg = fiber_parameters_.diffusion.solver == MonodomainParameters::Solver::petsc_cg;
  summary["fiber"] = {{"solver", cg ? "petsc_cg" : "thomas"},
                      {"splitting_steps", fibers->steps()},
                      {"iterations_last_1d_solve", fibers->diffusion().last_iterations()},
                      {"bytes_per_node", fibers->bytes_per_node()}};
  write_json(dir + "/summary.json", summary, comm_);
  for (const auto& [phase, stats] : summary["phase_seconds"].items()) {
    log.info(fmt::format("time {:8s} {:9.3f} s (max over ranks)", phase, stats["max"].get<double>()));
  }
  log.info(fmt::format("3D: {} phi_e solves, {:.1f} GMRES iterations each on average",
                       emg->potential.solves(), summary["solver_iterations"]["phi_e"]["mean"].get<double>()));
  log.info(
      fmt::format("output in {}: fibers.xdmf, volume.xdmf (ParaView: File > Open, pick the Xdmf3 reader), "
                  "emg.h5 (scripts/plot_emg.py draws it)",
                  dir));
}

}  // namespace muscle_emg
