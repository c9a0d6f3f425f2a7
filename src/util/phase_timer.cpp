#include "muscle_emg/util/phase_timer.hpp"

namespace muscle_emg {

PhaseTimer::Scope::Scope(PhaseTimer& timer, std::string phase)
    : timer_(timer), phase_(std::move(phase)), start_(std::chrono::steady_clock::now()) {}

PhaseTimer::Scope::~Scope() {
  const auto elapsed = std::chrono::steady_clock::now() - start_;
  timer_.add(phase_, std::chrono::duration<double>(elapsed).count());
}

double PhaseTimer::seconds(const std::string& phase) const {
  const auto it = seconds_.find(phase);
  return it == seconds_.end() ? 0.0 : it->second;
}

}  // namespace muscle_emg
