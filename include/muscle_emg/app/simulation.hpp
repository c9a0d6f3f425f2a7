#pragma once
/// @file
/// The simulation: reads and validates the scenario, builds the mesh and the solvers, and
/// runs the time loop, whose phases are named after what they do.

#include <mpi.h>

#include <functional>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "muscle_emg/app/command_line.hpp"
#include "muscle_emg/cell/cell_model.hpp"
#include "muscle_emg/cell/cell_model_keys.hpp"
#include "muscle_emg/fiber/monodomain_1d.hpp"
#include "muscle_emg/fiber/operator_splitting.hpp"
#include "muscle_emg/fiber/stimulation.hpp"
#include "muscle_emg/io/fiber_probes.hpp"
#include "muscle_emg/io/grid_series.hpp"
#include "muscle_emg/io/output_lock.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/motor/motor_unit_stimulation.hpp"
#include "muscle_emg/motor/motor_units.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"

namespace muscle_emg {

/// The fiber model (0D cells, 1D diffusion, splitting, stimuli, probes), read and checked
/// with the scenario.
struct FiberModelParameters {
  CellModel cell;  ///< cell.model and its parameters
  CellIntegratorParameters integrator;
  MonodomainParameters diffusion;
  SplittingParameters splitting;
  StimuliParameters stimuli;
  ProbeParameters probes;

  /// Reads the keys each part declares (cell., fiber.); located InputErrors for bad input
  /// (among them cell.integrator: cvode, which integrates single cells only, --single-cell).
  static FiberModelParameters from(const ScenarioView& scenario, const MeshParameters& mesh);
};

/// Run control: how long, how often to write, and where.
struct RunParameters {
  double end_time = 1.0;         ///< [ms]
  double output_interval = 0.1;  ///< [ms]
  std::string directory = "output";
  bool write_fibers = true;
  bool write_volume = true;
  /// The states written into fibers.h5 (output.states, or all of them with output.gates: true),
  /// as indices of the cell model's states; Vm by default.
  std::vector<int> output_states;
  double checkpoint_interval = 0.0;       ///< simulated time between checkpoints [ms], 0: none
  double checkpoint_wall_interval = 0.0;  ///< wall time between checkpoints [ms], 0: none
  double progress_interval = 10000.0;     ///< wall time between progress lines [ms]

  static void declare(ParameterRegistry& registry);
  /// `cell`: the scenario's cell model (make_cell_model), whose states output.states names.
  static RunParameters from(const ScenarioView& scenario, const CellModel& cell);
};

class EmgPhase;
class ForcePhase;
class MotorUnitStimulation;
class RunLog;

/// The time loop's counters: everything besides the distributed states that says where a run
/// is (what a checkpoint records beside the fiber states, phi_e and the outputs).
struct LoopState {
  long step = 0;                    ///< splitting steps taken
  long steps = 0;                   ///< splitting steps of the whole run
  long next_output = 1;             ///< index of the next output time (k output.interval)
  long next_solve = 1;              ///< index of the next phi_e solve time (k volume.dt)
  long outputs_written = 0;         ///< output steps written (fibers.h5 and emg flushes)
  bool solved_since_write = false;  ///< a phi_e solve not yet in volume.h5
  long next_checkpoint = 1;         ///< index of the next checkpoint time (k checkpoint.interval)
  /// Which fiber ends passed the firing threshold before the checkpoint (for the warning that
  /// nothing fired); `firing_recorded` is false for a checkpoint written without it.
  FiringRecord firing;
  bool firing_recorded = false;

  nlohmann::json to_json() const;
  static LoopState from_json(const nlohmann::json& j);
};

/// A run: the scenario, and the parts built from it (mesh, motor units, fibers, the 3D EMG
/// phase, outputs, probes) owned here, built in named phases by run().
class Simulation {
 public:
  /// Exit status of a run stopped by SIGTERM, SIGUSR1, SIGHUP or SIGINT after writing its checkpoint
  /// (or before its first step, with summary.json saying so)
  /// (EX_TEMPFAIL: try again, with --restart).
  static constexpr int interrupted_status = 75;

  /// Collective. Loads and validates the scenario (throws InputError), plans the decomposition,
  /// checks the output directory (an earlier run there needs --overwrite or --restart) and, with
  /// --restart, that the checkpoint there was written by the same physics and discretization.
  /// Takes the output directory's lock (creating the directory); writes nothing else, and a
  /// refusal removes the lock and the folders it created.
  Simulation(const CommandLine& command_line, MPI_Comm comm);
  ~Simulation();

