#include "muscle_emg/app/simulation.hpp"

#include <petscsys.h>
#include <unistd.h>

#include <fmt/format.h>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "muscle_emg/app/emg_phase.hpp"
#include "muscle_emg/app/job_estimate.hpp"
#include "muscle_emg/app/scenario_keys.hpp"
#include "muscle_emg/io/checkpoint.hpp"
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
  r.real("checkpoint.interval", Dimension::time, 0.0, Range::non_negative(3.6e6),
         "Simulated time between checkpoints (DIR/checkpoint.h5, each replacing the last); 0: only when a "
         "signal (SIGTERM, SIGUSR1, SIGINT) stops the run. At most 1 h, the longest simulation.end_time, and "
         "at most 10^4 checkpoints per run (each writes every fiber's state).");
  r.real("checkpoint.wall_interval", Dimension::time, 0.0, Range::non_negative(8.64e7),
         "Wall-clock time between checkpoints, e.g. 1800 s; 0: none. At most a day, longer than batch jobs "
         "run.");
  r.real("progress.interval", Dimension::time, 10000.0, Range::positive(8.64e7),
         "Wall-clock time between progress lines (simulated time, percent, wall time, ETA, phase shares); at "
         "most a day.");
}

RunParameters RunParameters::from(const ScenarioView& s) {
  RunParameters p;
  p.end_time = s.real("simulation.end_time");
  p.output_interval = s.real("output.interval");
  p.directory = s.string("output.directory");
  p.write_fibers = s.boolean("output.fibers");
  p.write_volume = s.boolean("output.volume");
  p.write_gates = s.boolean("output.gates");
  p.checkpoint_interval = s.real("checkpoint.interval");
  p.checkpoint_wall_interval = s.real("checkpoint.wall_interval");
  p.progress_interval = s.real("progress.interval");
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

// The firing record in JSON: per fiber (natural order) one digit, its bits the two ends
// ("0" neither, "1" the end k = 0, "2" the far end, "3" both); the first time, null when none.
nlohmann::json LoopState::to_json() const {
  nlohmann::json j = {{"step", step},
                      {"steps", steps},
                      {"next_output", next_output},
                      {"next_solve", next_solve},
                      {"outputs_written", outputs_written},
                      {"solved_since_write", solved_since_write},
                      {"next_checkpoint", next_checkpoint}};
  if (firing_recorded) {
    std::string ends(firing.ends.size(), '0');
    for (std::size_t f = 0; f < ends.size(); ++f) ends[f] = static_cast<char>('0' + (firing.ends[f] & 3));
    j["fired"] = {{"ends", ends},
                  {"first_time", std::isfinite(firing.first_time) ? nlohmann::json(firing.first_time)
                                                                  : nlohmann::json(nullptr)}};
  }
  return j;
}

LoopState LoopState::from_json(const nlohmann::json& j) {
  LoopState l;
  l.step = j.at("step").get<long>();
  l.steps = j.at("steps").get<long>();
  l.next_output = j.at("next_output").get<long>();
  l.next_solve = j.at("next_solve").get<long>();
  l.outputs_written = j.at("outputs_written").get<long>();
  l.solved_since_write = j.at("solved_since_write").get<bool>();
  l.next_checkpoint = j.at("next_checkpoint").get<long>();
  if (j.contains("fired")) {  // absent in checkpoints of builds before the firing record
    const nlohmann::json& fired = j.at("fired");
    const std::string ends = fired.at("ends").get<std::string>();
    for (const char c : ends) {
      if (c < '0' || c > '3') throw std::invalid_argument("fired.ends: not a digit 0-3");
      l.firing.ends.push_back(static_cast<unsigned char>(c - '0'));
    }
    const nlohmann::json& first = fired.at("first_time");
    l.firing.first_time = first.is_null() ? std::numeric_limits<double>::infinity() : first.get<double>();
    l.firing_recorded = true;
  }
  return l;
}

namespace {

// The signal that asked the run to stop (SIGTERM from scancel or a time limit, SIGUSR1 from
// SLURM's --signal, SIGINT from Ctrl-C), 0 while none.
volatile std::sig_atomic_t stop_request = 0;
extern "C" void request_stop(int signal) {
  if (stop_request != 0) {  // a second signal: stop at once (Ctrl-C twice, mpirun's abort)
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
  stop_request = signal;
}

void restore_default_handlers() {
  for (const int signal : {SIGTERM, SIGUSR1, SIGINT}) std::signal(signal, SIG_DFL);
}

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGTERM, SIGUSR1, SIGINT}) sigaction(signal, &action, nullptr);
}

