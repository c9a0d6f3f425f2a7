#include "muscle_emg/app/simulation.hpp"

#include <petscsys.h>
#include <unistd.h>

#include <fmt/format.h>
#include <climits>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>

#include "muscle_emg/app/emg_phase.hpp"
#include "muscle_emg/app/force_phase.hpp"
#include "muscle_emg/app/job_estimate.hpp"
#include "muscle_emg/app/scenario_keys.hpp"
#include "muscle_emg/io/checkpoint.hpp"
#include "muscle_emg/io/emg_file.hpp"
#include "muscle_emg/io/grid_series.hpp"
#include "muscle_emg/io/hdf5_file.hpp"
#include "muscle_emg/io/motor_unit_record.hpp"
#include "muscle_emg/io/output_lock.hpp"
#include "muscle_emg/io/run_report.hpp"
#include "muscle_emg/motor/motor_unit_stimulation.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/util/file_paths.hpp"
#include "muscle_emg/util/phase_timer.hpp"
#include "muscle_emg/util/stop_signals.hpp"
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
  r.strings("output.states", {"Vm"},
            "The cell model's states written into fibers.h5: Vm, state names (component/variable, or the "
            "variable alone where unique, e.g. m, h, n of Hodgkin-Huxley), or all; each costs 8 B per fiber "
            "node and output step (the dry run says how much).");
  r.boolean(
      "output.gates", false,
      "Deprecated: true writes every state of the cell model (as output.states: [all]; for Hodgkin-Huxley "
      "Vm, m, h, n); not together with output.states.");
  r.real("checkpoint.interval", Dimension::time, 0.0, Range::non_negative(3.6e6),
         "Simulated time between checkpoints (DIR/checkpoint.h5, each replacing the last); 0: only when a "
         "signal (SIGTERM, SIGUSR1, SIGHUP, SIGINT) stops the run. At most 1 h, the longest "
         "simulation.end_time, and "
         "at most 10^4 checkpoints per run (each writes every fiber's state).");
  r.real("checkpoint.wall_interval", Dimension::time, 0.0, Range::non_negative(8.64e7),
         "Wall-clock time between checkpoints, e.g. 1800 s; 0: none. At most a day, longer than batch jobs "
         "run.");
  r.real("progress.interval", Dimension::time, 10000.0, Range::positive(8.64e7),
         "Wall-clock time between progress lines (simulated time, percent, wall time, ETA, phase shares); at "
         "most a day.");
}

RunParameters RunParameters::from(const ScenarioView& s, const CellModel& cell) {
  RunParameters p;
  p.end_time = s.real("simulation.end_time");
  p.output_interval = s.real("output.interval");
  p.directory = s.string("output.directory");
  p.write_fibers = s.boolean("output.fibers");
  p.write_volume = s.boolean("output.volume");
  p.output_states = output_state_indices(s, "output.states", cell);
  if (s.boolean("output.gates")) {
    if (s.given("output.states"))
      s.fail("output.gates", "given together with output.states",
             "output.states alone (output.gates: true is output.states: [all])");
    p.output_states.clear();
    for (int i = 0; i < cell.state_count(); ++i) p.output_states.push_back(i);
  }
  p.checkpoint_interval = s.real("checkpoint.interval");
  p.checkpoint_wall_interval = s.real("checkpoint.wall_interval");
  p.progress_interval = s.real("progress.interval");
  if (p.directory.empty()) s.fail("output.directory", "empty directory name", "a path");
  return p;
}