  /// Rank 0 prints the decomposition, DOF counts and a memory estimate per rank.
  void report_dry_run(std::ostream& out) const;
  /// Collective. Builds the solvers, runs the time loop, writes the output directory. Returns
  /// the exit status: 0, or interrupted_status when a signal stopped the run at a checkpoint.
  /// A runtime failure on one rank ends the whole job (MPI_Abort) with one message; one that all
  /// ranks meet together (a blow-up) flushes what was written, reports once and throws.
  int run();

 private:
  // The phases of run(), in order; each builds the parts it names.
  void open_output();
  void build_mesh();
  void build_motor_units();
  void build_fibers();
  void build_emg();
  void build_force();
  void open_series();
  void time_loop();
  void finish();
  /// The stimuli and the fiber model, for the warnings that nothing will fire / nothing fired.
  StimulusSetup stimulus_setup() const;

  // Checkpoint/restart and what a stopped run leaves.
  void check_output_directory(const CommandLine& command_line);
  static void check_output_path(const std::string& dir,
                                const std::function<void(const std::string&, const std::string&)>& fail);
  static nlohmann::json read_summary(const std::string& dir, MPI_Comm comm);
  void check_checkpoint_scenario(const nlohmann::json& saved_scenario, const std::string& source) const;
  void check_restart_end_time() const;
  void check_checkpoint_format() const;
  void check_checkpoint_outputs() const;
  int stop_before_first_step(const std::string& phase);
  void remove_files_of_refused_run();
  void check_checkpoint_cell_model() const;
  void read_checkpoint_loop();
  void restore_checkpoint();
  void write_checkpoint();
  void flush_outputs();
  void write_summary(const std::string& state);
  void report_progress(bool last);

  // Parts of the time loop.
  void stimulate(double t_next);
  void solve_phi_e(double t);
  void sample_electrodes(long n);
  void write_output(double t);

  MPI_Comm comm_;
  std::unique_ptr<OutputLock> lock_;  // one run per output directory; released after every part below
  Scenario scenario_;
  MeshParameters mesh_parameters_;
  RunParameters run_parameters_;
  FiberModelParameters fiber_parameters_;
  VolumeParameters volume_parameters_;
  ElectrodeParameters electrode_parameters_;
  MotorUnitParameters motor_parameters_;
  FiberOutputStride fiber_stride_;  // output.fiber_stride, output.node_stride
  int ranks_ = 1;
  int rank_ = 0;
  bool overwrite_ = false;              // --overwrite: clear the earlier run's files first
  bool restarted_afresh_ = false;       // --restart of a run stopped before its first step
  std::set<std::string> files_before_;  // rank 0: the directory's entries before this run wrote
  std::string restart_dir_;             // --restart DIR, empty for a new run
  std::string overrides_text_;          // " --set k=v ..." as given, for the resume line
  nlohmann::json checkpoint_;           // the record of the checkpoint resumed from
  double start_wall_ = 0.0;             // MPI_Wtime at the start of the time loop [s]
  double start_time_ = 0.0;             // simulated time at the start of the time loop [ms]
  double last_progress_wall_ = 0.0;     // [s]
  double last_checkpoint_wall_ = 0.0;
  int stop_signal_ = 0;  // the signal that stopped the run, 0 when none
  Decomposition decomposition_;
  double mesh_check_seconds_ = 0.0;  // MuscleMesh::validate in the constructor [s]

  // The run's parts, built by run()'s phases (null until then, or when switched off).
  std::unique_ptr<PhaseTimer> timer_;
  std::unique_ptr<RunLog> log_;
  std::unique_ptr<MuscleMesh> mesh_;
  std::unique_ptr<MotorUnits> motor_units_;
  std::unique_ptr<Stimulation> stimulation_;
  std::unique_ptr<OperatorSplitting> fibers_;
  std::unique_ptr<MotorUnitStimulation> motor_stimulation_;
  std::unique_ptr<FiberProbes> probes_;
  std::unique_ptr<EmgPhase> emg_;
  std::unique_ptr<ForcePhase> force_;  // force.h5, when the cell model has a stress output
  std::unique_ptr<GridSeries> fibers_out_, volume_out_;
  LoopState loop_;
};

}  // namespace muscle_emg
