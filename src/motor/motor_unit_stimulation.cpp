#include "muscle_emg/motor/motor_unit_stimulation.hpp"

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

}  // namespace muscle_emg
