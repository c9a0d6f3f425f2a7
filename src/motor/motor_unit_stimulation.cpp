#include "muscle_emg/motor/motor_unit_stimulation.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "muscle_emg/util/error.hpp"

#include <algorithm>

namespace muscle_emg {

MotorUnitStimulation::MotorUnitStimulation(const MotorUnits& units, Stimulation& stimulation)
    : units_(units),
      stimulation_(stimulation),
      protocol_(stimulation.add_protocol(units.parameters().stimulus)) {}

std::size_t MotorUnitStimulation::schedule_until(double t) {
  if (t <= scheduled_until_) return 0;
  std::size_t n = 0;
  for (const StimulationEvent& e : units_.events_between(scheduled_until_, t)) {
    // Stimulation schedules only the nodes this rank owns (a span may cross a cut along z).
    n += stimulation_.schedule_centred(e.i, e.j, static_cast<double>(e.k), e.time, protocol_);
  }
  scheduled_until_ = t;
  return n;
}

void MotorUnitStimulation::resume(double from, double until) {
  scheduled_until_ = std::max(0.0, from);
  schedule_until(until);
}

double MotorUnitStimulation::longest_stimulus() const { return stimulation_.protocol(protocol_).duration; }

std::string nothing_fired_warning(const FiringSummary& firing, const StimulusSetup& s,
                                  const MotorUnits* units) {
  if (firing.fired > 0) return {};
  const std::string head = fmt::format(
      "warning: no fiber fired (on none of the {} fibers did Vm pass {:g} mV, rest + 50 mV, at both "
      "ends): ",
      firing.fibers, s.fiber.cell.firing_threshold());
  bool fiber_stimuli_in_time = false;
  for (const StimulusSpec& spec : s.stimuli.stimuli)
    for (double t : spec.times) fiber_stimuli_in_time |= t < s.end_time;
  long firings = 0, firings_with_fibers = 0;
  if (units) {
    for (std::size_t m = 0; m < units->firing_times().size(); ++m) {
      const auto& times = units->firing_times()[m];
      const long n = std::count_if(times.begin(), times.end(), [&](double t) { return t < s.end_time; });
      firings += n;
      if (units->pool().fiber_counts()[m] > 0) firings_with_fibers += n;
    }
  }
  if (!fiber_stimuli_in_time && firings == 0) {
    if (s.stimuli.stimuli.empty() && !units)
      return head + "nothing stimulates them (fiber.stimuli is empty and motor_units.enabled is false)";
    if (!units) return head + "every fiber.stimuli time is at or after simulation.end_time";
    return head + fmt::format(
                      "no motor unit was recruited before simulation.end_time ({:g} ms): the excitation "
                      "(motor_units.excitation) stays below the first unit's recruitment threshold, or the "
                      "firing file has no firing in time",
                      s.end_time);
  }
  if (!fiber_stimuli_in_time && firings_with_fibers == 0)
    return head + fmt::format(
                      "the {} firings before the end are all of motor units that have no fibers (too few "
                      "fibers for motor_units.count)",
                      firings);
  if (const std::string unexcitable = unexcitable_warning(s.fiber); !unexcitable.empty())
    return head + unexcitable.substr(std::string("warning: ").size());
  return head +
         "the stimuli are below the fibers' threshold (see the warnings at the start), or each started too "
         "close to simulation.end_time for an action potential to reach the fiber ends";
}

}  // namespace muscle_emg
