#pragma once
/// @file
/// Stimulation of fiber nodes: current pulses and voltage clamps at scheduled times.
///
/// Two users schedule stimuli: the scenario's `fiber.stimuli` list (here) and, later, the motor-unit
/// layer, which fires a motor unit by calling `Stimulation::schedule` for each of its locally owned
/// fibers at that fiber's innervation-zone node. The operator splitting asks the Stimulation,
/// per 0D sub-step, for the stimulus current on its nodes and for the nodes to clamp.
///
/// Protocols:
/// - current pulse: i_stim = amplitude [uA/cm^2] on the node during [start, start + duration);
///   positive current depolarizes (it enters the cell: Cm dVm/dt = -I_ion + i_stim). A 0D step
///   [t0, t1) receives the pulse's mean over the step, so the injected charge does not depend on
///   the step size.
/// - voltage clamp: Vm = amplitude [mV] on the node, set after every sub-step (0D and 1D) that
///   overlaps [start, start + duration) (opendihu clamps 20 mV for 0.01 ms).

#include <petscsys.h>

#include <array>
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "muscle_emg/mesh/muscle_mesh.hpp"

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

struct StimulusProtocol {
  enum class Kind { current, clamp };
  Kind kind = Kind::current;
  double amplitude = 0.0;  ///< current density [uA/cm^2] (current) or clamp potential [mV] (clamp)
  double duration = 0.1;   ///< [ms]
};

/// One `fiber.stimuli` record of the scenario.
struct StimulusSpec {
  std::vector<std::array<PetscInt, 2>> fibers;  ///< (i, j) pairs; empty = every fiber
  std::vector<double> times;                    ///< start times [ms]
  double position = 0.5;                        ///< along the fiber, fraction of its nodes (0.5 = middle)
  PetscInt nodes = 1;                           ///< consecutive nodes centred at `position`
  StimulusProtocol protocol;
};

/// The scenario's stimuli (keys `fiber.stimuli[]...`).
struct StimuliParameters {
  std::vector<StimulusSpec> stimuli;

  static void declare(ParameterRegistry& registry);
  /// Throws the located InputError for fibers outside the grid (`fibers_x` x `fibers_y`).
  static StimuliParameters from(const ScenarioView& scenario, PetscInt fibers_x, PetscInt fibers_y);
};

class Stimulation {
 public:
  /// Not collective. `box`: this rank's owned fiber-grid box (MuscleMesh::fiber_box()); local
  /// arrays are ordered i fastest, then j, then k (the fiber DM's order).
  explicit Stimulation(const GridBox& box);

  /// Registers a protocol; returns its id for `schedule`.
  int add_protocol(const StimulusProtocol& protocol);
  const StimulusProtocol& protocol(int id) const { return protocols_.at(static_cast<std::size_t>(id)); }

  /// True when this rank owns fiber node (i, j, k) (global indices).
  bool owns(PetscInt i, PetscInt j, PetscInt k) const;

  /// Not collective. Schedules protocol `protocol` at fiber node (i, j, node_k) (global indices)
  /// from `start_time` [ms]. Returns false, and schedules nothing, when this rank does not own
  /// the node: callers may offer every node to every rank. Events may be scheduled in any order
  /// and at any time before they start (e.g. by the motor-unit layer during the run).
  bool schedule(PetscInt i, PetscInt j, PetscInt node_k, double start_time, int protocol = 0);

  /// Schedules the scenario's stimuli (each rank its own nodes); `fiber_nodes` = Nz. Adds the
  /// protocols it needs.
  void schedule(const StimuliParameters& parameters, PetscInt fiber_nodes);

  /// For a 0D step over [t0, t1) [ms]: writes the mean stimulus current [uA/cm^2] of every local
  /// node into `i_stim` (local node count entries; entries it set on the previous call are reset
  /// to 0 first). Returns false when no current pulse acts on this rank in [t0, t1): `i_stim`
  /// is then all zero and the caller may pass nullptr to the kernel.
  bool current(double t0, double t1, double* i_stim);

  /// Sets Vm [mV] of every local node whose clamp overlaps [t0, t1) [ms]. Returns true if any.
  bool clamp(double t0, double t1, double* vm);

  /// Events (pulses and clamps) not yet finished at the last `current`/`clamp` call, this rank.
  std::size_t pending() const { return waiting_.size() + active_.size(); }

 private:
  struct Event {
    double start;
    double end;
    PetscInt node;  // local index
    int protocol;
  };
  void activate(double t0, double t1);

  GridBox box_;
  std::vector<StimulusProtocol> protocols_;
  std::deque<Event> waiting_;  // sorted by start
  std::vector<Event> active_;  // started, not finished
  std::vector<PetscInt> touched_;
};

}  // namespace muscle_emg