std::string signal_name(int signal) {
  switch (signal) {
    case SIGTERM:
      return "SIGTERM";
    case SIGUSR1:
      return "SIGUSR1";
    case SIGINT:
      return "SIGINT";
    default:
      return "signal " + std::to_string(signal);
  }
}

// Keys a restart may change: they decide what is written and when, not what is computed. The
// output strides shape fibers.h5's grid, which a restart appends to: they stay.
bool output_only_key(const std::string& key) {
  if (key == "output.fiber_stride" || key == "output.node_stride") return false;
  for (const char* prefix : {"output.", "checkpoint.", "progress.", "simulation.end_time"})
    if (key.rfind(prefix, 0) == 0) return true;
  return false;
}

// The scenario's keys as "a.b.c" -> value (lists and records whole).
void flatten(const nlohmann::json& j, const std::string& prefix, std::map<std::string, nlohmann::json>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(v, prefix.empty() ? k : prefix + "." + k, out);
  } else {
    out[prefix] = j;
  }
}

// Files a run (and its scripts) writes into its output directory: --overwrite removes these, and
// their presence marks an earlier run.
bool run_file(const std::filesystem::path& p) {
  static const std::set<std::string> names{"run.log", "summary.json", "firings.csv", Checkpoint::file_name};
  static const std::set<std::string> extensions{".h5", ".xdmf", ".tmp", ".png", ".mat", ".pvsm", ".csv"};
  return names.count(p.filename().string()) > 0 || extensions.count(p.extension().string()) > 0;
}

// "; the disk of DIR is full" when it has almost no room left (the likely cause of a failed write).
std::string disk_hint(const std::string& dir) {
  std::error_code ec;
  const auto space = std::filesystem::space(dir, ec);
  if (ec || space.available > (1u << 20)) return "";
  return fmt::format("; the disk of {} is full ({} bytes free)", dir, space.available);
}

// `text` as one word for a POSIX shell (single-quoted unless it is plain).
std::string shell_quoted(const std::string& text) {
  if (!text.empty() &&
      text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:@%") ==
          std::string::npos)
    return text;
  std::string q = "'";
  for (const char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long>(std::lround(seconds));
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02d}s", s / 60, s % 60);
  return fmt::format("{}h{:02d}m", s / 3600, (s % 3600) / 60);
}

}  // namespace

Simulation::Simulation(const CommandLine& command_line, MPI_Comm comm)
    : comm_(comm),
      scenario_(Scenario::from_file(command_line.scenario_file, command_line.overrides, scenario_registry())),
      mesh_parameters_(MeshParameters::from(scenario_, comm)),
      run_parameters_(RunParameters::from(scenario_)),
      fiber_parameters_(FiberModelParameters::from(scenario_, mesh_parameters_)),
      volume_parameters_(VolumeParameters::from(scenario_)),
      electrode_parameters_(ElectrodeParameters::from(scenario_)),
      motor_parameters_(MotorUnitParameters::from(scenario_)) {
  check_run_lengths(scenario_);
  fiber_stride_ = FiberOutputStride::from(scenario_, mesh_parameters_);  // checked before any output
  MPI_Comm_size(comm, &ranks_);
  MPI_Comm_rank(comm, &rank_);
  if (!command_line.output_dir.empty()) run_parameters_.directory = command_line.output_dir;
  if (!command_line.restart_dir.empty()) run_parameters_.directory = command_line.restart_dir;
  restart_dir_ = command_line.restart_dir;
  for (const std::string& o : command_line.overrides) overrides_text_ += " --set " + shell_quoted(o);
  overwrite_ = command_line.overwrite;
  if (!command_line.dry_run) check_output_directory(command_line);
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
  const double check_start = MPI_Wtime();
  // A mesh file's contents, before any output; a run's ranks read their own columns once here.
  MuscleMesh::validate(mesh_parameters_, comm, command_line.dry_run_ranks > 0 ? nullptr : &decomposition_);
  mesh_check_seconds_ = MPI_Wtime() - check_start;
  // Stimuli that cannot fire a fiber of this model, or a temperature at which none can.
  if (rank_ == 0 && restart_dir_.empty()) {
    for (const std::string& w : stimulus_warnings(stimulus_setup())) std::cerr << w << '\n';
  }
}

