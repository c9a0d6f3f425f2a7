#include "muscle_emg/fiber/fiber_excitability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

bool fiber_fires(const CellModel& cell, const MonodomainParameters& diffusion,
                 const SplittingParameters& splitting, const StimulusProtocol& protocol,
                 const TestFiber& fiber) {
  const auto elements =
      std::max<PetscInt>(4, static_cast<PetscInt>(std::llround(fiber.length / fiber.element_length)));
  const PetscInt nodes = elements + 1;
  const double h = fiber.length / static_cast<double>(elements);
  PetscDm dm;
  MUSCLE_EMG_PETSC(DMDACreate3d(PETSC_COMM_SELF, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE,
                                DMDA_STENCIL_STAR, 1, 1, nodes, 1, 1, 1, 1, 1, nullptr, nullptr, nullptr,
                                dm.out()));
  MUSCLE_EMG_PETSC(DMSetUp(dm));
  set_dmda_coordinates(dm, [h](PetscInt, PetscInt, PetscInt k) {
    return Point3{0.0, 0.0, h * static_cast<double>(k)};
  });
  MonodomainParameters d = diffusion;
  d.solver = MonodomainParameters::Solver::thomas;
  Stimulation stimulation(GridBox{0, 0, 0, 1, 1, nodes}, nodes, h);
  const double centre = std::clamp(fiber.position, 0.0, 1.0) * static_cast<double>(elements);
  stimulation.schedule_centred(0, 0, centre, 0.0, stimulation.add_protocol(protocol));
  OperatorSplitting solver(dm, cell, d, splitting, stimulation);
  const double threshold = cell.firing_threshold();
  // The nodes a quarter of the fiber to either side of the stimulus; a side without that much
  // fiber counts as fired.
  const double quarter = 0.25 * static_cast<double>(elements);
  const auto left = static_cast<PetscInt>(std::floor(centre - quarter));
  const auto right = static_cast<PetscInt>(std::ceil(centre + quarter));
  bool left_fired = left<0, right_fired = right> elements;
  const auto steps = static_cast<long>(std::ceil(fiber.window / splitting.dt_splitting));
  for (long s = 0; s < steps && !(left_fired && right_fired); ++s) {
    solver.step();
    VecReadView vm(solver.vm());
    if (!left_fired) left_fired = vm[static_cast<std::size_t>(left)] > threshold;
    if (!right_fired) right_fired = vm[static_cast<std::size_t>(right)] > threshold;
  }
  return left_fired && right_fired;
}

double fiber_threshold(const CellModel& cell, const MonodomainParameters& diffusion,
                       const SplittingParameters& splitting, StimulusProtocol protocol,
                       const TestFiber& fiber, double tolerance, double max_amplitude) {
  MUSCLE_EMG_VERIFY(protocol.kind == StimulusProtocol::Kind::current,
                    "fiber_threshold: a current pulse only");
  auto fires = [&](double amplitude) {
    protocol.amplitude = amplitude;
    return fiber_fires(cell, diffusion, splitting, protocol, fiber);
  };
  double hi = 10.0;
  while (!fires(hi)) {
    hi *= 4.0;
    if (hi > max_amplitude) return std::numeric_limits<double>::infinity();
  }
  double lo = 0.0;
  while (hi - lo > tolerance * hi) {
    const double mid = 0.5 * (lo + hi);
    (fires(mid) ? hi : lo) = mid;
  }
  return hi;
}

