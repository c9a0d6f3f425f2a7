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
  r.real("simulation.end_time", Dimension::time, 1.0, Range::positive(3.6e6),
         "Simulated time span; at most 1 h (longer than any contraction this model describes), and at most "
         "10^9 splitting steps.");
  r.real("output.interval", Dimension::time, 0.1, Range::between(1e-6, 3.6e6),
         "Time between output steps of fibers.h5 and volume.h5 (on the nearest splitting step, at most one "
         "per step); 1 ns to 1 h, and at most 10^6 output steps per run.");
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
      scenario_(Scenario::from_file(command_line.scenario_file, command_line.overrides, scenario_registry())),
      mesh_parameters_(MeshParameters::from(scenario_)),
      run_parameters_(RunParameters::from(scenario_)),
      fiber_parameters_(FiberModelParameters::from(scenario_, mesh_parameters_)),
      volume_parameters_(VolumeParameters::from(scenario_)),
      electrode_parameters_(ElectrodeParameters::from(scenario_)),
      motor_parameters_(MotorUnitParameters::from(scenario_)) {
  check_run_lengths(scenario_);
  MPI_Comm_size(comm, &ranks_);
  MPI_Comm_rank(comm, &rank_);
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
  } catch (const std::exception& e) {  // located at the requested split, else at the section
    std::string what = e.what();
    if (what.rfind("parallel: ", 0) == 0) what.erase(0, 10);
    scenario_.fail(mesh_parameters_.requested.px > 0 ? "parallel.px" : "parallel", what);
  }
}

Simulation::~Simulation() = default;

void Simulation::report_dry_run(std::ostream& out) const {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) report_job_estimate(out, scenario_, mesh_parameters_, decomposition_);
}

void Simulation::run() {
  open_output();
  build_mesh();
  build_motor_units();
  build_fibers();
  build_emg();
  open_series();
  try {
    time_loop();
  } catch (const RuntimeError&) {
    probes_->write(run_parameters_.directory, comm_);  // the traces up to a blow-up are what its user needs
    throw;
  }
  finish();
}

void Simulation::open_output() {
  timer_ = std::make_unique<PhaseTimer>();
  log_ = std::make_unique<RunLog>(comm_);
  auto scope = timer_->scope("init");
  const std::string& dir = run_parameters_.directory;
  if (rank_ == 0) std::filesystem::create_directories(dir);
  MPI_Barrier(comm_);
  log_->open(dir + "/run.log");
  log_->info(fmt::format("muscle-emg {}: {} on {} ranks", MUSCLE_EMG_VERSION, scenario_.file(), ranks_));
}

void Simulation::build_mesh() {
  auto scope = timer_->scope("init");
  mesh_ = std::make_unique<MuscleMesh>(mesh_parameters_, comm_);
  log_->info("decomposition " + mesh_->decomposition().text());
}

void Simulation::build_motor_units() {
  if (!motor_parameters_.enabled) return;
  {
    auto scope = timer_->scope("init");
    motor_units_ = std::make_unique<MotorUnits>(motor_parameters_, FiberColumns::of(*mesh_),
                                                run_parameters_.end_time, comm_);
  }
  auto scope = timer_->scope("output");
  const std::string& dir = run_parameters_.directory;
  write_motor_units_h5(dir + "/motor_units.h5", *motor_units_, mesh_->geometry(), comm_);
  write_firings_csv(dir + "/firings.csv", motor_units_->firing_times(), comm_);
  log_->info(fmt::format("motor units: {} MUs, ground truth in motor_units.h5 and firings.csv",
                         motor_units_->pool().count()));
}

// The fibers: stimuli scheduled on each rank's own nodes, all nodes at rest at t = 0; motor
// units drive them, each firing stimulating its MU's fibers at their junctions.
void Simulation::build_fibers() {
  auto scope = timer_->scope("init");
  stimulation_ = std::make_unique<Stimulation>(mesh_->fiber_box());
  stimulation_->schedule(fiber_parameters_.stimuli, mesh_->sizes().fiber_nodes);
  fibers_ = std::make_unique<OperatorSplitting>(mesh_->fiber_dm(), fiber_parameters_.cell,
                                                fiber_parameters_.diffusion, fiber_parameters_.splitting,
                                                *stimulation_, timer_.get());
  if (motor_units_) motor_stimulation_ = std::make_unique<MotorUnitStimulation>(*motor_units_, *stimulation_);
  probes_ = std::make_unique<FiberProbes>(fiber_parameters_.probes, mesh_->fiber_dm());
}

