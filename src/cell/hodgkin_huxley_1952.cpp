// The Hodgkin-Huxley 1952 model: parameters and the vectorized Heun kernel. This file is
// compiled with ${MUSCLE_EMG_KERNEL_FLAGS} (-O3 -ffast-math -fopenmp-simd -march=native); the
// reference formulation (rhs, rates, scalar kernel) lives in hodgkin_huxley_1952_reference.cpp,
// compiled without them.
#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"

#include <cmath>
#include <string>

#include "exprel_inverse.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

// ---------------------------------------------------------------- parameters

void HodgkinHuxleyParameters::declare(ParameterRegistry& r) {
  r.real("cell.temperature", Dimension::temperature, 6.3, Range::between(-20, 50),
         "hodgkin_huxley_1952 only: Temperature of the cells; all gating rates scale by q10^((T - "
         "reference_temperature)/10).");
  r.real("cell.q10", Dimension::none, 3.0, Range::between(1, 10),
         "hodgkin_huxley_1952 only: Factor by which the gating rates grow per 10 degC (Hodgkin-Huxley 1952: "
         "3); 1 to 10 (measured "
         "Q10s of channel gating lie between 1.5 and 6).");
  r.real("cell.reference_temperature", Dimension::temperature, 6.3, Range::between(-20, 50),
         "hodgkin_huxley_1952 only: Temperature at which the gating rates are the published ones "
         "(Hodgkin-Huxley: 6.3 degC).");
  r.real("cell.capacitance", Dimension::capacitance_density, 1.0, Range::between(0.01, 100),
         "Membrane capacitance Cm per membrane area (the default is Hodgkin-Huxley's; any other cell.model "
         "takes its own Cm unless this is given); 0.01 to 100 uF/cm^2 (every lipid membrane has about 1).");
  r.real("cell.g_na", Dimension::conductance_density, 120.0, Range::non_negative(1e4),
         "hodgkin_huxley_1952 only: Maximal sodium conductance g_Na per membrane area; at most 10^4 mS/cm^2 "
         "(80 times "
         "Hodgkin-Huxley's; no membrane has more).");
  r.real("cell.g_k", Dimension::conductance_density, 36.0, Range::non_negative(1e4),
         "hodgkin_huxley_1952 only: Maximal potassium conductance g_K per membrane area; at most 10^4 "
         "mS/cm^2, as g_Na.");
  r.real("cell.g_l", Dimension::conductance_density, 0.3, Range::non_negative(1e4),
         "hodgkin_huxley_1952 only: Leak conductance g_L per membrane area; at most 10^4 mS/cm^2, as g_Na.");
  r.real("cell.resting_potential", Dimension::voltage, -75.0, Range::between(-200, 100),
         "hodgkin_huxley_1952 only: Resting potential E_R; the rates are functions of Vm - E_R and the "
         "reversal potentials offsets "
         "from it.");
  r.real("cell.e_na_offset", Dimension::voltage, 115.0, Range::magnitude(500),
         "hodgkin_huxley_1952 only: Sodium reversal potential minus E_R; within 500 mV (a Nernst potential "
         "of a 10^8-fold "
         "concentration ratio).");
  r.real("cell.e_k_offset", Dimension::voltage, -12.0, Range::magnitude(500),
         "hodgkin_huxley_1952 only: Potassium reversal potential minus E_R; within 500 mV, as e_na_offset.");
  r.real("cell.e_l_offset", Dimension::voltage, 10.613, Range::magnitude(500),
         "hodgkin_huxley_1952 only: Leak reversal potential minus E_R (10.613 mV: zero net current at rest); "
         "within 500 mV, as "
         "e_na_offset.");
}

