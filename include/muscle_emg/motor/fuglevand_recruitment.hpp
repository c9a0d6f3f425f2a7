#pragma once
/// @file
/// Recruitment and rate coding of a motor-unit pool after Fuglevand, Winter & Patla 1993
/// ("Models of recruitment and rate coding organization in motor-unit pools",
/// J Neurophysiol 70:2470):
///
///   RTE_i = exp(a i), a = ln(RR) / n,            i = 1..n  (our MU m = i - 1)
///   FR_i(t) = g_e (E(t) - RTE_i) + MFR           when E(t) >= RTE_i, else 0
///   FR_i   <= PFR_i = PFR_1 - PFRD RTE_i / RTE_n
///   ISI_j  = mu_j (1 + CV z_j), z_j ~ N(0, 1), mu_j = 1 / FR_i(t_j)   (Fuglevand's ISIs; here
///            the integral of FR_i over [t_j, t_j+1] is 1 + CV z_j instead, see below)
///
/// Units: the excitation E and the thresholds RTE share one arbitrary "excitation unit",
/// the unit in which the thresholds are written (RTE_1 = RR^(1/n), about 1; RTE_n = RR); g_e
/// is in Hz per excitation unit. The scenario gives E(t) in percent of the maximal excitation
/// E_max = RTE_n + (PFR_n - MFR) / g_e, the least excitation at which every MU, the last one
/// included, fires at its peak rate (so 100 % saturates the pool, as in Fuglevand's model). With the
/// defaults (RR 30, g_e 1 Hz, MFR 8 Hz, PFR_1 35 Hz, PFRD 10 Hz) E_max = 30 + 17 = 47.
///
/// Spike trains (a pure function of (seed, MU), so identical on every rank): Fuglevand's rates
/// drive an integral pulse frequency modulator (IPFM; Bayly 1968, "Spectral analysis of pulse
/// frequency modulation in the nervous system", IEEE Trans Biomed Eng 15:257), i.e. the time
/// rescaling of a renewal process by the instantaneous rate (Brown et al. 2002, Neural Comput
/// 14:325), so that the discharges follow the excitation between them:
///  - a MU is recruited when E(t) reaches RTE_i. If E rises through the threshold, the first
///    spike is at the crossing (Fuglevand); if E is already above it (at t = 0 or after a step
///    of the profile), the first spike comes when the phase reaches u ~ U[0, 1), i.e. within
///    the first interval, so that a step of excitation does not synchronize the pool;
///  - after a spike at t_j the next comes at the t where the integral of FR_i(s) / 1000 over
///    [t_j, t] reaches 1 + CV z_j (one interval, jittered). At constant excitation this is
///    Fuglevand's ISI_j = mu_j (1 + CV z_j) exactly; on a ramp the interval shortens as the rate
///    rises instead of keeping the rate of t_j. An interval below `minimum_interval` is
///    redrawn (with the defaults this happens once in ~10^6);
///  - when E(t) falls below RTE_i the MU is derecruited at once (the phase is lost) and waits
///    for the next recruitment.
/// E(t) is piecewise linear, so FR_i(t) is too (kinks where E crosses the threshold or the
/// level of the peak rate): the integral is solved segment by segment in closed form.

#include <cstdint>
#include <vector>

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

/// A piecewise-linear excitation E(t) in fractions of E_max (1 = 100 %), constant before the
/// first and after the last point; two points at the same time make a step (right-continuous).
class ExcitationProfile {
 public:
  struct Point {
    double time;   ///< [ms]
    double level;  ///< fraction of the maximal excitation
  };
  ExcitationProfile() = default;
  /// Points sorted by time (not strictly: equal times make a step).
  explicit ExcitationProfile(std::vector<Point> points);

  double operator()(double t) const;
  /// The first time >= t at which the profile is >= level (infinity if never).
  double first_reaching(double level, double t) const;
  /// True when the profile is >= level at t but below it just before (a step up or t = 0
  /// already above), as opposed to a continuous crossing.
  bool jumps_over(double level, double t) const;
  const std::vector<Point>& points() const { return points_; }

 private:
  std::vector<Point> points_;
};

struct FuglevandParameters {
  double recruitment_range = 30.0;     ///< RR: RTE_n / RTE_1 (times exp(a), almost)
  double gain = 1.0;                   ///< g_e [Hz per excitation unit]
  double minimum_rate = 8.0;           ///< MFR [Hz]
  double peak_rate = 35.0;             ///< PFR_1 [Hz]
  double peak_rate_difference = 10.0;  ///< PFRD [Hz]
  double isi_cv = 0.2;                 ///< coefficient of variation of the ISIs
  double minimum_interval = 2.0;       ///< shortest ISI [ms] (shorter draws are redrawn)

  static void declare(ParameterRegistry& registry);
  static FuglevandParameters from(const ScenarioView& scenario);
};

class FuglevandRecruitment {
 public:
  FuglevandRecruitment(const FuglevandParameters& parameters, int count);

  int count() const { return n_; }
  /// RTE of MU m (0-based; Fuglevand's i = m + 1) [excitation units].
  double threshold(int m) const;
  /// PFR of MU m [Hz].
  double peak_rate(int m) const;
  /// Mean firing rate of MU m at absolute excitation e [Hz] (0 below threshold).
  double rate(int m, double e) const;
  /// E_max [excitation units]: the excitation that 100 % of the profile means.
  double maximal_excitation() const;

  /// Instantaneous rate of MU m at absolute excitation e >= RTE_m [Hz]: between MFR and PFR_m
  /// (MFR at the threshold itself, whatever the rounding of e).
  double recruited_rate(int m, double e) const;

  /// Where MU m's phase, started at 0 at `start` (recruited there), reaches `phase` [intervals]
  /// under `profile`: `time` [ms], or the derecruitment `time` (E below RTE_m first) with
  /// `resume`, a time from which the profile is below threshold (search for the next
  /// recruitment from there). `time` is infinite when neither happens before `end_time`.
  struct Phase {
    double time;
    bool derecruited;
    double resume;
  };
  Phase advance(int m, const ExcitationProfile& profile, double start, double phase, double end_time) const;

  /// Spike times [ms] of MU m in [0, end_time) under `profile` (fractions of E_max).
  std::vector<double> firing_times(int m, const ExcitationProfile& profile, double end_time,
                                   std::uint64_t seed) const;
  /// The same for all MUs.
  std::vector<std::vector<double>> firing_times(const ExcitationProfile& profile, double end_time,
                                                std::uint64_t seed) const;

 private:
  FuglevandParameters p_;
  int n_;
};

}  // namespace muscle_emg