FiberModelParameters FiberModelParameters::from(const ScenarioView& s, const MeshParameters& mesh) {
  CellModel cell = make_cell_model(s);
  ProbeParameters probes = ProbeParameters::from(s, mesh.fibers_x, mesh.fibers_y, cell);
  return {std::move(cell),
          CellIntegratorParameters::from(s),
          MonodomainParameters::from(s),
          SplittingParameters::from(s),
          StimuliParameters::from(s, mesh.fibers_x, mesh.fibers_y),
          std::move(probes)};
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

// What a checkpoint says about the model its fiber states belong to.
nlohmann::json cell_model_record(const CellModel& cell) {
  std::vector<std::string> states;
  for (int i = 0; i < cell.state_count(); ++i) states.push_back(cell.state_name(i));
  return {{"name", cell.name()}, {"source_hash", cell.source_hash()}, {"states", states}};
}

// Rank 0's answer, on every rank. Collective.
bool rank0_says(MPI_Comm comm, const std::function<bool()>& question) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  int answer = rank == 0 && question() ? 1 : 0;
  MPI_Bcast(&answer, 1, MPI_INT, 0, comm);
  return answer != 0;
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
      run_parameters_(RunParameters::from(scenario_, make_cell_model(scenario_))),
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
  if (!command_line.dry_run && !command_line.single_cell) check_output_directory(command_line);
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
  if (rank_ == 0 && restart_dir_.empty() && !command_line.single_cell) {
    std::vector<TriedStimulus> tried;
    const StimuliParameters& stimuli = fiber_parameters_.stimuli;
    for (std::size_t n = 0; n < stimuli.stimuli.size(); ++n)
      tried.push_back({"fiber.stimuli[" + std::to_string(n) + "]", stimuli.stimuli[n].protocol,
                       stimuli.stimuli[n].position});
    // Motor units stimulate at their fibers' junctions, in the innervation zone inside the fiber.
    if (motor_parameters_.enabled) tried.push_back({"motor_units.stimulus", motor_parameters_.stimulus, 0.5});
    for (const std::string& w : stimulus_warnings(stimulus_setup().fiber, tried)) std::cerr << w << '\n';
  }
}

StimulusSetup Simulation::stimulus_setup() const {
  const CellModel& cell = fiber_parameters_.cell;
  const bool hh = cell.name() == "hodgkin_huxley_1952";
  ExcitabilitySetup fiber{cell,
                          fiber_parameters_.diffusion,
                          fiber_parameters_.splitting,
                          mesh_parameters_.geometry.length / mesh_parameters_.fiber_elements,
                          mesh_parameters_.geometry.length,
                          hh || !cell.has_temperature()
                              ? std::string("cell.temperature")
                              : "cell.parameters." + cell.parameter_name(cell.temperature_parameter())};
  return {std::move(fiber), fiber_parameters_.stimuli, motor_parameters_, run_parameters_.end_time};
}

Simulation::~Simulation() = default;

void Simulation::report_dry_run(std::ostream& out) const {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) report_job_estimate(out, scenario_, mesh_parameters_, decomposition_);
}

// The longest name a run writes into its output directory ("checkpoint.h5.tmp") and a margin.
constexpr std::size_t longest_output_name = 32;