StimulusSetup Simulation::stimulus_setup() const {
  return {fiber_parameters_.cell,
          fiber_parameters_.diffusion,
          fiber_parameters_.splitting,
          fiber_parameters_.stimuli,
          motor_parameters_,
          mesh_parameters_.geometry.length / mesh_parameters_.fiber_elements,
          mesh_parameters_.geometry.length,
          run_parameters_.end_time};
}

Simulation::~Simulation() = default;

void Simulation::report_dry_run(std::ostream& out) const {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) report_job_estimate(out, scenario_, mesh_parameters_, decomposition_);
}

void Simulation::check_output_directory(const CommandLine& command_line) {
  namespace fs = std::filesystem;
  const std::string& dir = run_parameters_.directory;
  auto fail = [&](const std::string& what, const std::string& expected) {
    if (!command_line.restart_dir.empty())
      throw InputError("--restart " + dir + ": " + what + " (expected " + expected + ")");
    if (!command_line.output_dir.empty())
      throw InputError("--output " + dir + ": " + what + " (expected " + expected + ")");
    scenario_.fail("output.directory", dir + ": " + what, expected);
  };
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    fail("is not a directory", "a directory or a new path");
  if (!restart_dir_.empty()) {
    checkpoint_ = Checkpoint::read_record(dir, comm_);
    check_checkpoint_scenario();
    read_checkpoint_loop();
    return;
  }
  if (overwrite_ || !fs::is_directory(dir, ec)) return;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string n = entry.path().filename().string();
    if (n == "run.log" || n == "summary.json" || n == Checkpoint::file_name || n == "fibers.h5" ||
        n == "emg.h5") {
      fail("holds an earlier run (" + n + ")",
           "a new directory; or --overwrite to replace that run, or --restart " + dir + " to continue it");
    }
  }
}

void Simulation::check_checkpoint_scenario() const {
  std::map<std::string, nlohmann::json> saved, now;
  flatten(checkpoint_.at("scenario"), "", saved);
  flatten(scenario_.resolved(), "", now);
  for (const auto& [key, value] : now) {
    if (output_only_key(key)) continue;
    const auto it = saved.find(key);
    if (it == saved.end() || it->second != value) {
      scenario_.fail(key,
                     "differs from the checkpoint in " + restart_dir_ + " (" +
                         (it == saved.end() ? std::string("not set there") : it->second.dump()) + " there, " +
                         value.dump() + " here)",
                     "the value the run started with: only output.* (but for its strides, which shape "
                     "fibers.h5), checkpoint.*, progress.* and simulation.end_time may change on a restart");
    }
  }
  for (const auto& [key, value] : saved) {
    if (!output_only_key(key) && now.find(key) == now.end()) {
      throw InputError(scenario_.file() + ": " + key + ": set to " + value.dump() + " in the checkpoint in " +
                       restart_dir_ + " but not here (expected the scenario the run started with)");
    }
  }
  const double t = checkpoint_.at("time").get<double>();
  if (run_parameters_.end_time <= t + 1e-12) {
    scenario_.fail("simulation.end_time", fmt::format("the checkpoint is at t = {:g} ms already", t),
                   "an end time after the checkpoint's");
  }
}

// The checkpoint's loop counters and firing record, checked against this mesh before any output.
void Simulation::read_checkpoint_loop() {
  const std::string where = "--restart: " + run_parameters_.directory + "/" + Checkpoint::file_name;
  try {
    loop_ = LoopState::from_json(checkpoint_.at("loop"));
  } catch (const std::exception& e) {
    throw InputError(where + ": the checkpoint's loop record is not valid (" + e.what() + ")");
  }
  const MeshSizes m = MeshSizes::of(mesh_parameters_);
  if (loop_.firing_recorded &&
      loop_.firing.ends.size() != static_cast<std::size_t>(m.fibers_x * m.fibers_y)) {
    throw InputError(
        fmt::format("{}: its firing record holds {} fibers, the mesh {} x {} (expected a record "
                    "this scenario's run wrote)",
                    where, loop_.firing.ends.size(), m.fibers_x, m.fibers_y));
  }
}