void Simulation::build_emg() {
  auto scope = timer_->scope("3D");
  emg_ = std::make_unique<EmgPhase>(*mesh_, volume_parameters_, electrode_parameters_,
                                    run_parameters_.directory);
  log_->info(fmt::format("3D: potential flow in {} CG iterations; {} electrodes, a phi_e solve every {} ms",
                         emg_->flow.iterations(), emg_->electrodes.size(), volume_parameters_.dt));
}

void Simulation::open_series() {
  auto scope = timer_->scope("output");
  const std::string& dir = run_parameters_.directory;
  if (run_parameters_.write_fibers) {
    fibers_out_ = std::make_unique<GridSeries>(dir, "fibers", mesh_->fiber_dm(), GridSeries::Topology::fibers,
                                               mesh_->comm());
  }
  if (run_parameters_.write_volume) {
    volume_out_ = std::make_unique<GridSeries>(dir, "volume", mesh_->volume_dm(),
                                               GridSeries::Topology::hexahedra, mesh_->comm());
    std::vector<double> tissue;
    const GridBox& e = volume_out_->element_box();
    for (PetscInt k = 0; k < e.nz; ++k)
      for (PetscInt j = e.ys; j < e.ys + e.ny; ++j)
        for (PetscInt i = e.xs; i < e.xs + e.nx; ++i) tissue.push_back(mesh_->element_tissue(i, j));
    volume_out_->write_cell_field("tissue", tissue, 1);
    volume_out_->write_cell_field("fiber_direction", emg_->flow.directions_flat(), 3);
  }
}

// The motor-unit firings of the coming step, handed to the Stimulation in windows.
void Simulation::stimulate(double t_next) {
  constexpr double motor_window = 1.0;  // [ms]
  while (motor_stimulation_ && motor_stimulation_->scheduled_until() <= t_next) {
    motor_stimulation_->schedule_until(motor_stimulation_->scheduled_until() + motor_window);
  }
}

void Simulation::solve_phi_e(double t) {
  fibers_->check_blowup();  // a NaN Vm would fail the 3D solve and hide the fiber's own message
  auto scope = timer_->scope("3D");
  emg_->solve_phi_e(fibers_->vm(), t);
  loop_.solved_since_write = true;
}

void Simulation::write_output(double t) {
  auto scope = timer_->scope("output");
  if (fibers_out_) {
    std::vector<GridSeries::Field> fields{{"Vm", fibers_->vm(), 1}};
    if (run_parameters_.write_gates) {
      for (int g = 1; g <= 3; ++g) fields.push_back({std::string(1, "Vmhn"[g]), fibers_->state(g), 1});
    }
    fibers_out_->write_step(t, fields);
  }
  // The 3D fields of the latest phi_e solve (and the Vm projected for it), once per solve:
  // when volume.dt exceeds output.interval, repeating an unchanged phi_e would only cost I/O.
  if (volume_out_ && loop_.solved_since_write) {
    volume_out_->write_step(t, {{"Vm", emg_->volume_vm, 1}, {"phi_e", emg_->potential.phi_e(), 1}});
    loop_.solved_since_write = false;
  }
  if (++loop_.outputs_written % 10 == 0) emg_->emg.flush();  // as GridSeries: an MPI file sync is dear
}