void Simulation::check_output_directory(const CommandLine& command_line) {
  namespace fs = std::filesystem;
  const std::string& dir = run_parameters_.directory;
  auto fail = [&](const std::string& what, const std::string& expected) {
    if (!command_line.restart_dir.empty())
      throw InputError("--restart " + shown_path(dir) + ": " + what + " (expected " + expected + ")");
    if (!command_line.output_dir.empty())
      throw InputError("--output " + shown_path(dir) + ": " + what + " (expected " + expected + ")");
    scenario_.fail("output.directory", shown_path(dir) + ": " + what, expected);
  };
  check_output_path(dir, fail);
  // One run per directory: the lock comes before any other look at what the directory holds, so
  // that an --overwrite or --restart of a run still writing there is refused, not obeyed.
  const std::string holder = "muscle-emg " + shell_quoted(scenario_.file()) + overrides_text_ +
                             (restart_dir_.empty() ? " --output " : " --restart ") + shell_quoted(dir);
  lock_ = OutputLock::acquire(dir, holder, comm_, fail);
  const nlohmann::json summary = read_summary(dir, comm_);
  const bool stopped_early = summary.is_object() && summary.value("state", "") == "interrupted" &&
                             summary.value("stopped_before_first_step", false);
  if (!restart_dir_.empty()) {
    if (stopped_early && !rank0_says(comm_, [&] { return Checkpoint::exists(dir); })) {
      // Stopped before its first step (nothing computed, no checkpoint): the restart that a
      // resume job asks for starts the run afresh, with the scenario it started with.
      if (summary.contains("scenario"))
        check_checkpoint_scenario(summary.at("scenario"), dir + "/summary.json");
      restart_dir_.clear();
      overwrite_ = true;
      restarted_afresh_ = true;
      return;
    }
    checkpoint_ = Checkpoint::read_record(dir, comm_);
    check_checkpoint_format();
    check_checkpoint_scenario(checkpoint_.at("scenario"), "the checkpoint in " + restart_dir_);
    check_checkpoint_cell_model();
    check_restart_end_time();
    if (summary.is_object() && summary.value("state", "") == "completed" &&
        summary.contains("simulated_until")) {
      // A finished run's files never change: only a longer simulation.end_time continues it.
      const double done = summary.at("simulated_until").get<double>();
      if (run_parameters_.end_time <= done + 0.5 * fiber_parameters_.splitting.dt_splitting) {
        scenario_.fail(
            "simulation.end_time",
            fmt::format("the run in {} is complete (t = {:g} ms, summary.json); a restart would only "
                        "rewrite its files",
                        shown_path(dir), done),
            fmt::format("an end time beyond {:g} ms to extend it, or --overwrite to run it anew", done));
      }
    }
    read_checkpoint_loop();
    check_checkpoint_outputs();
    return;
  }
  if (overwrite_ || !fs::is_directory(dir)) return;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string n = entry.path().filename().string();
    if (n == "run.log" || n == "summary.json" || n == Checkpoint::file_name || n == "fibers.h5" ||
        n == "emg.h5") {
      if (stopped_early) {
        fail("holds a run stopped before its first step (summary.json: nothing computed)",
             "a new directory; or --restart " + dir + " to start that run afresh, or --overwrite");
      }
      fail("holds an earlier run (" + n + ")",
           "a new directory; or --overwrite to replace that run, or --restart " + dir + " to continue it");
    }
  }
}

// Rank 0 reads DIR/summary.json; every rank gets it (null when it is missing or not JSON).
nlohmann::json Simulation::read_summary(const std::string& dir, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string text;
  if (rank == 0) {
    std::ifstream in(dir + "/summary.json");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  unsigned long size = text.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG, 0, comm);
  text.resize(size);
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, 0, comm);
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  return j.is_discarded() ? nlohmann::json() : j;
}

// What can be known of an output path before anything is created: its length, its components,
// and what it is when it exists. Creating it and writing into it is tried by the lock.
void Simulation::check_output_path(const std::string& dir,
                                   const std::function<void(const std::string&, const std::string&)>& fail) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string absolute = fs::absolute(dir, ec).string();
  if (absolute.size() + longest_output_name >= PATH_MAX) {
    fail(fmt::format("the path is {} characters long (absolute)", absolute.size()),
         fmt::format("at most {} characters, so that its files' names fit in PATH_MAX = {}",
                     PATH_MAX - 1 - longest_output_name, PATH_MAX));
  }
  for (const auto& part : fs::path(dir)) {
    if (part.string().size() > NAME_MAX) {
      fail(fmt::format("a folder name of {} characters", part.string().size()),
           fmt::format("folder names of at most NAME_MAX = {} characters", NAME_MAX));
    }
  }
  // Every output file's path as passed to MPI-IO: the directory and its longest file name.
  if (const std::string why = mpi_io_path_problem(dir + "/" + Checkpoint::file_name + ".tmp"); !why.empty()) {
    fail("the path is too long: its files' paths (DIR/checkpoint.h5.tmp) would have " + why,
         fmt::format("a directory path of at most {} characters as written (a shorter relative path, or a "
                     "symbolic link, will do)",
                     mpi_io_path_max - 18));
  }
  const fs::file_status link = fs::symlink_status(dir, ec);
  if (fs::is_symlink(link) && !fs::exists(dir, ec))
    fail("is a dangling symbolic link", "a directory or a new path");
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    fail("is not a directory", "a directory or a new path");
  if (fs::is_directory(dir, ec) && access(dir.c_str(), W_OK | X_OK) != 0)
    fail("is not writable by this user", "a directory this user may write into");
}

