// The Hodgkin-Huxley rate functions, reference and vectorized forms, at their hard points:
// the removable singularities of alpha_m (Vm = -50 mV) and alpha_n (Vm = -65 mV), and the
// switch between series and quotient in the vectorized form (|x| = 0.25, i.e. 2.5 mV away).
// The independent reference is a long-double evaluation with expl/expm1l (64-bit mantissa).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"

using muscle_emg::GateRates;
using muscle_emg::HodgkinHuxley1952;
using muscle_emg::HodgkinHuxleyParameters;

namespace {

struct LongRates {
  long double r[6];
};

/// The six rates in long double, from the published formulas (CellML convention, E_R = -75).
LongRates long_double_rates(double vm_double, long double phi) {
  const long double vm = vm_double;
  const auto exprel_inverse = [](long double x) { return x == 0.0L ? 1.0L : x / std::expm1(x); };
  return {{phi * 0.1L * 10.0L * exprel_inverse(-(vm + 50.0L) / 10.0L),
           phi * 4.0L * std::exp(-(vm + 75.0L) / 18.0L), phi * 0.07L * std::exp(-(vm + 75.0L) / 20.0L),
           phi / (std::exp(-(vm + 45.0L) / 10.0L) + 1.0L),
           phi * 0.01L * 10.0L * exprel_inverse(-(vm + 65.0L) / 10.0L),
           phi * 0.125L * std::exp(-(vm + 75.0L) / 80.0L)}};
}

std::array<double, 6> as_array(const GateRates& g) {
  return {g.alpha_m, g.beta_m, g.alpha_h, g.beta_h, g.alpha_n, g.beta_n};
}

/// Largest relative deviation of both forms from long double over `vms`.
std::array<double, 2> worst_relative_errors(const HodgkinHuxley1952& model, const std::vector<double>& vms) {
  std::vector<GateRates> vectorized(vms.size());
  model.rates_vectorized(vms.size(), vms.data(), vectorized.data());
  const long double phi = model.parameters().rate_factor();
  std::array<double, 2> worst{0.0, 0.0};
  for (std::size_t i = 0; i < vms.size(); ++i) {
    const LongRates exact = long_double_rates(vms[i], phi);
    const auto reference = as_array(model.rates(vms[i]));
    const auto fast = as_array(vectorized[i]);
    for (int k = 0; k < 6; ++k) {
      REQUIRE(std::isfinite(reference[k]));
      REQUIRE(std::isfinite(fast[k]));
      const long double scale = std::abs(exact.r[k]);
      worst[0] = std::max(worst[0], static_cast<double>(std::abs(reference[k] - exact.r[k]) / scale));
      worst[1] = std::max(worst[1], static_cast<double>(std::abs(fast[k] - exact.r[k]) / scale));
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("HH rates at the removable singularities equal their analytic limits", "[cell]") {
  const HodgkinHuxley1952 model{HodgkinHuxleyParameters{}};
  // alpha_m -> 0.1 * 10 = 1 /ms at Vm = -50 mV; alpha_n -> 0.01 * 10 = 0.1 /ms at Vm = -65 mV.
  CHECK(model.rates(-50.0).alpha_m == 1.0);
  CHECK(model.rates(-65.0).alpha_n == 0.1);
  std::vector<double> at(16);  // a full vector: the vector path, not the scalar tail
  for (std::size_t i = 0; i < at.size(); ++i) at[i] = i % 2 == 0 ? -50.0 : -65.0;
  std::vector<GateRates> fast(at.size());
  model.rates_vectorized(at.size(), at.data(), fast.data());
  CHECK(fast[0].alpha_m == Approx(1.0).epsilon(1e-15));
  CHECK(fast[1].alpha_n == Approx(0.1).epsilon(1e-15));
  CHECK(fast[14].alpha_m == Approx(1.0).epsilon(1e-15));
  CHECK(fast[15].alpha_n == Approx(0.1).epsilon(1e-15));
  CHECK(HodgkinHuxley1952::exprel_inverse(0.0) == 1.0);
  CHECK(HodgkinHuxley1952::exprel_inverse(1e-300) == 1.0);
  // With a temperature factor phi, the limits scale by phi.
  HodgkinHuxleyParameters warm;
  warm.temperature = 16.3;
  const HodgkinHuxley1952 warm_model{warm};
  CHECK(warm_model.rates(-50.0).alpha_m == Approx(3.0).epsilon(1e-15));
  CHECK(warm_model.rates(-65.0).alpha_n == Approx(0.3).epsilon(1e-15));
}

TEST_CASE("HH rates next to the singularities are continuous and match long double", "[cell]") {
  const HodgkinHuxley1952 model{HodgkinHuxleyParameters{}};
  std::vector<double> vms;
  for (const double centre : {-50.0, -65.0}) {
    vms.push_back(centre);
    for (int e = -16; e <= 0; ++e) {
      for (const double sign : {-1.0, 1.0}) vms.push_back(centre + sign * std::pow(10.0, e));
    }
    // Both sides of the vectorized form's switch at |x| = 0.25 (2.5 mV from the centre).
    for (const double d : {2.5, -2.5}) {
      for (int ulps = -4; ulps <= 4; ++ulps) vms.push_back(centre + d + ulps * 4e-15);
      vms.push_back(centre + d * (1 + 1e-9));
      vms.push_back(centre + d * (1 - 1e-9));
    }
    // A fine sweep across the whole neighbourhood.
    for (int i = -2000; i <= 2000; ++i) vms.push_back(centre + 5e-3 * i + 1.234e-7);
  }
  const auto worst = worst_relative_errors(model, vms);
  INFO("reference form: " << worst[0] << ", vectorized form: " << worst[1]);
  CHECK(worst[0] < 1e-14);
  // The vectorized beta_m = b^40 (b = e^(-v/720)) carries 40 times the error of libmvec's b.
  CHECK(worst[1] < 5e-14);

  // No jump where the vectorized form switches from series to quotient: across the switch
  // alpha_m and alpha_n change as the (smooth) reference form does, to rounding.
  for (const double centre : {-50.0, -65.0}) {
    for (const double d : {2.5, -2.5}) {
      std::vector<double> pair(16);  // a full vector: the vector path, not the scalar tail
      for (std::size_t i = 0; i < pair.size(); ++i) pair[i] = centre + d + (i % 2 == 0 ? -1e-12 : 1e-12);
      std::vector<GateRates> r(pair.size());
      model.rates_vectorized(pair.size(), pair.data(), r.data());
      const GateRates r0 = model.rates(pair[0]), r1 = model.rates(pair[1]);
      CHECK(std::abs((r[1].alpha_m - r[0].alpha_m) - (r1.alpha_m - r0.alpha_m)) < 1e-15);
      CHECK(std::abs((r[1].alpha_n - r[0].alpha_n) - (r1.alpha_n - r0.alpha_n)) < 1e-15);
    }
  }
}

TEST_CASE("HH rates match long double over the whole physiological range", "[cell]") {
  HodgkinHuxleyParameters p;
  p.temperature = 18.5;
  const HodgkinHuxley1952 model{p};
  std::vector<double> vms;
  for (int i = 0; i <= 25000; ++i) vms.push_back(-150.0 + 0.01 * i + 3.3e-6);
  const auto worst = worst_relative_errors(model, vms);
  INFO("reference form: " << worst[0] << ", vectorized form: " << worst[1]);
  CHECK(worst[0] < 1e-14);
  CHECK(worst[1] < 1e-13);
}
