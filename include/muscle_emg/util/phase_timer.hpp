#pragma once
/// @file
/// Wall-clock time per phase of a run (init, 0D, 1D, 3D, output, ...), the breakdown that
/// every run writes to summary.json and run.log.

#include <chrono>
#include <map>
#include <string>

namespace muscle_emg {

class PhaseTimer {
 public:
  /// Adds the time spent inside a scope to a phase.
  class Scope {
   public:
    Scope(PhaseTimer& timer, std::string phase);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseTimer& timer_;
    std::string phase_;
    std::chrono::steady_clock::time_point start_;
  };

  Scope scope(std::string phase) { return Scope(*this, std::move(phase)); }
  void add(const std::string& phase, double seconds) { seconds_[phase] += seconds; }
  /// Seconds spent in `phase` so far on this rank (0 when never entered).
  double seconds(const std::string& phase) const;
  const std::map<std::string, double>& phases() const { return seconds_; }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace muscle_emg