void Simulation::check_checkpoint_scenario(const nlohmann::json& saved_scenario,
                                           const std::string& source) const {
  std::map<std::string, nlohmann::json> saved, now;
  flatten(saved_scenario, "", saved);
  flatten(scenario_.resolved(), "", now);
  for (const auto& [key, value] : now) {
    if (output_only_key(key)) continue;
    const auto it = saved.find(key);
    if (it == saved.end() || it->second != value) {
      scenario_.fail(key,
                     "differs from " + source + " (" +
                         (it == saved.end() ? std::string("not set there") : it->second.dump()) + " there, " +
                         value.dump() + " here)",
                     "the value the run started with: only output.* (but for its strides, which shape "
                     "fibers.h5), checkpoint.*, progress.* and simulation.end_time may change on a restart");
    }
  }
  for (const auto& [key, value] : saved) {
    if (!output_only_key(key) && now.find(key) == now.end()) {
      throw InputError(scenario_.file() + ": " + key + ": set to " + value.dump() + " in " + source +
                       " but not here (expected the scenario the run started with)");
    }
  }
}

void Simulation::check_restart_end_time() const {
  const double t = checkpoint_.at("time").get<double>();
  if (run_parameters_.end_time <= t + 1e-12) {
    scenario_.fail("simulation.end_time", fmt::format("the checkpoint is at t = {:g} ms already", t),
                   "an end time after the checkpoint's");
  }
}

// The checkpoint's cell model (name, source hash, states) must be this run's: the states are read by
// name, and another model's (or another version's) states would not continue the same physics.
// A checkpoint from before the record names its model was written by the built-in HH kernel.
void Simulation::check_checkpoint_cell_model() const {
  const CellModel& cell = fiber_parameters_.cell;
  const nlohmann::json now = cell_model_record(cell);
  const nlohmann::json saved =
      checkpoint_.value("cell_model", nlohmann::json{{"name", "hodgkin_huxley_1952"}});
  const bool same = saved.value("name", "") == cell.name() &&
                    (!saved.contains("source_hash") || saved.at("source_hash") == now.at("source_hash")) &&
                    (!saved.contains("states") || saved.at("states") == now.at("states"));
  if (!same) {
    scenario_.fail(
        "cell.model",
        fmt::format("the checkpoint in {} holds the states of the cell model {} (source {}), this run's "
                    "is {} (source {})",
                    restart_dir_, saved.value("name", "?"), saved.value("source_hash", "?"), cell.name(),
                    cell.source_hash()),
        "the model (and model version) the run started with");
  }
}

// The record's format, and counters that can be: time = steps x dt, within the run.
void Simulation::check_checkpoint_format() const {
  const std::string where =
      "--restart: " + shown_path(run_parameters_.directory) + "/" + Checkpoint::file_name;
  const nlohmann::json& format = checkpoint_.at("format");
  if (!format.is_number_integer() || format.get<long>() != 1) {
    throw InputError(where + ": the checkpoint's record has format " + format.dump() +
                     " (expected format 1, which this build writes and reads)");
  }
  for (const char* key : {"scenario", "time", "loop", "outputs"}) {
    if (!checkpoint_.contains(key))
      throw InputError(where + ": the checkpoint's record has no '" + key + "' (expected a complete record)");
  }
  if (!checkpoint_.at("time").is_number() || !std::isfinite(checkpoint_.at("time").get<double>()) ||
      checkpoint_.at("time").get<double>() < 0) {
    throw InputError(where + ": the checkpoint's time " + checkpoint_.at("time").dump() +
                     " is not a time (expected a finite time >= 0 ms)");
  }
}