namespace {

// The stimulus at `position` (fraction of the length): at an end the threshold is lower.
TestFiber test_fiber(const ExcitabilitySetup& s, double position = 0.5) {
  TestFiber f;
  f.position = position;
  f.element_length = s.element_length;
  f.length = std::min(s.fiber_length, 2.0);  // longer fibers add nothing but cost
  return f;
}

// A pulse far above the threshold of any excitable setting of a model (10x the default's
// charge): when it does not fire, the membrane cannot.
const StimulusProtocol strong{StimulusProtocol::Kind::current, 2000.0, 0.5, 0.1};

// True also when the steps blow up on the test fiber: the run itself reports that, located.
bool fires(const ExcitabilitySetup& s, const CellModel& cell, const StimulusProtocol& p,
           double position = 0.5) {
  try {
    return fiber_fires(cell, s.diffusion, s.splitting, p, test_fiber(s, position));
  } catch (const RuntimeError&) {
    return true;
  }
}

std::string describe(const StimulusProtocol& p) {
  if (p.kind == StimulusProtocol::Kind::clamp)
    return fmt::format("a clamp at {:g} mV for {:g} ms over {:g} mm", p.amplitude, p.duration, 10 * p.length);
  return fmt::format("{:g} uA/cm^2 for {:g} ms over {:g} mm", p.amplitude, p.duration, 10 * p.length);
}

// The highest temperature [degC] (to 0.5 degC), from the model's default up to the set one, at
// which the strong pulse fires the test fiber; NaN when it does not fire at the default either.
double highest_firing_temperature(const ExcitabilitySetup& s) {
  const int T = s.cell.temperature_parameter();
  double lo = s.cell.default_parameter(T), hi = s.cell.parameter(T);
  if (!fires(s, s.cell.with_parameter(T, lo), strong)) return std::nan("");
  while (hi - lo > 0.5) {
    const double mid = 0.5 * (lo + hi);
    (fires(s, s.cell.with_parameter(T, mid), strong) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

std::string unexcitable_warning(const ExcitabilitySetup& s) {
  if (fires(s, s.cell, strong)) return {};
  if (!s.cell.has_temperature()) {
    return fmt::format(
        "warning: cell.parameters: no stimulus fires a fiber of the {} model with these parameters, not even "
        "{} "
        "(the membrane is not excitable; see docs/cell.md)",
        s.cell.name(), describe(strong));
  }
  const int T = s.cell.temperature_parameter();
  const double highest = highest_firing_temperature(s);
  return fmt::format(
      "warning: {}: {:g} degC: no stimulus fires a fiber of the {} model, not even {} (heat block: at this "
      "temperature its rates inactivate the sodium current before an action potential can grow){} (see "
      "docs/cell.md)",
      s.temperature_key, s.cell.parameter(T), s.cell.name(), describe(strong),
      std::isfinite(highest)
          ? fmt::format("; with these constants fibers fire up to about {:.3g} degC", highest)
          : fmt::format("; with these constants it does not fire at {:g} degC either",
                        s.cell.default_parameter(T)));
}

namespace {

// A temperature parameter's value in its model's units (CellML celsius or kelvin).
std::string temperature_text(const CellModel& cell, int parameter) {
  const std::string units = cell.parameter_units(parameter);
  const char* unit = units == "kelvin" ? "K" : units == "celsius" ? "degC" : nullptr;
  return unit ? fmt::format("{:g} {}", cell.parameter(parameter), unit)
              : fmt::format("{:g} ({})", cell.parameter(parameter), units);
}

}  // namespace

std::vector<std::string> stimulus_warnings(const ExcitabilitySetup& s,
                                           const std::vector<TriedStimulus>& tried) {
  std::vector<std::string> warnings;
  bool blocked = false;
  for (const auto& [key, protocol, position] : tried) {
    if (fires(s, s.cell, protocol, position)) continue;
    if (!blocked) {
      const std::string unexcitable = unexcitable_warning(s);
      if (!unexcitable.empty()) {
        blocked = true;
        warnings.insert(warnings.begin(), unexcitable);
      }
    }
    if (blocked) continue;
    std::string threshold;
    if (protocol.kind == StimulusProtocol::Kind::current && protocol.amplitude > 0) {
      double t = 0;
      try {
        t = fiber_threshold(s.cell, s.diffusion, s.splitting, protocol, test_fiber(s, position), 0.02);
      } catch (const RuntimeError&) {
        continue;  // a stronger pulse blows the steps up: the run reports that
      }
      threshold = fmt::format(
          " (its threshold here is about {:.3g} uA/cm^2; raise amplitude, duration or length)", t);
    }
    const std::string temperature =
        s.cell.has_temperature() ? " and " + temperature_text(s.cell, s.cell.temperature_parameter()) : "";
    warnings.push_back(
        fmt::format("warning: {}: {} does not fire a fiber of this model at {:g} um elements{}{}", key,
                    describe(protocol), 1e4 * s.element_length, temperature, threshold));
  }
  return warnings;
}

}  // namespace muscle_emg
