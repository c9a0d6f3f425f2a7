#include "muscle_emg/cell/single_cell.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "muscle_emg/cell/cvode_cell_integrator.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

void check_finite(const CellModel& model, double t, const std::vector<double>& y) {
  for (std::size_t s = 0; s < y.size(); ++s)
    if (!std::isfinite(y[s]))
      throw RuntimeError(
          fmt::format("single cell: {} is {} at t = {:g} ms (the steps are too large for this "
                      "model: reduce fiber.dt_0d, or use cell.integrator: cvode)",
                      model.state_name(static_cast<int>(s)), y[s], t));
}

CellTrace solve_heun(const CellModel& model, const CellPulse& pulse, double end_time, double dt,
                     double sample_interval) {
  const auto n = static_cast<std::size_t>(model.state_count());
  const auto vm = static_cast<std::size_t>(model.vm_state());
  std::vector<double> y = model.initial_state();
  std::vector<double*> pointers(n);
  for (std::size_t s = 0; s < n; ++s) pointers[s] = &y[s];
  const auto steps = static_cast<long>(std::ceil(end_time / dt - 1e-9));
  const long every = std::max(1L, std::lround(sample_interval / dt));
  CellTrace trace;
  trace.times.push_back(0.0);
  trace.states.push_back(y);
  const double on = pulse.start, off = pulse.start + pulse.duration;
  for (long k = 0; k < steps; ++k) {
    const double ta = static_cast<double>(k) * dt, tb = ta + dt;
    const double overlap = std::max(0.0, std::min(tb, off) - std::max(ta, on));
    const double i_stim = !pulse.clamp && overlap > 0 ? pulse.amplitude * overlap / dt : 0.0;
    model.heun_step(ta, dt, 1, pointers.data(), i_stim != 0.0 ? &i_stim : nullptr);
    if (pulse.clamp && overlap > 0) y[vm] = pulse.amplitude;
    if ((k + 1) % every == 0 || k + 1 == steps) {
      check_finite(model, tb, y);
      trace.times.push_back(tb);
      trace.states.push_back(y);
    }
  }
  return trace;
}

// CVODE between consecutive sample times and pulse edges (restarted at each: the stimulus jumps
// at the edges); during a clamp Vm is set to the clamp value at each interval's ends, as the
// fiber solver's 0D part does after every step.
CellTrace solve_cvode(const CellModel& model, const CellIntegratorParameters& p, const CellPulse& pulse,
                      double end_time, double sample_interval) {
  const auto n = static_cast<std::size_t>(model.state_count());
  const auto vm = static_cast<std::size_t>(model.vm_state());
  CvodeCellIntegrator cvode(model, p.rtol, p.atol);
  std::vector<double> y = model.initial_state();
  std::vector<double*> pointers(n);
  for (std::size_t s = 0; s < n; ++s) pointers[s] = &y[s];
  CellTrace trace;
  trace.times.push_back(0.0);
  trace.states.push_back(y);
  const double on = pulse.start, off = pulse.start + pulse.duration;
  const auto samples = static_cast<long>(std::ceil(end_time / sample_interval - 1e-9));
  double t = 0.0;
  for (long k = 1; k <= samples; ++k) {
    const double sample = k == samples ? end_time : static_cast<double>(k) * sample_interval;
    while (t < sample) {
      // The next edge inside (t, sample], else the sample; intervals shorter than rounding are skipped.
      const double eps = 1e-12 * std::max(1.0, sample);
      double next = sample;
      for (const double edge : {on, off})
        if (edge > t + eps && edge < next - eps) next = edge;
      if (next - t <= eps) {
        t = next;
        break;
      }
      const bool active = t >= on - eps && t < off - eps;
      const double i_stim = active && !pulse.clamp ? pulse.amplitude : 0.0;
      if (active && pulse.clamp) y[vm] = pulse.amplitude;
      cvode.advance(t, next, 1, pointers.data(), i_stim != 0.0 ? &i_stim : nullptr);
      if (active && pulse.clamp) y[vm] = pulse.amplitude;
      t = next;
    }
    check_finite(model, t, y);
    trace.times.push_back(sample);
    trace.states.push_back(y);
  }
  return trace;
}

}  // namespace

CellTrace solve_single_cell(const CellModel& model, const CellIntegratorParameters& integrator,
                            const CellPulse& pulse, double end_time, double dt, double sample_interval) {
  MUSCLE_EMG_VERIFY(end_time > 0 && dt > 0 && sample_interval > 0, "single cell: times must be positive");
  if (integrator.kind == CellIntegratorParameters::Kind::cvode)
    return solve_cvode(model, integrator, pulse, end_time, sample_interval);
  return solve_heun(model, pulse, end_time, dt, sample_interval);
}

}  // namespace muscle_emg