// Every output the checkpoint continues is there and holds at least what the record counts (a
// restart cuts each back to that count: a file missing or shorter would be cut into or recreated
// half, ending in MPI_Abort). Rank 0 looks; every rank gets its verdict. Touches nothing.
void Simulation::check_checkpoint_outputs() const {
  const std::string& dir = run_parameters_.directory;
  const std::string where = "--restart: " + shown_path(dir) + "/" + Checkpoint::file_name;
  std::string problem;
  if (rank_ == 0) {
    const double dt = fiber_parameters_.splitting.dt_splitting, t = checkpoint_.at("time").get<double>();
    if (loop_.step < 0 || loop_.step > loop_.steps ||
        std::abs(static_cast<double>(loop_.step) * dt - t) > 1e-6 * dt + 1e-9) {
      problem = fmt::format(
          "{}: its counters do not fit this scenario: step {} of {} at t = {:g} ms with dt {:g} us "
          "(expected step x dt = t, step <= steps)",
          where, loop_.step, loop_.steps, t, 1e3 * dt);
    }
    const nlohmann::json& outputs = checkpoint_.at("outputs");
    for (const auto& [name, count] : outputs.items()) {
      if (!problem.empty()) break;
      if (!count.is_number_integer() || count.get<long>() < 0) {
        problem = where + ": outputs." + name + " is " + count.dump() + " (expected a count >= 0)";
        break;
      }
      if (count.get<long>() == 0) continue;
      const std::string file = dir + "/" + name + ".h5";
      const long held = Hdf5File::series_length(file, "/time");
      if (held < 0) {
        problem = fmt::format(
            "{}: the checkpoint continues {} ({} steps), which is missing or unreadable (expected "
            "the files of the run the checkpoint belongs to; --overwrite runs it anew)",
            where, shown_path(file), count.get<long>());
      } else if (held < count.get<long>()) {
        problem = fmt::format(
            "{}: the checkpoint counts {} steps of {}, which holds {} (expected a file of the run "
            "the checkpoint belongs to, at least as long)",
            where, count.get<long>(), shown_path(file), held);
      }
    }
  }
  unsigned long size = problem.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG, 0, comm_);
  problem.resize(size);
  MPI_Bcast(problem.data(), static_cast<int>(size), MPI_CHAR, 0, comm_);
  if (!problem.empty()) throw InputError(problem);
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
  // The start-up phases, in order. A stop signal is agreed on between two of them: it ends the
  // run before its first step (one message, status 75), in a state a restart continues.
  using Phase = void (Simulation::*)();
  const std::pair<const char*, Phase> start_up[] = {{"start", &Simulation::open_output},
                                                    {"mesh", &Simulation::build_mesh},
                                                    {"motor_units", &Simulation::build_motor_units},
                                                    {"fibers", &Simulation::build_fibers},
                                                    {"emg", &Simulation::build_emg},
                                                    {"force", &Simulation::build_force},
                                                    {"series", &Simulation::open_series}};
  try {
    for (const auto& [name, phase] : start_up) {
      if ((stop_signal_ = agree_on_stop(name, comm_)) != 0) return stop_before_first_step(name);
      (this->*phase)();
    }
    if (!restart_dir_.empty()) restore_checkpoint();
    if ((stop_signal_ = agree_on_stop("loop", comm_)) != 0) return stop_before_first_step("loop");
    time_loop();
  } catch (const CollectiveError& e) {
    // Every rank met it at the same point (e.g. a blow-up): keep what was computed up to it.
    flush_outputs();
    write_summary("failed");
    throw;
  } catch (const InputError&) {
    remove_files_of_refused_run();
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
    const StopDeferred deferred;  // a second signal must not cut the checkpoint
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

// A stop before the first step: nothing was computed. A new run leaves summary.json saying so
// (a --restart then starts it afresh, as the resume job of scripts/submit asks); a restart's
// checkpoint and the files it continues are as they were at the stop (each output already cut
// back to the checkpoint's count, which the next restart does again).
int Simulation::stop_before_first_step(const std::string& phase) {
  const StopDeferred deferred;
  const std::string& dir = run_parameters_.directory;
  const bool restarting = !restart_dir_.empty();
  if (!log_) log_ = std::make_unique<RunLog>(comm_);  // prints on rank 0 (no run.log yet)
  if (!restarting) {
    nlohmann::json summary = {{"version", MUSCLE_EMG_VERSION},
                              {"state", "interrupted"},
                              {"stopped_before_first_step", true},
                              {"stopped_in", phase},
                              {"interrupted_by", signal_name(stop_signal_)},
                              {"scenario_file", scenario_.file()},
                              {"scenario", scenario_.resolved()},
                              {"ranks", ranks_}};
    write_json(dir + "/summary.json", summary, comm_);
  }
  const std::string resume = fmt::format("muscle-emg {}{} --restart {}", shell_quoted(scenario_.file()),
                                         overrides_text_, shell_quoted(dir));
  if (restarting) {
    log_->info(
        fmt::format("interrupted by {} during the restart's start-up ({}), before its first step: the "
                    "checkpoint at t = {:g} ms is unchanged; resume with: {}",
                    signal_name(stop_signal_), phase, checkpoint_.at("time").get<double>(), resume));
  } else {
    log_->info(
        fmt::format("interrupted by {} during start-up ({}), before the first step: nothing computed; "
                    "resume with: {} (starts the run afresh)",
                    signal_name(stop_signal_), phase, resume));
  }
  return interrupted_status;
}

// An input error met after the output was opened (a firing-time file, electrodes): a new run
// removes what it wrote, so that the next try needs no --overwrite. A restart leaves the files.
void Simulation::remove_files_of_refused_run() {
  if (!restart_dir_.empty() || rank_ != 0) return;
  log_.reset();
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(run_parameters_.directory, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && run_file(entry.path()) && files_before_.count(name) == 0)
      std::filesystem::remove(entry.path(), ec);
  }
}