HodgkinHuxleyParameters HodgkinHuxleyParameters::from(const ScenarioView& s) {
  HodgkinHuxleyParameters p;
  p.temperature = s.real("cell.temperature");
  p.q10 = s.real("cell.q10");
  p.reference_temperature = s.real("cell.reference_temperature");
  p.capacitance = s.real("cell.capacitance");
  p.g_na = s.real("cell.g_na");
  p.g_k = s.real("cell.g_k");
  p.g_l = s.real("cell.g_l");
  p.resting_potential = s.real("cell.resting_potential");
  p.e_na_offset = s.real("cell.e_na_offset");
  p.e_k_offset = s.real("cell.e_k_offset");
  p.e_l_offset = s.real("cell.e_l_offset");
  try {  // the fibers start at rest: a membrane without a rest state fails before the run, here
    HodgkinHuxley1952(p).rest_state();
  } catch (const std::exception&) {
    s.fail("cell",
           "these conductances and reversal potentials give no rest state (no potential near E_R where the "
           "ionic current is zero)",
           "cell.g_na, g_k, g_l and e_*_offset nearer Hodgkin-Huxley's 120, 36, 0.3 mS/cm^2 and 115, -12, "
           "10.613 mV");
  }
  return p;
}

double HodgkinHuxleyParameters::rate_factor() const {
  return std::pow(q10, (temperature - reference_temperature) / 10.0);
}

HodgkinHuxley1952::HodgkinHuxley1952(const HodgkinHuxleyParameters& p)
    : parameters_(p), phi_(p.rate_factor()), inv_cm_(1.0 / p.capacitance) {
  MUSCLE_EMG_VERIFY(p.capacitance > 0.0, "the membrane capacitance must be positive");
  MUSCLE_EMG_VERIFY(p.q10 > 0.0, "q10 must be positive");
}

// ---------------------------------------------------------------- the vectorized kernel

