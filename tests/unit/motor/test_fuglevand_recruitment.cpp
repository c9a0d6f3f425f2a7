// Fuglevand, Winter & Patla 1993 recruitment and rate coding, and the excitation profile.
#include <catch2/catch.hpp>
#include <cmath>

#include "muscle_emg/motor/counter_random.hpp"
#include "muscle_emg/motor/fuglevand_recruitment.hpp"

using namespace muscle_emg;

namespace {

struct IntervalStatistics {
  double mean_rate = 0.0;  // [Hz]: spikes per time from first to last spike
  double cv = 0.0;
  std::size_t intervals = 0;
};

IntervalStatistics statistics(const std::vector<double>& spikes) {
  IntervalStatistics s;
  if (spikes.size() < 3) return s;
  s.intervals = spikes.size() - 1;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t k = 1; k < spikes.size(); ++k) {
    const double isi = spikes[k] - spikes[k - 1];
    sum += isi;
    sum2 += isi * isi;
  }
  const double mean = sum / static_cast<double>(s.intervals);
  const double var = sum2 / static_cast<double>(s.intervals) - mean * mean;
  s.mean_rate = 1000.0 / mean;
  s.cv = std::sqrt(var * s.intervals / (s.intervals - 1.0)) / mean;
  return s;
}

ExcitationProfile constant(double level) { return ExcitationProfile({{0.0, level}}); }

}  // namespace

TEST_CASE("thresholds, peak rates and maximal excitation follow Fuglevand 1993", "[motor]") {
  const FuglevandRecruitment model(FuglevandParameters{}, 100);
  CHECK(model.threshold(0) == Approx(std::pow(30.0, 0.01)));
  CHECK(model.threshold(99) == Approx(30.0));
  for (int m = 1; m < 100; ++m)
    CHECK(model.threshold(m) / model.threshold(m - 1) == Approx(std::exp(std::log(30.0) / 100)));
  CHECK(model.peak_rate(99) == Approx(25.0));
  CHECK(model.peak_rate(0) == Approx(35.0 - 10.0 * std::pow(30.0, 0.01) / 30.0));
  CHECK(model.maximal_excitation() == Approx(47.0));
  // The rate: 0 below threshold, MFR at it, slope g_e, capped at the peak rate.
  CHECK(model.rate(10, model.threshold(10) * 0.999) == 0.0);
  CHECK(model.rate(10, model.threshold(10)) == Approx(8.0));
  CHECK(model.rate(10, model.threshold(10) + 5.0) == Approx(13.0));
  CHECK(model.rate(10, 1000.0) == Approx(model.peak_rate(10)));
}

TEST_CASE("the excitation profile is piecewise linear with steps", "[motor]") {
  const ExcitationProfile e({{100.0, 0.0}, {200.0, 0.5}, {300.0, 0.5}, {300.0, 0.8}, {400.0, 0.0}});
  CHECK(e(0.0) == 0.0);
  CHECK(e(150.0) == Approx(0.25));
  CHECK(e(299.0) == Approx(0.5));
  CHECK(e(300.0) == Approx(0.8));  // right-continuous at the step
  CHECK(e(350.0) == Approx(0.4));
  CHECK(e(1000.0) == 0.0);
  CHECK(e.first_reaching(0.3, 0.0) == Approx(160.0));
  CHECK(e.first_reaching(0.6, 0.0) == Approx(300.0));
  CHECK(e.first_reaching(0.9, 0.0) == std::numeric_limits<double>::infinity());
  CHECK(e.first_reaching(0.3, 380.0) == std::numeric_limits<double>::infinity());
  // After a step down at t, the segment that ended at t no longer counts.
  const ExcitationProfile down({{0.0, 0.6}, {10.0, 0.6}, {10.0, 0.1}, {20.0, 0.1}, {30.0, 0.5}});
  CHECK(down.first_reaching(0.3, 10.0) == Approx(25.0));
  CHECK(down.first_reaching(0.6, 10.0) == std::numeric_limits<double>::infinity());
  CHECK_FALSE(e.jumps_over(0.3, 160.0));  // a continuous crossing
  CHECK(e.jumps_over(0.6, 300.0));        // the step
  CHECK(constant(0.5).jumps_over(0.3, 0.0));
}

