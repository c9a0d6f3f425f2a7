// One stimulated cell: the Heun kernels against SUNDIALS CVODE (BDF, rtol 1e-10), the
// independent reference: observed order, the action potential's landmarks, and temperature.
#include <catch2/catch.hpp>
#include <cmath>

#include "single_cell.hpp"

using muscle_emg::HodgkinHuxley1952;
using muscle_emg::HodgkinHuxleyParameters;
using namespace muscle_emg::test;

namespace {

constexpr double end_time = 12.0;         // [ms]
constexpr double sample_interval = 0.12;  // [ms], a multiple of every dt below
constexpr double rtol = 1e-10;

HodgkinHuxley1952 model_at(double temperature) {
  HodgkinHuxleyParameters p;
  p.temperature = temperature;
  return HodgkinHuxley1952{p};
}

/// Observed orders log2(e(dt)/e(dt/2)) over three halvings from dt0, against CVODE.
std::vector<double> observed_orders(const HodgkinHuxley1952& model, const Pulse& pulse, double dt0) {
  const Trace reference = solve_cvode(model, pulse, end_time, sample_interval, rtol);
  std::vector<double> errors;
  for (double dt = dt0; errors.size() < 4; dt /= 2) {
    errors.push_back(max_vm_difference(
        solve_heun(model, pulse, end_time, sample_interval, dt, Kernel::vectorized), reference));
  }
  std::vector<double> orders;
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    orders.push_back(std::log2(errors[i] / errors[i + 1]));
    UNSCOPED_INFO("dt " << dt0 / std::pow(2.0, i) << " ms: max |Vm - Vm_cvode| " << errors[i] << " mV, order "
                        << orders.back());
  }
  UNSCOPED_INFO("finest error " << errors.back() << " mV");
  return orders;
}

void check_landmarks(const ActionPotential& heun, const ActionPotential& cvode) {
  INFO("peak: Heun " << heun.peak_vm << " mV at " << heun.peak_time << " ms, CVODE " << cvode.peak_vm
                     << " mV at " << cvode.peak_time << " ms; duration Heun " << heun.duration()
                     << " ms, CVODE " << cvode.duration() << " ms");
  REQUIRE(cvode.peaks == 1);  // the pulse triggers exactly one action potential
  CHECK(heun.peaks == 1);
  CHECK(std::abs(heun.peak_vm - cvode.peak_vm) <= 1e-3 * std::abs(cvode.peak_vm));
  CHECK(std::abs(heun.peak_time - cvode.peak_time) <= 1e-3 * cvode.peak_time);
  CHECK(std::abs(heun.duration() - cvode.duration()) <= 1e-3 * cvode.duration());
}

}  // namespace

TEST_CASE("Heun converges to CVODE at second order (6.3 degC)", "[cell][cvode]") {
  const auto orders = observed_orders(model_at(6.3), Pulse{}, 0.012);
  for (const double order : orders) CHECK(order >= 1.9);
}

TEST_CASE("Action potential peak and timing match CVODE within 0.1 % at dt = 1.5 us", "[cell][cvode]") {
  const auto model = model_at(6.3);
  const Pulse pulse;
  const Trace cvode = solve_cvode(model, pulse, end_time, sample_interval, rtol);
  const Trace vectorized = solve_heun(model, pulse, end_time, sample_interval, 0.0015, Kernel::vectorized);
  const Trace reference = solve_heun(model, pulse, end_time, sample_interval, 0.0015, Kernel::reference);
  check_landmarks(vectorized.ap, cvode.ap);
  check_landmarks(reference.ap, cvode.ap);
  // The published shape: the peak near +30 mV (about 105 mV above rest), after ~2 ms.
  CHECK(cvode.ap.peak_vm - model.rest_state()[0] == Approx(105.0).margin(10.0));
  // Both kernels follow the same trajectory (they differ by rounding only).
  CHECK(max_vm_difference(vectorized, reference) < 1e-9);
}

TEST_CASE("A sub-threshold pulse gives no action potential, as in CVODE", "[cell][cvode]") {
  const auto model = model_at(6.3);
  const Pulse weak{0.3, 0.6, 2.0};
  const Trace cvode = solve_cvode(model, weak, end_time, sample_interval, rtol);
  const Trace heun = solve_heun(model, weak, end_time, sample_interval, 0.003, Kernel::vectorized);
  CHECK(cvode.ap.peaks == 0);
  CHECK(heun.ap.peaks == 0);
  CHECK(max_vm_difference(heun, cvode) < 1e-3);
}

TEST_CASE("Temperature: at 18.5 degC the action potential is faster and matches CVODE", "[cell][cvode]") {
  const auto cold = model_at(6.3), warm = model_at(18.5);
  const Pulse pulse;
  const Trace cold_ap = solve_cvode(cold, pulse, end_time, sample_interval, rtol);
  const Trace warm_ap = solve_cvode(warm, pulse, end_time, sample_interval, rtol);
  REQUIRE(warm_ap.ap.peaks == 1);
  // phi = 3^1.22 = 3.83: the action potential is much shorter and peaks earlier (and lower).
  CHECK(warm_ap.ap.duration() < 0.5 * cold_ap.ap.duration());
  CHECK(warm_ap.ap.peak_time < cold_ap.ap.peak_time);
  CHECK(warm_ap.ap.peak_vm < cold_ap.ap.peak_vm);
  check_landmarks(solve_heun(warm, pulse, end_time, sample_interval, 0.0015, Kernel::vectorized).ap,
                  warm_ap.ap);
  const auto orders = observed_orders(warm, pulse, 0.012);
  for (const double order : orders) CHECK(order >= 1.9);
}

TEST_CASE("Temperature scales time exactly: phi x3 with Cm / 3 is the same AP three times faster",
          "[cell][cvode]") {
  // With all rates times k and Cm / k, V_k(t) = V_1(k t) when the stimulus is compressed too.
  // This checks that the Q10 factor multiplies all six rates (and nothing else).
  HodgkinHuxleyParameters fast_parameters;
  fast_parameters.temperature = 16.3;  // phi = 3
  fast_parameters.capacitance = 1.0 / 3.0;
  const HodgkinHuxley1952 slow = model_at(6.3), fast{fast_parameters};
  REQUIRE(fast.parameters().rate_factor() == Approx(3.0).epsilon(1e-15));
  const Pulse pulse{0.36, 0.72, 20.0};
  const Trace slow_trace = solve_cvode(slow, pulse, 3.0 * 4.0, 3.0 * 0.04, rtol);
  const Trace fast_cvode = solve_cvode(fast, {0.12, 0.24, 20.0}, 4.0, 0.04, rtol);
  const Trace fast_heun = solve_heun(fast, {0.12, 0.24, 20.0}, 4.0, 0.04, 0.0005, Kernel::vectorized);
  REQUIRE(slow_trace.times.size() == fast_cvode.times.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < slow_trace.times.size(); ++i) {
    worst = std::max(worst, std::abs(slow_trace.states[i][0] - fast_cvode.states[i][0]));
  }
  INFO("max |V_fast(t) - V_slow(3t)| = " << worst << " mV");
  CHECK(worst < 1e-5);
  CHECK(fast_cvode.ap.peak_time == Approx(slow_trace.ap.peak_time / 3.0).epsilon(1e-6));
  CHECK(max_vm_difference(fast_heun, fast_cvode) < 0.05);
}
