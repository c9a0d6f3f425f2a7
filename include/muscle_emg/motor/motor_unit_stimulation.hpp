#pragma once
/// @file
/// The motor units drive the fibers: every firing of MU m schedules the MU stimulus protocol
/// (`motor_units.stimulus`, the fiber layer's StimulusProtocol) over its length around the junction
/// of each fiber of m, through the fiber layer's Stimulation (which owns the pulses and clamps).
/// Events are handed over ahead of the simulation time in windows, so that a long run never
/// holds all its stimulations at once.

#include <string>
#include <vector>

#include "muscle_emg/fiber/fiber_excitability.hpp"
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

/// Everything that stimulates the fibers of a scenario, and the fiber model they act on: for the
/// check after the run that says why nothing happened (the checks before it, and the membrane's
/// excitability, are the fiber layer's: fiber_excitability.hpp).
struct StimulusSetup {
  ExcitabilitySetup fiber;    ///< the cell model, diffusion, splitting and fiber size
  StimuliParameters stimuli;  ///< fiber.stimuli
  MotorUnitParameters motor;  ///< motor_units (its stimulus counts when enabled)
  double end_time = 0;        ///< [ms]
};

/// Not collective. After the run: when `firing.fired` is 0, a "warning: no fiber fired ..."
/// naming the likely cause (no stimuli at all, stimuli after the end, no motor unit recruited
/// or only units without fibers, stimuli below threshold, a membrane that nothing excites:
/// unexcitable_warning); empty otherwise.
/// `units` may be nullptr (motor units off).
std::string nothing_fired_warning(const FiringSummary& firing, const StimulusSetup& setup,
                                  const MotorUnits* units);

}  // namespace muscle_emg