TEST_CASE("recruitment order follows size: the smallest MU first", "[motor]") {
  const int n = 100;
  const FuglevandRecruitment model(FuglevandParameters{}, n);
  // A slow ramp from 0 to 100 % over 10 s: every MU's first spike comes at its threshold
  // crossing, t = 10 s * RTE_m / E_max, strictly later for every larger MU.
  const ExcitationProfile ramp({{0.0, 0.0}, {10000.0, 1.0}});
  const auto trains = model.firing_times(ramp, 12000.0, 11);
  double previous = -1.0;
  for (int m = 0; m < n; ++m) {
    const auto& t = trains[static_cast<std::size_t>(m)];
    REQUIRE_FALSE(t.empty());
    CHECK(t.front() == Approx(10000.0 * model.threshold(m) / model.maximal_excitation()).epsilon(1e-9));
    CHECK(t.front() > previous);
    previous = t.front();
  }
}

TEST_CASE("at constant excitation each recruited MU fires at the model rate with the requested CV",
          "[motor]") {
  const int n = 100;
  FuglevandParameters p;
  p.isi_cv = 0.2;
  const FuglevandRecruitment model(p, n);
  const double level = 0.6, window = 200000.0;  // 60 % for 200 s
  const double e = level * model.maximal_excitation();
  const auto trains = model.firing_times(constant(level), window, 5);
  int recruited = 0;
  for (int m = 0; m < n; ++m) {
    const auto& spikes = trains[static_cast<std::size_t>(m)];
    if (model.threshold(m) > e) {
      CHECK(spikes.empty());
      continue;
    }
    ++recruited;
    const IntervalStatistics s = statistics(spikes);
    const double expected = model.rate(m, e);
    const double N = static_cast<double>(s.intervals);
    // Standard errors: mean ISI CV / sqrt(N); CV about CV / sqrt(2 N). Tolerance 5 of them.
    CHECK(s.mean_rate == Approx(expected).epsilon(5.0 * p.isi_cv / std::sqrt(N)));
    CHECK(s.cv == Approx(p.isi_cv).margin(5.0 * p.isi_cv / std::sqrt(2.0 * N)));
  }
  // RTE_m <= 0.6 * 47 = 28.2 holds for m + 1 <= 100 ln(28.2) / ln(30), i.e. 98 MUs.
  CHECK(recruited == 98);
}

TEST_CASE("no MU fires above its peak rate, even when over-excited", "[motor]") {
  const int n = 60;
  const FuglevandRecruitment model(FuglevandParameters{}, n);
  for (const double level : {1.0, 1.5}) {
    const auto trains = model.firing_times(constant(level), 100000.0, 9);
    for (int m = 0; m < n; ++m) {
      const IntervalStatistics s = statistics(trains[static_cast<std::size_t>(m)]);
      const double se = 0.2 / std::sqrt(static_cast<double>(s.intervals));
      // At 100 % and above every MU is saturated: its mean rate is its peak rate ...
      CHECK(s.mean_rate == Approx(model.peak_rate(m)).epsilon(5.0 * se));
      // ... and never above it beyond the statistical error.
      CHECK(s.mean_rate < model.peak_rate(m) * (1.0 + 5.0 * se));
    }
  }
  for (int m = 0; m < n; ++m) {
    for (double e = 0.0; e < 100.0; e += 0.37) CHECK(model.rate(m, e) <= model.peak_rate(m));
  }
}

