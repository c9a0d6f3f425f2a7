#include "muscle_emg/motor/fuglevand_recruitment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "muscle_emg/motor/counter_random.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

// ---------------------------------------------------------------- excitation profile

ExcitationProfile::ExcitationProfile(std::vector<Point> points) : points_(std::move(points)) {
  for (std::size_t k = 1; k < points_.size(); ++k) {
    MUSCLE_EMG_VERIFY(points_[k].time >= points_[k - 1].time, "excitation points must be sorted by time");
  }
}

double ExcitationProfile::operator()(double t) const {
  if (points_.empty()) return 0.0;
  if (t < points_.front().time) return points_.front().level;
  // The last point with time <= t (right-continuous at steps).
  const auto after = std::upper_bound(points_.begin(), points_.end(), t,
                                      [](double v, const Point& p) { return v < p.time; });
  const Point& a = *(after - 1);
  if (after == points_.end()) return a.level;
  const Point& b = *after;
  return a.level + (b.level - a.level) * (t - a.time) / (b.time - a.time);
}

double ExcitationProfile::first_reaching(double level, double t) const {
  constexpr double never = std::numeric_limits<double>::infinity();
  if ((*this)(t) >= level) return t;
  // Scan the segments that end after t; the profile is below `level` at t.
  for (std::size_t k = 0; k + 1 < points_.size(); ++k) {
    const Point& a = points_[k];
    const Point& b = points_[k + 1];
    if (b.time < t || b.level < level) continue;
    if (b.time == a.time) return b.time;  // a step up to or over the level
    const double start = std::max(a.time, t);
    const double value = (*this)(start);
    if (value >= level) return start;
    // Linear rise from `value` at `start` to b.level at b.time.
    const double crossing = start + (level - value) / (b.level - value) * (b.time - start);
    return std::min(std::max(crossing, start), b.time);
  }
  return never;
}

bool ExcitationProfile::jumps_over(double level, double t) const {
  if ((*this)(t) < level) return false;
  if (points_.empty() || t <= points_.front().time) return true;  // above from the start
  // A step at t: the left limit is the level of the first point at t.
  const auto first_at =
      std::find_if(points_.begin(), points_.end(), [t](const Point& p) { return p.time == t; });
  return first_at != points_.end() && first_at->level < level;
}

// ---------------------------------------------------------------- parameters

void FuglevandParameters::declare(ParameterRegistry& r) {
  r.real("motor_units.recruitment.range", Dimension::none, 30.0, Range::at_least(1.0, 1000),
         "RR: recruitment threshold of the largest over the smallest MU (Fuglevand 1993: 30); at most 1000 "
         "(measured: 10 to 120).");
  r.real("motor_units.recruitment.gain", Dimension::frequency, 1.0, Range::positive(1000),
         "g_e: firing-rate gain per excitation unit above threshold (Fuglevand 1993: 1 Hz); at most 1 kHz, "
         "as the rates.");
  r.real("motor_units.recruitment.minimum_rate", Dimension::frequency, 8.0, Range::positive(1000),
         "MFR: firing rate at recruitment (Fuglevand 1993: 8 Hz); at most 1 kHz (a motor neuron's "
         "refractory period allows no more).");
  r.real(
      "motor_units.recruitment.peak_rate", Dimension::frequency, 35.0, Range::positive(1000),
      "PFR_1: peak firing rate of the first (smallest) MU (Fuglevand 1993: 35 Hz); at most 1 kHz, as MFR.");
  r.real("motor_units.recruitment.peak_rate_difference", Dimension::frequency, 10.0,
         Range::non_negative(1000),
         "PFRD: peak rate of the first minus that of the last MU (Fuglevand 1993: 10 Hz); at most 1 kHz, as "
         "MFR.");
  r.real("motor_units.recruitment.isi_cv", Dimension::none, 0.2, Range::between(0.0, 1.0),
         "Coefficient of variation of the Gaussian inter-spike intervals (Fuglevand 1993: 0.2).");
  r.real("motor_units.recruitment.minimum_interval", Dimension::time, 2.0, Range::between(1e-3, 1000),
         "Shortest inter-spike interval; shorter Gaussian draws are redrawn. 1 us to 1 s (a motor neuron's "
         "refractory period is about 1 ms).");
}

