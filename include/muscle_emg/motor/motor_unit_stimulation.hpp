#pragma once
/// @file
/// The motor units drive the fibers: every firing of MU m schedules the MU stimulus protocol
/// (`motor_units.stimulus`, the fiber layer's StimulusProtocol) over its length around the junction
/// of each fiber of m, through the fiber layer's Stimulation (which owns the pulses and clamps).
/// Events are handed over ahead of the simulation time in windows, so that a long run never
/// holds all its stimulations at once.

#include "muscle_emg/fiber/stimulation.hpp"
#include "muscle_emg/motor/motor_units.hpp"

namespace muscle_emg {

class MotorUnitStimulation {
 public:
  /// Not collective. Registers the MU protocol with `stimulation`; both must outlive this.
  MotorUnitStimulation(const MotorUnits& units, Stimulation& stimulation);

  /// Not collective. Schedules the firings with start times in [scheduled_until(), t) on this
  /// rank's stimulated nodes; returns how many node stimuli. Call it before the step that
  /// reaches t.
  std::size_t schedule_until(double t);
  double scheduled_until() const { return scheduled_until_; }
  /// Not collective. Continues a run from a checkpoint: schedules the firings that start in
  /// [from, until), as the run had handed them over up to `until` (firings before `from` have
  /// ended: from = now - longest_stimulus()).
  void resume(double from, double until);
  /// The duration of the MU stimulus [ms].
  double longest_stimulus() const;

 private:
  const MotorUnits& units_;
  Stimulation& stimulation_;
  int protocol_ = 0;
  double scheduled_until_ = 0.0;
};

}  // namespace muscle_emg