TEST_CASE("spikes fall only where the excitation is above threshold, and follow a step with random phase",
          "[motor]") {
  const FuglevandRecruitment model(FuglevandParameters{}, 40);
  // Ramp up, plateau, ramp down, then a step back up.
  const ExcitationProfile e(
      {{0.0, 0.0}, {1000.0, 0.5}, {3000.0, 0.5}, {4000.0, 0.0}, {5000.0, 0.0}, {5000.0, 0.4}});
  const auto trains = model.firing_times(e, 7000.0, 21);
  std::vector<double> after_step;
  for (int m = 0; m < 40; ++m) {
    const double level = model.threshold(m) / model.maximal_excitation();
    for (double t : trains[static_cast<std::size_t>(m)]) REQUIRE(e(t) >= level * (1.0 - 1e-12));
    for (double t : trains[static_cast<std::size_t>(m)]) {
      if (t >= 5000.0) {
        after_step.push_back(t - 5000.0);
        break;
      }
    }
  }
  // After the step the first spikes are spread over the first intervals, not synchronous.
  REQUIRE(after_step.size() > 10);
  int at_step = 0;
  for (double d : after_step) at_step += d < 1.0;
  CHECK(at_step <= 1);
}

TEST_CASE("spike trains are a pure function of the seed and the MU", "[motor]") {
  const FuglevandRecruitment model(FuglevandParameters{}, 30);
  const ExcitationProfile e({{0.0, 0.0}, {2000.0, 0.8}});
  const auto a = model.firing_times(e, 3000.0, 1);
  CHECK(model.firing_times(12, e, 3000.0, 1) == a[12]);
  CHECK(model.firing_times(e, 3000.0, 1) == a);
  CHECK(model.firing_times(e, 3000.0, 2) != a);
}

namespace {

// Fuglevand's rule, written out from the formulas: at constant excitation e the first spike after
// t = 0 falls at u / FR (u the unit's first uniform draw), then ISI_j = (1 + CV z_j) / FR, a draw
// below the shortest interval redrawn. The same counter-based draws as the model's.
std::vector<double> fuglevand_constant(const FuglevandRecruitment& model, const FuglevandParameters& p, int m,
                                       double e, double end_time, std::uint64_t seed) {
  std::vector<double> spikes;
  const double mean = 1000.0 / model.rate(m, e);
  const auto index = static_cast<std::uint64_t>(m);
  std::uint64_t counter = 0;
  double t = random_uniform(seed, RandomStream::firing, index, counter++) * mean;
  while (t < end_time) {
    spikes.push_back(t);
    for (;;) {
      const double isi = mean * (1.0 + p.isi_cv * random_normal(seed, RandomStream::firing, index, counter));
      counter += 2;
      if (isi >= p.minimum_interval) {
        t += isi;
        break;
      }
    }
  }
  return spikes;
}

// The integral of MU m's rate [1/ms] over [a, b], within one train (recruited throughout), by
// composite Simpson: independent of the model's closed form per segment.
double rate_integral(const FuglevandRecruitment& model, const ExcitationProfile& profile, int m, double a,
                     double b) {
  const int n = 4000;
  const double h = (b - a) / n, e_max = model.maximal_excitation();
  auto f = [&](double t) {
    return model.recruited_rate(m, std::max(profile(t) * e_max, model.threshold(m))) / 1000.0;
  };
  double sum = f(a) + f(b);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
  return sum * h / 3.0;
}

}  // namespace

TEST_CASE("at constant excitation the discharges are Fuglevand's: ISI = (1 + CV z) / FR", "[motor]") {
  FuglevandParameters p;
  p.minimum_interval = 30.0;  // redraws happen (at 21 Hz, 30 ms is 1.8 sigma below the mean)
  const int n = 30;
  const FuglevandRecruitment model(p, n);
  for (const double level : {0.3, 0.7, 1.2}) {
    const auto trains = model.firing_times(constant(level), 5000.0, 13);
    for (int m = 0; m < n; ++m) {
      const double e = level * model.maximal_excitation();
      const auto& spikes = trains[static_cast<std::size_t>(m)];
      if (model.threshold(m) > e) {
        CHECK(spikes.empty());
        continue;
      }
      if (1000.0 / model.rate(m, e) <= p.minimum_interval * 1.2) continue;  // redraws would dominate
      const auto expected = fuglevand_constant(model, p, m, e, 5000.0, 13);
      REQUIRE(spikes.size() == expected.size());
      for (std::size_t k = 0; k < spikes.size(); ++k) CHECK(spikes[k] == Approx(expected[k]).epsilon(1e-12));
    }
  }
}

