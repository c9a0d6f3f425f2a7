#include "muscle_emg/motor/motor_unit_stimulation.hpp"

#include <algorithm>

namespace muscle_emg {

StimulusProtocol stimulus_protocol(const MotorStimulus& s) {
  StimulusProtocol p;
  p.kind = s.clamp ? StimulusProtocol::Kind::clamp : StimulusProtocol::Kind::current;
  p.amplitude = s.clamp ? s.value : s.amplitude;
  p.duration = s.duration;
  return p;
}

MotorUnitStimulation::MotorUnitStimulation(const MotorUnits& units, Stimulation& stimulation)
    : units_(units),
      stimulation_(stimulation),
      protocol_(stimulation.add_protocol(stimulus_protocol(units.parameters().stimulus))) {}

std::size_t MotorUnitStimulation::schedule_until(double t) {
  if (t <= scheduled_until_) return 0;
  std::size_t n = 0;
  for (const StimulationEvent& e : units_.events_between(scheduled_until_, t)) {
    const auto [first, last] = units_.stimulated_nodes(e.k);
    // Stimulation schedules only the nodes this rank owns (a span may cross a cut along z).
    for (PetscInt k = first; k <= last; ++k) n += stimulation_.schedule(e.i, e.j, k, e.time, protocol_);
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