namespace {

/// What the kernel reads per rate evaluation, copied by value so that the loop sees constants.
struct KernelConstants {
  double phi, e_r, e_na, e_k, e_l, g_na, g_k, g_l, inv_cm;
};

KernelConstants kernel_constants(const HodgkinHuxleyParameters& p, double phi, double inv_cm) {
  return {phi, p.resting_potential, p.e_na(), p.e_k(), p.e_l(), p.g_na, p.g_k, p.g_l, inv_cm};
}

constexpr double exp_half = 1.6487212707001281468;                 // e^0.5
constexpr double exp_minus_three_halves = 0.22313016014842982893;  // e^-1.5

/// The six rates. Shared (the production form): two exponentials, a = e^((25 - v)/10) and
/// b = e^(-v/720), whose powers b^40, b^36 and b^9 are e^(-v/18), e^(-v/20) and e^(-v/80).
/// Not shared: six exponentials, the textbook form (kept for the benchmark's comparison).
template <bool shared>
[[gnu::always_inline]] inline GateRates kernel_rates(const KernelConstants& c, double vm) {
  const double v = vm - c.e_r;
  const double x_m = (25.0 - v) * 0.1;
  const double x_n = (10.0 - v) * 0.1;
  const double a = std::exp(x_m);
  if constexpr (shared) {
    const double b = std::exp(v * (-1.0 / 720.0));
    const double b2 = b * b, b4 = b2 * b2, b8 = b4 * b4, b9 = b8 * b;
    const double b18 = b9 * b9, b36 = b18 * b18, b40 = b36 * b4;
    return {c.phi * exprel::blend(x_m, a),
            c.phi * 4.0 * b40,
            c.phi * 0.07 * b36,
            c.phi / (a * exp_half + 1.0),
            c.phi * 0.1 * exprel::blend(x_n, a * exp_minus_three_halves),
            c.phi * 0.125 * b9};
  } else {
    return {c.phi * exprel::blend(x_m, a),
            c.phi * 4.0 * std::exp(v * (-1.0 / 18.0)),
            c.phi * 0.07 * std::exp(v * (-1.0 / 20.0)),
            c.phi / (std::exp((30.0 - v) * 0.1) + 1.0),
            c.phi * 0.1 * exprel::blend(x_n, std::exp(x_n)),
            c.phi * 0.125 * std::exp(v * (-1.0 / 80.0))};
  }
}

struct Derivatives {
  double vm, m, h, n;
};

template <bool shared>
[[gnu::always_inline]] inline Derivatives derivatives(const KernelConstants& c, double vm, double m, double h,
                                                      double n, double i_stim) {
  const GateRates r = kernel_rates<shared>(c, vm);
  const double m3 = m * m * m;
  const double n2 = n * n;
  const double i_ion =
      c.g_na * m3 * h * (vm - c.e_na) + c.g_k * (n2 * n2) * (vm - c.e_k) + c.g_l * (vm - c.e_l);
  return {(i_stim - i_ion) * c.inv_cm, r.alpha_m - (r.alpha_m + r.beta_m) * m,
          r.alpha_h - (r.alpha_h + r.beta_h) * h, r.alpha_n - (r.alpha_n + r.beta_n) * n};
}

template <bool with_stimulus, bool shared>
void heun_loop(const KernelConstants c, double dt, std::size_t count, double* __restrict vm,
               double* __restrict m, double* __restrict h, double* __restrict n,
               const double* __restrict i_stim) {
  const double half_dt = 0.5 * dt;
#pragma omp simd
  for (std::size_t i = 0; i < count; ++i) {
    const double s = with_stimulus ? i_stim[i] : 0.0;
    const double v0 = vm[i], m0 = m[i], h0 = h[i], n0 = n[i];
    const Derivatives d0 = derivatives<shared>(c, v0, m0, h0, n0, s);
    const Derivatives d1 =
        derivatives<shared>(c, v0 + dt * d0.vm, m0 + dt * d0.m, h0 + dt * d0.h, n0 + dt * d0.n, s);
    vm[i] = v0 + half_dt * (d0.vm + d1.vm);
    m[i] = m0 + half_dt * (d0.m + d1.m);
    h[i] = h0 + half_dt * (d0.h + d1.h);
    n[i] = n0 + half_dt * (d0.n + d1.n);
  }
}

/// Both loop variants exist so that the stimulus test is outside the loop.
template <bool shared>
void heun_step_with(const KernelConstants& c, double dt, std::size_t count, double* vm, double* m, double* h,
                    double* n, const double* i_stim) {
  if (i_stim != nullptr) {
    heun_loop<true, shared>(c, dt, count, vm, m, h, n, i_stim);
  } else {
    heun_loop<false, shared>(c, dt, count, vm, m, h, n, nullptr);
  }
}

}  // namespace

void HodgkinHuxley1952::heun_step(double dt, std::size_t count, double* vm, double* m, double* h, double* n,
                                  const double* i_stim) const {
  heun_step_with<true>(kernel_constants(parameters_, phi_, inv_cm_), dt, count, vm, m, h, n, i_stim);
}

void HodgkinHuxley1952::heun_step_unshared(double dt, std::size_t count, double* vm, double* m, double* h,
                                           double* n, const double* i_stim) const {
  heun_step_with<false>(kernel_constants(parameters_, phi_, inv_cm_), dt, count, vm, m, h, n, i_stim);
}

void HodgkinHuxley1952::rates_vectorized(std::size_t count, const double* __restrict vm,
                                         GateRates* __restrict out) const {
  const KernelConstants c = kernel_constants(parameters_, phi_, inv_cm_);
#pragma omp simd
  for (std::size_t i = 0; i < count; ++i) out[i] = kernel_rates<true>(c, vm[i]);
}

std::string HodgkinHuxley1952::kernel_build() {
  std::string isa = "scalar x86-64";
#if defined(__AVX512F__)
  isa = "AVX-512F";
#elif defined(__AVX2__)
  isa = "AVX2";
#endif
#if defined(__FAST_MATH__)
  const char* math = ", -ffast-math: exp from glibc libmvec (vector variants _ZGV*_exp)";
#else
  const char* math = ", no -ffast-math: scalar libm exp";
#endif
  return std::string("g++ ") + __VERSION__ + ", " + isa + math;
}

}  // namespace muscle_emg