TEST_CASE(
    "after a 50 ms ramp to 100 % every recruited unit discharges at its peak rate within one interval "
    "plus jitter",
    "[motor]") {
  const int n = 30;
  const FuglevandParameters p;  // CV 0.2
  const FuglevandRecruitment model(p, n);
  const ExcitationProfile ramp({{0.0, 0.0}, {50.0, 1.0}});
  const double end = 3050.0;
  const auto trains = model.firing_times(ramp, end, 7);
  for (int m = 0; m < n; ++m) {
    const auto& spikes = trains[static_cast<std::size_t>(m)];
    REQUIRE_FALSE(spikes.empty());
    const double interval = 1000.0 / model.peak_rate(m);
    // The first discharge after the ramp: within one interval at the peak rate plus 4 sigma of
    // jitter (the phase at 50 ms is below its target). Fuglevand's rule would wait 1/MFR = 125 ms
    // after the last discharge on the ramp.
    const auto after = std::upper_bound(spikes.begin(), spikes.end(), 50.0);
    REQUIRE(after != spikes.end());
    CHECK(*after - 50.0 <= interval * (1.0 + 4.0 * p.isi_cv));
    // From there on the mean rate is the peak rate (5 standard errors).
    const IntervalStatistics s = statistics(std::vector<double>(after, spikes.end()));
    CHECK(s.mean_rate == Approx(model.peak_rate(m)).epsilon(5.0 * p.isi_cv / std::sqrt(double(s.intervals))));
  }
}

TEST_CASE(
    "between discharges the rate integrates to one interval, through ramps, saturation and "
    "derecruitment",
    "[motor]") {
  FuglevandParameters p;
  p.isi_cv = 0.0;  // every interval exactly one: its integral checks the phase
  p.minimum_interval = 1e-3;
  const int n = 10;
  const FuglevandRecruitment model(p, n);
  // Up beyond saturation, a plateau, down to zero, a step up to 60 %, a step down to 10 %.
  const ExcitationProfile e({{0.0, 0.0},
                             {400.0, 1.2},
                             {600.0, 1.2},
                             {1000.0, 0.0},
                             {1100.0, 0.0},
                             {1100.0, 0.6},
                             {1500.0, 0.6},
                             {1500.0, 0.1}});
  const auto trains = model.firing_times(e, 2000.0, 3);
  int intervals = 0;
  for (int m = 0; m < n; ++m) {
    const double level = model.threshold(m) / model.maximal_excitation();
    const auto& spikes = trains[static_cast<std::size_t>(m)];
    REQUIRE(spikes.size() >= 4);
    for (std::size_t k = 0; k < spikes.size(); ++k) {
      REQUIRE(e(spikes[k]) >= level * (1.0 - 1e-12));
      if (k == 0) continue;
      const double a = spikes[k - 1], b = spikes[k];
      // An interval across a derecruitment starts a new train (its first spike at the crossing or
      // with a random phase after the step): skip those.
      if (a < 1000.0 && b > 1000.0) continue;
      if (a < 1500.0 && b > 1500.0) continue;
      if (a < 1100.0 && b >= 1100.0) continue;
      INFO("MU " << m << " interval " << a << " to " << b);
      CHECK(rate_integral(model, e, m, a, b) == Approx(1.0).epsilon(1e-6));
      ++intervals;
    }
    // The step down to 10 % derecruits every unit above it: no spike after 1500 ms.
    if (level > 0.1) CHECK(spikes.back() < 1500.0);
  }
  CHECK(intervals > 100);
}
