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
  // Scan the segments that end after t (one ending at t is over: the profile at t, below
  // `level`, is the next segment's, e.g. after a step down at t).
  for (std::size_t k = 0; k + 1 < points_.size(); ++k) {
    const Point& a = points_[k];
    const Point& b = points_[k + 1];
    if (b.time <= t || b.level < level) continue;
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

double FuglevandRecruitment::recruited_rate(int m, double e) const {
  return std::clamp(p_.gain * (e - threshold(m)) + p_.minimum_rate, p_.minimum_rate, peak_rate(m));
}

FuglevandRecruitment::Phase FuglevandRecruitment::advance(int m, const ExcitationProfile& profile,
                                                          double start, double phase, double end_time) const {
  constexpr double never = std::numeric_limits<double>::infinity();
  const double e_max = maximal_excitation();
  const double level = threshold(m) / e_max;
  // The profile fraction at which the rate reaches the peak rate (beyond it the rate is flat).
  const double saturation = (threshold(m) + (peak_rate(m) - p_.minimum_rate) / p_.gain) / e_max;
  const auto& points = profile.points();
  double s = start, remaining = phase;
  while (s < end_time) {
    const double e_s = profile(s);
    // The profile segment holding s: it ends at the first point after s (the last runs forever).
    const auto next =
        std::upper_bound(points.begin(), points.end(), s,
                         [](double v, const ExcitationProfile::Point& p) { return v < p.time; });
    const double segment_end = next == points.end() ? never : next->time;
    const double slope = next == points.end() || next == points.begin()
                             ? 0.0
                             : (next->level - e_s) / (next->time - s);  // [fraction per ms]
    // Derecruitment: below threshold now (a step down; at `start` the caller found the unit
    // recruited, which a rounded crossing may put a hair below), or when the falling segment
    // crosses it.
    if (e_s < level && s > start) return {s, true, s};
    if (slope < 0.0 && e_s <= level) return {s, true, segment_end};
    double u = segment_end;
    bool falls_below = false;
    if (slope < 0.0) {
      const double crossing = s + (level - e_s) / slope;
      if (crossing < u) u = crossing, falls_below = true;
    }
    // Where the rate's cap starts or stops acting: a kink of the rate.
    if (slope != 0.0 && (e_s - saturation) * slope < 0.0) {
      const double kink = s + (saturation - e_s) / slope;
      if (kink > s && kink < u) u = kink, falls_below = false;
    }
    // The rate is linear on [s, u] [per ms]: r0 at s, slope k.
    const double r0 = recruited_rate(m, e_s * e_max) / 1000.0;
    const double r1 = u == never ? r0 : recruited_rate(m, (e_s + slope * (u - s)) * e_max) / 1000.0;
    const double k = u == never ? 0.0 : (r1 - r0) / (u - s);
    const double area = u == never ? never : 0.5 * (r0 + r1) * (u - s);
    if (area >= remaining) {
      // r0 tau + k tau^2 / 2 = remaining, in the form without cancellation (r0 > 0).
      const double tau = 2.0 * remaining / (r0 + std::sqrt(std::max(r0 * r0 + 2.0 * k * remaining, 0.0)));
      return {s + tau, false, 0.0};
    }
    remaining -= area;
    if (falls_below) return {u, true, segment_end};
    s = u;
  }
  return {never, false, 0.0};
}

std::vector<double> FuglevandRecruitment::firing_times(int m, const ExcitationProfile& profile,
                                                       double end_time, std::uint64_t seed) const {
  // The profile is in fractions of E_max; the MU's threshold in the same fraction.
  const double level = threshold(m) / maximal_excitation();
  const auto index = static_cast<std::uint64_t>(m);
  std::uint64_t counter = 0;  // every draw of this MU advances it: a pure function of (seed, m)
  // The next discharge after one at t: when the phase reaches 1 + CV z (a redraw while the
  // interval is shorter than minimum_interval).
  auto next_discharge = [&](double t) -> Phase {
    for (;;) {
      const double z = random_normal(seed, RandomStream::firing, index, counter);
      counter += 2;
      const double target = 1.0 + p_.isi_cv * z;
      if (target <= 0.0) continue;  // a non-positive interval, as an ISI below the minimum
      const Phase next = advance(m, profile, t, target, end_time);
      if (next.derecruited || next.time - t >= p_.minimum_interval) return next;
    }
  };

  std::vector<double> spikes;
  double t = 0.0;
  while (t < end_time) {
    const double recruited = profile.first_reaching(level, t);
    if (!(recruited < end_time)) break;
    Phase next{recruited, false, 0.0};
    if (profile.jumps_over(level, recruited)) {
      // Above threshold at once: a uniform initial phase, so that a step does not synchronize.
      next = advance(m, profile, recruited, random_uniform(seed, RandomStream::firing, index, counter++),
                     end_time);
    }
    // Fire while the MU stays recruited; derecruitment ends the train.
    while (!next.derecruited && next.time < end_time) {
      spikes.push_back(next.time);
      next = next_discharge(next.time);
    }
    if (!next.derecruited) break;
    // Derecruited: wait from where the profile is below threshold until it comes back.
    t = next.resume;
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