int Simulation::run() {
  try {
    open_output();
    build_mesh();
    build_motor_units();
    build_fibers();
    build_emg();
    open_series();
    if (!restart_dir_.empty()) restore_checkpoint();
    time_loop();
  } catch (const CollectiveError& e) {
    // Every rank met it at the same point (e.g. a blow-up): keep what was computed up to it.
    flush_outputs();
    write_summary("failed");
    throw;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // One rank's failure (I/O, a solver, memory) while others may wait in a collective call:
    // the parallel files cannot be closed in step, so report it and take the whole job down.
    // Ranks other than 0 wait five seconds, so that a failure every rank meets is told once.
    restore_default_handlers();  // MPI_Abort's SIGTERM from mpirun must end this rank
    if (rank_ != 0) usleep(5000000);
    std::cerr << fmt::format(
                     "error: [rank {}] {}{} (runtime failure: the job stops; the output flushed before it "
                     "is intact)\n",
                     rank_, e.what(), disk_hint(run_parameters_.directory))
              << std::flush;
    MPI_Abort(comm_, 1);
  }
  if (stop_signal_ != 0) {
    write_checkpoint();
    write_summary("interrupted");
    log_->info(fmt::format(
        "interrupted by {} at t = {:g} ms: checkpoint written; resume with: muscle-emg {}{} --restart {}",
        signal_name(stop_signal_), fibers_->time(), shell_quoted(scenario_.file()), overrides_text_,
        shell_quoted(run_parameters_.directory)));
    return interrupted_status;
  }
  finish();
  return 0;
}

void Simulation::open_output() {
  timer_ = std::make_unique<PhaseTimer>();
  log_ = std::make_unique<RunLog>(comm_);
  auto scope = timer_->scope("init");
  const std::string& dir = run_parameters_.directory;
  if (rank_ == 0) {
    std::filesystem::create_directories(dir);
    if (overwrite_) {
      for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.is_regular_file() && run_file(entry.path())) std::filesystem::remove(entry.path());
    }
  }
  MPI_Barrier(comm_);
  const bool resuming = !restart_dir_.empty();
  log_->open(dir + "/run.log", resuming);
  if (resuming) {
    log_->info(fmt::format("muscle-emg {}: {} on {} ranks, restarted from the checkpoint at t = {:g} ms",
                           MUSCLE_EMG_VERSION, scenario_.file(), ranks_,
                           checkpoint_.at("time").get<double>()));
  } else {
    log_->info(fmt::format("muscle-emg {}: {} on {} ranks", MUSCLE_EMG_VERSION, scenario_.file(), ranks_));
  }
}

void Simulation::build_mesh() {
  auto scope = timer_->scope("init");
  mesh_ = std::make_unique<MuscleMesh>(mesh_parameters_, decomposition_, comm_);
  log_->info("decomposition " + mesh_->decomposition().text());
  timer_->add("init.mesh_check", mesh_check_seconds_);
  timer_->add("init.mesh_read", mesh_->read_seconds());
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
  write_motor_units_h5(dir + "/motor_units.h5", *motor_units_, *mesh_, comm_);
  write_firings_csv(dir + "/firings.csv", motor_units_->firing_times(), comm_);
  for (const std::string& line : motor_units_->census_report()) log_->info(line);
  log_->info("motor units: ground truth in motor_units.h5 and firings.csv");
}

// The fibers: stimuli scheduled on each rank's own nodes, all nodes at rest at t = 0; motor
// units drive them, each firing stimulating its MU's fibers at their junctions.
void Simulation::build_fibers() {
  auto scope = timer_->scope("init");
  stimulation_ = std::make_unique<Stimulation>(mesh_->fiber_box(), mesh_->sizes().fiber_nodes,
                                               FiberColumns::of(*mesh_).element_length);
  stimulation_->schedule(fiber_parameters_.stimuli);
  fibers_ = std::make_unique<OperatorSplitting>(mesh_->fiber_dm(), fiber_parameters_.cell,
                                                fiber_parameters_.diffusion, fiber_parameters_.splitting,
                                                *stimulation_, timer_.get());
  if (motor_units_) motor_stimulation_ = std::make_unique<MotorUnitStimulation>(*motor_units_, *stimulation_);
  const long probe_samples = restart_dir_.empty() ? -1 : checkpoint_.at("outputs").at("probes").get<long>();
  probes_ = std::make_unique<FiberProbes>(fiber_parameters_.probes, mesh_->fiber_dm(),
                                          run_parameters_.directory, comm_, probe_samples);
}

