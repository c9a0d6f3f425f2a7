#pragma once
/// @file
/// Stimulation of fiber nodes: current pulses and voltage clamps at scheduled times, over a
/// physical length of fiber.
///
/// One stimulus protocol (StimulusProtocol: kind, amplitude or clamp value, duration, length),
/// declared once for every place that stimulates fibers: the scenario's `fiber.stimuli[]` (here)
/// and the motor units' `motor_units.stimulus` (the motor layer schedules its protocol through
/// `Stimulation::schedule_centred` at each fiber's junction). The operator splitting asks the
/// Stimulation, per 0D sub-step, for the stimulus current on its nodes and for the nodes to clamp.
///
/// Protocols:
/// - current pulse: i_stim = amplitude [uA/cm^2] on the fiber interval of `length` [cm] centred
///   at the stimulus position (shifted to stay on the fiber) during [start, start + duration);
///   positive current depolarizes (it enters the cell: Cm dVm/dt = -I_ion + i_stim). A node gets
///   amplitude times the fraction of its control volume (the lumped-mass interval of length h,
///   h/2 at the ends) that the interval covers, so the injected charge,
///   amplitude x duration x Am x length per unit cross-section, is the same at any element size h.
///   A 0D step [t0, t1) receives the pulse's mean over the step, so the charge does not depend on
///   the step size either.
/// - voltage clamp: Vm = value [mV] on the nodes whose control volume the interval covers at
///   least half (at least the node nearest its centre), set after every sub-step (0D and 1D) that
///   overlaps [start, start + duration) (opendihu clamps 20 mV for 0.01 ms).
/// Lengths are measured along the muscle's axis z (the spindle's curved fibers are longer than
/// that by their slope, below 1 % for the usual shapes).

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

/// What one stimulus does, wherever it is applied. The defaults (400 uA/cm^2 over 0.5 mm for
/// 0.25 ms) excite a fiber of the model's defaults (HH 6.3 degC, Am 500 1/cm, sigma_eff
/// 3.828 mS/cm) at any element size: its threshold is 151-152 uA/cm^2 at h = 25 ... 200 um
/// (docs/fiber.md, tests/unit/fiber/test_stimulus_threshold.cpp).
struct StimulusProtocol {
  enum class Kind { current, clamp };
  Kind kind = Kind::current;
  double amplitude = 400.0;  ///< current density [uA/cm^2] (current) or clamp potential [mV] (clamp)
  double duration = 0.25;    ///< [ms]
  double length = 0.05;      ///< fiber length covered [cm], centred at the stimulus position

  /// Declares the protocol's keys `<prefix>kind`, `amplitude`, `value`, `duration`, `length`
  /// (prefix e.g. "fiber.stimuli[]." or "motor_units.stimulus."); `what` names where the
  /// stimulus acts, for the docs ("at the position", "at the junction").
  static void declare(ParameterRegistry& registry, const std::string& prefix, const std::string& what);
  /// Reads the keys declared under `prefix` (a clamp given no duration lasts 0.01 ms, as in opendihu).
  static StimulusProtocol from(const ScenarioView& scenario, const std::string& prefix);
};

/// The fiber nodes a stimulus of `length` [cm] centred at `centre` [cm from node 0] covers on a
/// fiber of `fiber_nodes` nodes spaced `element_length` [cm]: the interval is shifted to stay on
/// the fiber (and cut to the fiber when longer). `weight[n]` is the covered fraction of node
/// (first + n)'s control volume, in (0, 1].
struct StimulusFootprint {
  PetscInt first = 0;
  std::vector<double> weight;
  PetscInt last() const { return first + static_cast<PetscInt>(weight.size()) - 1; }
  static StimulusFootprint of(double centre, double length, double element_length, PetscInt fiber_nodes);
};

/// One `fiber.stimuli` record of the scenario.
struct StimulusSpec {
  std::vector<std::array<PetscInt, 2>> fibers;  ///< (i, j) pairs; empty = every fiber
  std::vector<double> times;                    ///< start times [ms]
  double position = 0.5;                        ///< along the fiber, fraction of its length (0.5 = middle)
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
  /// arrays are ordered i fastest, then j, then k (the fiber DM's order). `fiber_nodes` Nz and
  /// `element_length` h [cm]: the fibers' node count and spacing along z.
  Stimulation(const GridBox& box, PetscInt fiber_nodes, double element_length);

  /// Registers a protocol; returns its id for `schedule`.
  int add_protocol(const StimulusProtocol& protocol);
  const StimulusProtocol& protocol(int id) const { return protocols_.at(static_cast<std::size_t>(id)); }

  /// True when this rank owns fiber node (i, j, k) (global indices).
  bool owns(PetscInt i, PetscInt j, PetscInt k) const;

  /// The nodes protocol `protocol` covers when centred at node `centre_node` (may be fractional).
  StimulusFootprint footprint(double centre_node, int protocol) const;

  /// Not collective. Schedules protocol `protocol` on fiber (i, j) over its footprint centred at
  /// node `centre_node` (global index, may be fractional), from `start_time` [ms], on the nodes
  /// this rank owns; returns how many (0 when it owns none: callers may offer every fiber to
  /// every rank). Events may be scheduled in any order and at any time before they start (e.g.
  /// by the motor-unit layer during the run).
  std::size_t schedule_centred(PetscInt i, PetscInt j, double centre_node, double start_time, int protocol);

  /// Not collective. Schedules protocol `protocol` at the single fiber node (i, j, node_k) with
  /// `weight` times its amplitude (a clamp ignores the weight), regardless of the protocol's
  /// length. Returns false, and schedules nothing, when this rank does not own the node.
  bool schedule(PetscInt i, PetscInt j, PetscInt node_k, double start_time, int protocol = 0,
                double weight = 1.0);

  /// Schedules the scenario's stimuli (each rank its own nodes). Adds the protocols it needs.
  void schedule(const StimuliParameters& parameters);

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
    double weight;  // fraction of the amplitude (current pulses)
  };
  void activate(double t0, double t1);

  GridBox box_;
  PetscInt fiber_nodes_;
  double element_length_;
  std::vector<StimulusProtocol> protocols_;
  std::deque<Event> waiting_;  // sorted by start
  std::vector<Event> active_;  // started, not finished
  std::vector<PetscInt> touched_;
};

}  // namespace muscle_emg