void Simulation::open_output() {
  timer_ = std::make_unique<PhaseTimer>();
  log_ = std::make_unique<RunLog>(comm_);
  auto scope = timer_->scope("init");
  const std::string& dir = run_parameters_.directory;
  if (rank_ == 0) {
    std::filesystem::create_directories(dir);
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
      if (!overwrite_ || !run_file(entry.path())) files_before_.insert(entry.path().filename().string());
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
  if (restarted_afresh_) {
    log_->info("the run in " + dir + " was stopped before its first step (summary.json): starting it afresh");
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
                                                *stimulation_, timer_.get(), fiber_parameters_.integrator);
  if (motor_units_) motor_stimulation_ = std::make_unique<MotorUnitStimulation>(*motor_units_, *stimulation_);
  const long probe_samples = restart_dir_.empty() ? -1 : checkpoint_.at("outputs").at("probes").get<long>();
  probes_ = std::make_unique<FiberProbes>(fiber_parameters_.probes, fiber_parameters_.cell, mesh_->fiber_dm(),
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
    emg_->enable_per_unit(std::move(bucket), pool.count(), fiber_parameters_.cell.rest_vm());
  }
  log_->info(emg_->describe());
}

// force.h5 when the cell model has a stress output (e.g. shorten_2007_slow_twitch's
// razumova/stress): sampled with the electrodes, or at the output steps when there are none.
void Simulation::build_force() {
  if (ForcePhase::stress_output(fiber_parameters_.cell) < 0) return;
  const long samples = restart_dir_.empty() ? -1 : checkpoint_.at("outputs").value("force", 0L);
  force_ = std::make_unique<ForcePhase>(*mesh_, motor_units_ ? &motor_units_->pool() : nullptr, *fibers_,
                                        run_parameters_.directory, comm_, samples);
  log_->info("force.h5: " + force_->source() + " of every fiber node, per motor unit and over the muscle, " +
             (emg_ && emg_->has_electrodes() ? "at every electrode sample" : "at every output step"));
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
  {
    auto scope = timer_->scope("3D");
    emg_->sample(fibers_->vm(), fibers_->time());
  }
  if (force_ && emg_->has_electrodes()) {
    auto scope = timer_->scope("output");
    force_->sample(*fibers_);
  }
}

void Simulation::write_output(double t) {
  auto scope = timer_->scope("output");
  if (force_ && !(emg_ && emg_->has_electrodes())) force_->sample(*fibers_);
  if (fibers_out_) {
    std::vector<GridSeries::Field> fields;
    for (const int s : run_parameters_.output_states)
      fields.push_back({fibers_->cell().field_name(s), fibers_->state(s), 1});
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
    if (force_) force_->flush();
    probes_->flush();
  }
}

// The distributed states a checkpoint holds, by name: fiber_<field name> of each cell state
// (fiber_Vm, and for HH fiber_m, fiber_h, fiber_n).
// (The EMG's lead fields are start-up state, recomputed; without an EmgPhase there is no phi_e.)
static std::vector<std::pair<std::string, Vec>> saved_states(const OperatorSplitting& fibers,
                                                             const EmgPhase* emg) {
  std::vector<std::pair<std::string, Vec>> states;
  for (int s = 0; s < fibers.state_count(); ++s)
    states.emplace_back("fiber_" + fibers.cell().field_name(s), fibers.state(s));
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
  if (force_) force_->flush();
  if (probes_) probes_->flush();
}

void Simulation::write_checkpoint() {
  const StopDeferred deferred;  // a second signal must not cut it
  inject_signal_faults("checkpoint", comm_);
  flush_outputs();  // the counts below are what is on disk
  auto scope = timer_->scope("output");
  nlohmann::json outputs = {{"emg", emg_ ? emg_->written_samples() : 0L},
                            {"probes", probes_->flushed_samples()}};
  if (fibers_out_) outputs["fibers"] = fibers_out_->steps();
  if (force_) outputs["force"] = force_->written_samples();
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
      {"cell_model", cell_model_record(fibers_->cell())},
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
  start_wall_ = last_progress_wall_ = last_checkpoint_wall_ = MPI_Wtime();
  start_time_ = fibers_->time();
  const long first_step = loop_.step;
  const bool full_solves = emg_ && emg_->full_solves();
  if (loop_.step == 0) {
    probes_->record(0.0, fibers_->state_vecs());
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
    probes_->record(fibers_->time(), fibers_->state_vecs());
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
      long want[4] = {static_cast<long>(stop_signal_received()), 0, 0, 0};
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
      // A signal that came during the checkpoint (deferred there) is agreed on at the next step,
      // not only at the next timed agreement, which may lie beyond the end of the run.
      since_agreement = agree_every;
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
                     {"0D", fiber_parameters_.cell.state_count() * m.fiber_grid_nodes()},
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
    if (force_) force_->close();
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
  if (force_) written += std::string(written.empty() ? "" : ", ") + "force.h5 (" + force_->source() + ")";
  if (written.empty()) written = "no fields (output.fibers and output.volume off) and no electrodes";
  log_->info(fmt::format("output in {}: {}", run_parameters_.directory, written));
}

}  // namespace muscle_emg