void Simulation::build_emg() {
  if (!EmgPhase::needed(volume_parameters_, electrode_parameters_)) {
    log_->info("3D: off (volume.dt 0 and no electrodes)");
    return;
  }
  auto scope = timer_->scope("3D");
  const long emg_samples = restart_dir_.empty() ? -1 : checkpoint_.at("outputs").at("emg").get<long>();
  emg_ =
      std::make_unique<EmgPhase>(*mesh_, volume_parameters_, electrode_parameters_, run_parameters_.directory,
                                 fiber_parameters_.splitting.dt_splitting, emg_samples);
  if (electrode_parameters_.per_unit && motor_units_) {
    // Each local fiber column's bucket: its motor unit, or one past the last for none.
    const MotorUnitPool& pool = motor_units_->pool();
    const GridBox& b = mesh_->fiber_box();
    std::vector<int> bucket;
    for (PetscInt j = b.ys; j < b.ys + b.ny; ++j)
      for (PetscInt i = b.xs; i < b.xs + b.nx; ++i) {
        const int mu = pool.motor_unit_of(i, j);
        bucket.push_back(mu >= 0 ? mu : pool.count());
      }
    emg_->enable_per_unit(std::move(bucket), pool.count(), fiber_parameters_.cell.resting_potential);
  }
  log_->info(emg_->describe());
}