// The time loop, one splitting step at a time: stimulate, react (0D), diffuse (1D); solve
// phi_e (3D) and sample the electrodes every volume.dt; write every output interval. Output
// times, 3D solve times and the end fall on the nearest splitting step (the end on the next
// one), each written with its true time.
void Simulation::time_loop() {
  const SplittingParameters& splitting = fiber_parameters_.splitting;
  const double dt = splitting.dt_splitting;
  loop_.steps = static_cast<long>(std::ceil(run_parameters_.end_time / dt - 1e-9));
  auto output_step = [&](long k) {
    return std::llround(static_cast<double>(k) * run_parameters_.output_interval / dt);
  };
  auto solve_step = [&](long k) { return std::llround(static_cast<double>(k) * volume_parameters_.dt / dt); };
  log_->info(fmt::format("fibers: {} splitting, dt_0D {:g} us, dt_1D {:g} us, dt {:g} us, {} steps",
                         splitting.scheme == SplittingParameters::Scheme::strang ? "Strang" : "Godunov",
                         1e3 * splitting.dt_0d, 1e3 * splitting.dt_1d, 1e3 * dt, loop_.steps));
  probes_->record(0.0, fibers_->vm());
  solve_phi_e(0.0);
  write_output(0.0);
  while (loop_.step < loop_.steps) {
    stimulate(fibers_->time() + dt);  // motor-unit firings of the coming step
    fibers_->step();                  // stimulate + react (0D) + diffuse (1D), by the splitting scheme
    const long n = ++loop_.step;
    probes_->record(fibers_->time(), fibers_->vm());
    if (n >= solve_step(loop_.next_solve)) {
      solve_phi_e(fibers_->time());
      while (solve_step(loop_.next_solve) <= n) ++loop_.next_solve;
    }
    if (n >= output_step(loop_.next_output) || n == loop_.steps) {
      write_output(fibers_->time());
      if (loop_.next_output % 10 == 0) log_->info(fmt::format("t = {:g} ms", fibers_->time()));
      while (output_step(loop_.next_output) <= n) ++loop_.next_output;
    }
  }
  fibers_->check_blowup();
}

void Simulation::finish() {
  const std::string& dir = run_parameters_.directory;
  {
    auto scope = timer_->scope("output");
    probes_->write(dir, comm_);
    fibers_out_.reset();
    volume_out_.reset();
    emg_->emg.close();
  }
  const MeshSizes& m = mesh_->sizes();
  nlohmann::json summary;
  summary["version"] = MUSCLE_EMG_VERSION;
  summary["scenario_file"] = scenario_.file();
  summary["scenario"] = scenario_.resolved();
  summary["ranks"] = ranks_;
  summary["decomposition"] = {{"px", mesh_->decomposition().px},
                              {"py", mesh_->decomposition().py},
                              {"pz", mesh_->decomposition().pz}};
  summary["dofs"] = {{"fiber_nodes", m.fiber_grid_nodes()},
                     {"0D", 4 * m.fiber_grid_nodes()},
                     {"1D", m.fiber_grid_nodes()},
                     {"3D", m.volume_nodes()}};
  summary["phase_seconds"] = phase_summary(*timer_, comm_);
  const ExtracellularPotential& potential = emg_->potential;
  summary["solver_iterations"] = {
      {"potential_flow", emg_->flow.iterations()},
      {"phi_e",
       {{"solves", potential.solves()},
        {"total", potential.total_iterations()},
        {"mean", potential.solves() ? static_cast<double>(potential.total_iterations()) /
                                          static_cast<double>(potential.solves())
                                    : 0.0}}}};
  summary["peak_memory_bytes"] = reduce_stats(peak_memory_bytes(), comm_);
  const bool cg = fiber_parameters_.diffusion.solver == MonodomainParameters::Solver::petsc_cg;
  summary["fiber"] = {{"solver", cg ? "petsc_cg" : "thomas"},
                      {"splitting_steps", fibers_->steps()},
                      {"iterations_last_1d_solve", fibers_->diffusion().last_iterations()},
                      {"bytes_per_node", fibers_->bytes_per_node()}};
  write_json(dir + "/summary.json", summary, comm_);
  for (const auto& [phase, stats] : summary["phase_seconds"].items()) {
    log_->info(fmt::format("time {:8s} {:9.3f} s (max over ranks)", phase, stats["max"].get<double>()));
  }
  log_->info(fmt::format("3D: {} phi_e solves, {:.1f} GMRES iterations each on average", potential.solves(),
                         summary["solver_iterations"]["phi_e"]["mean"].get<double>()));
  log_->info(
      fmt::format("output in {}: fibers.xdmf, volume.xdmf (ParaView: File > Open, pick the Xdmf3 reader), "
                  "emg.h5 (scripts/plot_emg.py draws it)",
                  dir));
}

}  // namespace muscle_emg
