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
  MPI_Comm comm_;
  CommandLine command_line_;
  Scenario scenario_;
  MeshParameters mesh_parameters_;
  RunParameters run_parameters_;
  FiberModelParameters fiber_parameters_;
  VolumeParameters volume_parameters_;
  ElectrodeParameters electrode_parameters_;
  MotorUnitParameters motor_parameters_;
  int ranks_ = 1;
  Decomposition decomposition_;
  double mesh_check_seconds_ = 0.0;  // MuscleMesh::validate in the constructor [s]
};

}  // namespace muscle_emg