void Simulation::open_series() {
  auto scope = timer_->scope("output");
  const std::string& dir = run_parameters_.directory;
  // A restart continues the series the checkpoint names (a series switched on only now starts
  // anew; one switched off is left as it is).
  auto resume_steps = [&](const char* name) {
    if (restart_dir_.empty()) return -1L;
    const nlohmann::json& outputs = checkpoint_.at("outputs");
    return outputs.contains(name) ? outputs.at(name).get<long>() : -1L;
  };
  if (run_parameters_.write_fibers) {
    fibers_out_ =
        std::make_unique<GridSeries>(dir, "fibers", mesh_->fiber_dm(), GridSeries::Topology::fibers,
                                     mesh_->comm(), resume_steps("fibers"), fiber_stride_.grid_stride());
  }
  if (run_parameters_.write_volume && emg_ && emg_->full_solves()) {
    volume_out_ =
        std::make_unique<GridSeries>(dir, "volume", mesh_->volume_dm(), GridSeries::Topology::hexahedra,
                                     mesh_->comm(), resume_steps("volume"));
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

void Simulation::solve_phi_e(double /*t: the solve's time, for a log*/) {
  fibers_->check_blowup();  // a NaN Vm would fail the 3D solve and hide the fiber's own message
  auto scope = timer_->scope("3D");
  emg_->solve_phi_e(fibers_->vm());
  loop_.solved_since_write = true;
}

// Electrode samples (lead fields) every electrodes.interval: step n's signals.
void Simulation::sample_electrodes(long n) {
  if (!emg_ || !emg_->sample_due(n)) return;
  auto scope = timer_->scope("3D");
  emg_->sample(fibers_->vm(), fibers_->time());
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
  if (++loop_.outputs_written % 10 == 0) {  // as GridSeries: an MPI file sync is dear
    if (emg_) emg_->flush();
    probes_->flush();
  }
}

// The distributed states a checkpoint holds, by name.
// (The EMG's lead fields are start-up state, recomputed; without an EmgPhase there is no phi_e.)
static std::vector<std::pair<std::string, Vec>> saved_states(const OperatorSplitting& fibers,
                                                             const EmgPhase* emg) {
  std::vector<std::pair<std::string, Vec>> states{{"fiber_Vm", fibers.state(0)},
                                                  {"fiber_m", fibers.state(1)},
                                                  {"fiber_h", fibers.state(2)},
                                                  {"fiber_n", fibers.state(3)}};
  if (emg) {
    states.emplace_back("phi_e", emg->potential.phi_e());
    states.emplace_back("volume_vm", emg->volume_vm);
  }
  return states;
}

void Simulation::flush_outputs() {
  auto scope = timer_->scope("output");
  if (fibers_out_) fibers_out_->publish();
  if (volume_out_) volume_out_->publish();
  if (emg_) emg_->flush();
  if (probes_) probes_->flush();
}

void Simulation::write_checkpoint() {
  flush_outputs();  // the counts below are what is on disk
  auto scope = timer_->scope("output");
  nlohmann::json outputs = {{"emg", emg_ ? emg_->written_samples() : 0L},
                            {"probes", probes_->flushed_samples()}};
  if (fibers_out_) outputs["fibers"] = fibers_out_->steps();
  if (volume_out_) outputs["volume"] = volume_out_->steps();
  loop_.firing = fibers_->firing_record();
  loop_.firing_recorded = true;
  const nlohmann::json record = {
      {"format", 1},
      {"version", MUSCLE_EMG_VERSION},
      {"ranks", ranks_},
      {"scenario", scenario_.resolved()},
      {"time", fibers_->time()},
      {"loop", loop_.to_json()},
      {"motor_scheduled_until", motor_stimulation_ ? motor_stimulation_->scheduled_until() : 0.0},
      {"outputs", outputs}};
  Checkpoint::write(run_parameters_.directory, record, saved_states(*fibers_, emg_.get()), comm_);
  last_checkpoint_wall_ = MPI_Wtime();
  log_->info(fmt::format("checkpoint at t = {:g} ms in {}/{}", fibers_->time(), run_parameters_.directory,
                         Checkpoint::file_name));
}

void Simulation::restore_checkpoint() {
  auto scope = timer_->scope("init");
  Checkpoint::read_vecs(run_parameters_.directory, saved_states(*fibers_, emg_.get()), comm_);
  fibers_->resume_at(loop_.step);  // loop_: the checkpoint's, read by the constructor
  if (loop_.firing_recorded) fibers_->restore_firing(loop_.firing);
  if (motor_stimulation_) {
    // Firings are drawn at start-up from counters, the same in every run: hand over again those
    // that may still act (started within one stimulus of now) up to where the run had got.
    const double t = fibers_->time();
    motor_stimulation_->resume(t - motor_stimulation_->longest_stimulus(),
                               checkpoint_.at("motor_scheduled_until").get<double>());
  }
}

// The time loop, one splitting step at a time: stimulate, react (0D), diffuse (1D); solve
// phi_e (3D) and sample the electrodes every volume.dt; write every output interval; checkpoint
// every checkpoint.interval. Output times, 3D solve times, checkpoints and the end fall on the
// nearest splitting step (the end on the next one), each written with its true time. Every few
// steps the ranks agree on what the wall clock and signals ask for: a progress line, a
// checkpoint, or a stop (checkpoint, then return).
void Simulation::time_loop() {
  const SplittingParameters& splitting = fiber_parameters_.splitting;
  const double dt = splitting.dt_splitting;
  loop_.steps = static_cast<long>(std::ceil(run_parameters_.end_time / dt - 1e-9));
  auto on_step = [&](double interval, long k) {
    return std::llround(static_cast<double>(k) * interval / dt);
  };
  const double checkpoint_interval = run_parameters_.checkpoint_interval;
  log_->info(fmt::format("fibers: {} splitting, dt_0D {:g} us, dt_1D {:g} us, dt {:g} us, {} steps",
                         splitting.scheme == SplittingParameters::Scheme::strang ? "Strang" : "Godunov",
                         1e3 * splitting.dt_0d, 1e3 * splitting.dt_1d, 1e3 * dt, loop_.steps));
  install_stop_handlers();
  start_wall_ = last_progress_wall_ = last_checkpoint_wall_ = MPI_Wtime();
  start_time_ = fibers_->time();
  const long first_step = loop_.step;
  const bool full_solves = emg_ && emg_->full_solves();
  if (loop_.step == 0) {
    probes_->record(0.0, fibers_->vm());
    if (full_solves) solve_phi_e(0.0);
    sample_electrodes(0);
    write_output(0.0);
  }
  report_progress(false);
  // Steps between the ranks' agreements: about 0.1 s of wall time (rank 0 measures, all follow).
  long agree_every = 1, since_agreement = 0;
  while (loop_.step < loop_.steps) {
    stimulate(fibers_->time() + dt);  // motor-unit firings of the coming step
    fibers_->step();                  // stimulate + react (0D) + diffuse (1D), by the splitting scheme
    const long n = ++loop_.step;
    probes_->record(fibers_->time(), fibers_->vm());
    if (full_solves && n >= on_step(volume_parameters_.dt, loop_.next_solve)) {
      solve_phi_e(fibers_->time());
      while (on_step(volume_parameters_.dt, loop_.next_solve) <= n) ++loop_.next_solve;
    }
    sample_electrodes(n);
    if (n >= on_step(run_parameters_.output_interval, loop_.next_output) || n == loop_.steps) {
      write_output(fibers_->time());
      while (on_step(run_parameters_.output_interval, loop_.next_output) <= n) ++loop_.next_output;
    }
    bool checkpoint_now = false;
    if (checkpoint_interval > 0 && n >= on_step(checkpoint_interval, loop_.next_checkpoint)) {
      while (on_step(checkpoint_interval, loop_.next_checkpoint) <= n) ++loop_.next_checkpoint;
      checkpoint_now = n < loop_.steps;  // the end writes everything anyway
    }
    if (++since_agreement >= agree_every || n == loop_.steps) {
      since_agreement = 0;
      const double now = MPI_Wtime();
      // [0] a stop signal on any rank, [1] a progress line due, [2] a wall-clock checkpoint due,
      // [3] the steps until the next agreement (rank 0's clock decides the last three).
      long want[4] = {static_cast<long>(stop_request), 0, 0, 0};
      if (rank_ == 0) {
        want[1] = (now - last_progress_wall_) * 1e3 >= run_parameters_.progress_interval;
        want[2] = run_parameters_.checkpoint_wall_interval > 0 &&
                  (now - last_checkpoint_wall_) * 1e3 >= run_parameters_.checkpoint_wall_interval;
        const double step_wall = (now - start_wall_) / static_cast<double>(std::max(1L, n - first_step));
        want[3] = std::clamp<long>(std::lround(0.1 / std::max(step_wall, 1e-9)), 1, 10000);
      }
      MPI_Allreduce(MPI_IN_PLACE, want, 4, MPI_LONG, MPI_MAX, comm_);
      agree_every = want[3];
      if (want[1] && n < loop_.steps) report_progress(false);
      if (want[0] && n < loop_.steps) {
        stop_signal_ = static_cast<int>(want[0]);
        fibers_->check_blowup();
        return;  // run() writes the checkpoint
      }
      checkpoint_now = checkpoint_now || (want[2] && n < loop_.steps);
    }
    if (checkpoint_now) {
      fibers_->check_blowup();  // never save a state that has blown up
      write_checkpoint();
    }
  }
  fibers_->check_blowup();
  report_progress(true);
}

// One line: simulated time, percent, wall time, ETA, speed and the phase shares so far (rank 0's).
void Simulation::report_progress(bool last) {
  const double t = fibers_->time(),
               end = static_cast<double>(loop_.steps) * fiber_parameters_.splitting.dt_splitting;
  const double wall = MPI_Wtime() - start_wall_;
  last_progress_wall_ = MPI_Wtime();
  const double done = t - start_time_, rate = wall > 0 ? done / wall : 0.0;  // [ms per s]
  const double eta = rate > 0 ? (end - t) / rate : std::numeric_limits<double>::quiet_NaN();
  double total = 0;
  for (const auto& [phase, seconds] : timer_->phases()) total += seconds;
  std::string shares;
  for (const char* phase : {"0D", "1D", "3D", "output"}) {
    shares += fmt::format(" {} {:.0f}%", phase, total > 0 ? 100.0 * timer_->seconds(phase) / total : 0.0);
  }
  if (!last && done <= 0) {
    log_->info(fmt::format("start t = {:g} / {:g} ms ({:.1f} %), {} splitting steps to go", t, end,
                           end > 0 ? 100.0 * t / end : 100.0, loop_.steps - loop_.step));
    return;
  }
  log_->info(
      fmt::format("{} t = {:g} / {:g} ms ({:.1f} %), wall {}, ETA {}, {:.3g} ms simulated per wall-minute;{}",
                  last ? "done" : "progress", t, end, end > 0 ? 100.0 * t / end : 100.0, duration_text(wall),
                  last ? "0s" : duration_text(eta), 60.0 * rate, shares));
}

void Simulation::write_summary(const std::string& state) {
  const std::string& dir = run_parameters_.directory;
  const MeshSizes& m = mesh_->sizes();
  nlohmann::json summary;
  summary["version"] = MUSCLE_EMG_VERSION;
  summary["state"] = state;
  if (fibers_) summary["simulated_until"] = fibers_->time();
  if (stop_signal_ != 0) summary["interrupted_by"] = signal_name(stop_signal_);
  if (!restart_dir_.empty()) summary["restarted_from"] = checkpoint_.at("time");
  summary["scenario_file"] = scenario_.file();
  summary["scenario"] = scenario_.resolved();
  summary["ranks"] = ranks_;
  summary["decomposition"] = {{"px", mesh_->decomposition().px},
                              {"py", mesh_->decomposition().py},
                              {"pz", mesh_->decomposition().pz}};
  // The fiber grid as run (a mesh file's counts, not the fibers.* keys the scenario echo holds).
  summary["fibers"] = {{"count_x", m.fibers_x}, {"count_y", m.fibers_y}, {"nodes", m.fiber_nodes}};
  summary["dofs"] = {{"fiber_nodes", m.fiber_grid_nodes()},
                     {"0D", 4 * m.fiber_grid_nodes()},
                     {"1D", m.fiber_grid_nodes()},
                     {"3D", m.volume_nodes()}};
  summary["phase_seconds"] = phase_summary(*timer_, comm_);
  if (emg_) {
    const ExtracellularPotential& potential = emg_->potential;
    summary["solver_iterations"] = {
        {"potential_flow", emg_->flow.iterations()},
        {"phi_e",
         {{"solves", potential.solves()},
          {"total", potential.total_iterations()},
          {"mean", potential.solves() ? static_cast<double>(potential.total_iterations()) /
                                            static_cast<double>(potential.solves())
                                      : 0.0}}}};
    summary["emg"] = emg_->summary();
  }
  summary["peak_memory_bytes"] = reduce_stats(peak_memory_bytes(), comm_);
  if (fibers_) {
    const bool cg = fiber_parameters_.diffusion.solver == MonodomainParameters::Solver::petsc_cg;
    summary["fiber"] = {{"solver", cg ? "petsc_cg" : "thomas"},
                        {"splitting_steps", fibers_->steps()},
                        {"iterations_last_1d_solve", fibers_->diffusion().last_iterations()},
                        {"bytes_per_node", fibers_->bytes_per_node()}};
  }
  write_json(dir + "/summary.json", summary, comm_);
  for (const auto& [phase, stats] : summary["phase_seconds"].items()) {
    log_->info(fmt::format("time {:8s} {:9.3f} s (max over ranks)", phase, stats["max"].get<double>()));
  }
  if (summary.contains("solver_iterations")) {
    log_->info(fmt::format(
        "3D: {} phi_e solves, {:.1f} GMRES iterations each on average; {} electrode samples",
        summary["solver_iterations"]["phi_e"]["solves"].get<long>(),
        summary["solver_iterations"]["phi_e"]["mean"].get<double>(), summary["emg"]["samples"].get<long>()));
  }
}

void Simulation::finish() {
  const bool wrote_fibers = fibers_out_ != nullptr, wrote_volume = volume_out_ != nullptr;
  {
    auto scope = timer_->scope("output");
    probes_->flush();
    fibers_out_.reset();
    volume_out_.reset();
    if (emg_) emg_->close();
  }
  write_summary("completed");
  // Say when nothing happened (over the whole run: a restart continues the checkpoint's record;
  // a checkpoint written without one leaves the answer unknown).
  if (restart_dir_.empty() || loop_.firing_recorded) {
    const std::string quiet = nothing_fired_warning(fibers_->firing(), stimulus_setup(), motor_units_.get());
    if (!quiet.empty()) log_->info(quiet);
  } else {
    log_->info("the checkpoint resumed from has no firing record: whether any fiber fired is not checked");
  }
  // The files this run wrote, not those a run may write.
  std::string grids;
  if (wrote_fibers) grids += "fibers.xdmf";
  if (wrote_volume) grids += std::string(grids.empty() ? "" : ", ") + "volume.xdmf";
  std::string written;
  if (!grids.empty()) written = grids + " (scripts/view.py draws them; ParaView: Xdmf3 Reader T)";
  if (emg_ && emg_->has_electrodes())
    written += std::string(written.empty() ? "" : ", ") + "emg.h5 (scripts/plot_emg.py draws it)";
  if (written.empty()) written = "no fields (output.fibers and output.volume off) and no electrodes";
  log_->info(fmt::format("output in {}: {}", run_parameters_.directory, written));
}

}  // namespace muscle_emg
