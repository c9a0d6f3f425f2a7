#pragma once
/// @file
/// The simulation: reads and validates the scenario, builds the mesh and the solvers, and
/// runs the time loop, whose phases are named after what they do.

#include <mpi.h>

#include <iosfwd>
#include <memory>
#include <string>

#include "muscle_emg/app/command_line.hpp"
#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/fiber/monodomain_1d.hpp"
#include "muscle_emg/fiber/operator_splitting.hpp"
#include "muscle_emg/fiber/stimulation.hpp"
#include "muscle_emg/io/fiber_probes.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/motor/motor_units.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"

namespace muscle_emg {

/// The fiber model (0D cells, 1D diffusion, splitting, stimuli, probes), read and checked
/// with the scenario.
struct FiberModelParameters {
  HodgkinHuxleyParameters cell;
  MonodomainParameters diffusion;
  SplittingParameters splitting;
  StimuliParameters stimuli;
  ProbeParameters probes;

  /// Reads the keys each part declares (cell., fiber.); located InputErrors for bad input.
  static FiberModelParameters from(const ScenarioView& scenario, const MeshParameters& mesh);
};

/// Run control: how long, how often to write, and where.
struct RunParameters {
  double end_time = 1.0;         ///< [ms]
  double output_interval = 0.1;  ///< [ms]
  std::string directory = "output";
  bool write_fibers = true;
  bool write_volume = true;
  bool write_gates = false;  ///< m, h, n into fibers.h5 beside Vm

  static void declare(ParameterRegistry& registry);
  static RunParameters from(const ScenarioView& scenario);
};

class EmgPhase;
class GridSeries;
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
};

/// A run: the scenario, and the parts built from it (mesh, motor units, fibers, the 3D EMG
/// phase, outputs, probes) owned here, built in named phases by run().
class Simulation {
 public:
  /// Collective. Loads and validates the scenario (throws InputError), plans the decomposition.
  /// Creates nothing on disk.
  Simulation(const CommandLine& command_line, MPI_Comm comm);
  ~Simulation();

  /// Rank 0 prints the decomposition, DOF counts and a memory estimate per rank.
  void report_dry_run(std::ostream& out) const;
  /// Collective. Builds the solvers, runs the time loop, writes the output directory.
  void run();

 private:
  // The phases of run(), in order; each builds the parts it names.
  void open_output();
  void build_mesh();
  void build_motor_units();
  void build_fibers();
  void build_emg();
  void open_series();
  void time_loop();
  void finish();

  // Parts of the time loop.
  void stimulate(double t_next);
  void solve_phi_e(double t);
  void sample_electrodes(long n);
  void write_output(double t);

  MPI_Comm comm_;
  Scenario scenario_;
  MeshParameters mesh_parameters_;
  RunParameters run_parameters_;
  FiberModelParameters fiber_parameters_;
  VolumeParameters volume_parameters_;
  ElectrodeParameters electrode_parameters_;
  MotorUnitParameters motor_parameters_;
  int ranks_ = 1;
  int rank_ = 0;
  Decomposition decomposition_;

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
  std::unique_ptr<GridSeries> fibers_out_, volume_out_;
  LoopState loop_;
};

}  // namespace muscle_emg