FuglevandParameters FuglevandParameters::from(const ScenarioView& s) {
  FuglevandParameters p;
  p.recruitment_range = s.real("motor_units.recruitment.range");
  p.gain = s.real("motor_units.recruitment.gain");
  p.minimum_rate = s.real("motor_units.recruitment.minimum_rate");
  p.peak_rate = s.real("motor_units.recruitment.peak_rate");
  p.peak_rate_difference = s.real("motor_units.recruitment.peak_rate_difference");
  p.isi_cv = s.real("motor_units.recruitment.isi_cv");
  p.minimum_interval = s.real("motor_units.recruitment.minimum_interval");
  if (p.peak_rate - p.peak_rate_difference < p.minimum_rate) {
    s.fail("motor_units.recruitment.peak_rate_difference",
           "the last MU's peak rate PFR_1 - PFRD lies below the minimum rate MFR",
           "peak_rate - peak_rate_difference >= minimum_rate");
  }
  if (1000.0 / p.peak_rate <= p.minimum_interval) {
    s.fail("motor_units.recruitment.minimum_interval",
           "the shortest interval is not below the mean interval at the peak rate",
           "less than 1 / peak_rate");
  }
  return p;
}

// ---------------------------------------------------------------- the model

FuglevandRecruitment::FuglevandRecruitment(const FuglevandParameters& parameters, int count)
    : p_(parameters), n_(count) {
  MUSCLE_EMG_VERIFY(count >= 1, "recruitment needs at least one MU");
}

double FuglevandRecruitment::threshold(int m) const {
  return std::exp(std::log(p_.recruitment_range) * static_cast<double>(m + 1) / static_cast<double>(n_));
}

double FuglevandRecruitment::peak_rate(int m) const {
  return p_.peak_rate - p_.peak_rate_difference * threshold(m) / threshold(n_ - 1);
}

double FuglevandRecruitment::rate(int m, double e) const {
  const double rte = threshold(m);
  if (e < rte) return 0.0;
  return std::min(p_.gain * (e - rte) + p_.minimum_rate, peak_rate(m));
}

double FuglevandRecruitment::maximal_excitation() const {
  return threshold(n_ - 1) + (peak_rate(n_ - 1) - p_.minimum_rate) / p_.gain;
}

std::vector<double> FuglevandRecruitment::firing_times(int m, const ExcitationProfile& profile,
                                                       double end_time, std::uint64_t seed) const {
  // The profile is in fractions of E_max; the MU's threshold in the same fraction.
  const double e_max = maximal_excitation();
  const double level = threshold(m) / e_max;
  const auto index = static_cast<std::uint64_t>(m);
  std::uint64_t counter = 0;  // every draw of this MU advances it: a pure function of (seed, m)
  // Mean ISI [ms]; at the recruitment instant the rate is MFR even if rounding puts E a hair low.
  auto mean_interval = [&](double t) {
    return 1000.0 / std::max(rate(m, profile(t) * e_max), p_.minimum_rate);
  };
  auto interval = [&](double t) {
    const double mean = mean_interval(t);
    for (;;) {
      const double z = random_normal(seed, RandomStream::firing, index, counter);
      counter += 2;
      const double isi = mean * (1.0 + p_.isi_cv * z);
      if (isi >= p_.minimum_interval) return isi;
    }
  };

  std::vector<double> spikes;
  double t = 0.0;
  while (t < end_time) {
    const double recruited = profile.first_reaching(level, t);
    if (!(recruited < end_time)) break;
    double spike = recruited;
    if (profile.jumps_over(level, recruited)) {
      spike += random_uniform(seed, RandomStream::firing, index, counter++) * mean_interval(recruited);
    } else {
      spikes.push_back(spike);  // Fuglevand: the first spike at the threshold crossing
      spike += interval(spike);
    }
    // Fire while the MU stays recruited; a spike that falls below threshold ends the train.
    while (spike < end_time && profile(spike) >= level) {
      spikes.push_back(spike);
      spike += interval(spike);
    }
    if (spike >= end_time) break;
    // Derecruited: wait until the profile falls below and comes back.
    t = std::nextafter(spike, std::numeric_limits<double>::infinity());
  }
  return spikes;
}

std::vector<std::vector<double>> FuglevandRecruitment::firing_times(const ExcitationProfile& profile,
                                                                    double end_time,
                                                                    std::uint64_t seed) const {
  std::vector<std::vector<double>> all(static_cast<std::size_t>(n_));
  for (int m = 0; m < n_; ++m) all[static_cast<std::size_t>(m)] = firing_times(m, profile, end_time, seed);
  return all;
}

}  // namespace muscle_emg
