// The stimulus means the same at any element size: the footprint injects amplitude x length
// exactly, the threshold of a fiber does not depend on h, the defaults fire at every usual h,
// and the threshold agrees with independent criteria: CVODE's single cell for a stimulus much
// longer than the space constant (the space-clamped limit), and the point-source limit
// (amplitude x length constant) for a stimulus much shorter than it.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "../cell/single_cell.hpp"
#include "muscle_emg/fiber/fiber_excitability.hpp"

using namespace muscle_emg;

namespace {

TestFiber fiber(double h, double length = 1.0) {
  TestFiber f;
  f.element_length = h;
  f.length = length;
  return f;
}

double threshold(double duration, double length, double h, double fiber_length = 1.0) {
  StimulusProtocol p;
  p.duration = duration;
  p.length = length;
  return fiber_threshold(hodgkin_huxley_cell_model(), MonodomainParameters{}, SplittingParameters{}, p,
                         fiber(h, fiber_length), 0.005);
}

}  // namespace

TEST_CASE("stimulus footprint: the covered control volumes add up to the stimulus length",
          "[fiber][stimulation]") {
  for (const double h : {0.02, 0.01, 0.0037}) {
    const PetscInt nodes = 101;
    const double fiber_length = h * (nodes - 1);
    for (const double length : {0.1 * h, 0.5 * h, h, 2.3 * h, 5.0 * h, 0.05}) {
      for (const double centre :
           {0.0, 0.3 * h, 0.5 * fiber_length, 0.5 * fiber_length + 0.37 * h, fiber_length}) {
        const StimulusFootprint f = StimulusFootprint::of(centre, length, h, nodes);
        double covered = 0.0;
        for (std::size_t n = 0; n < f.weight.size(); ++n) {
          const PetscInt k = f.first + static_cast<PetscInt>(n);
          const double volume = (k == 0 || k == nodes - 1) ? h / 2 : h;
          REQUIRE(f.weight[n] > 0.0);
          REQUIRE(f.weight[n] <= 1.0);
          covered += f.weight[n] * volume;
        }
        CHECK(covered == Approx(std::min(length, fiber_length)).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("stimulus: the defaults excite the default fiber at any element size, the old ones did not",
          "[fiber][stimulation]") {
  const HodgkinHuxleyParameters cell;
  const MonodomainParameters diffusion;
  const SplittingParameters splitting;
  for (const double h : {0.02, 0.01, 0.005, 0.0025}) {
    CAPTURE(h);
    CHECK(fiber_fires(hodgkin_huxley_cell_model(cell), diffusion, splitting, StimulusProtocol{}, fiber(h)));
    // The former fiber.stimuli default: 400 uA/cm^2 for 0.1 ms on one node (0.1 mm at 100 um).
    CHECK_FALSE(fiber_fires(hodgkin_huxley_cell_model(cell), diffusion, splitting,
                            {StimulusProtocol::Kind::current, 400.0, 0.1, 0.01}, fiber(h)));
  }
  // A clamp of the default length and opendihu's 20 mV for 0.01 ms fires too.
  CHECK(fiber_fires(hodgkin_huxley_cell_model(cell), diffusion, splitting,
                    {StimulusProtocol::Kind::clamp, 20.0, 0.01, 0.05}, fiber(0.01)));
}

TEST_CASE("stimulus: the threshold does not depend on the element size", "[fiber][stimulation]") {
  // 0.25 ms over 0.5 mm (the default pulse): measured 151.2, 151.2, 151.9 uA/cm^2.
  const double coarse = threshold(0.25, 0.05, 0.02), mid = threshold(0.25, 0.05, 0.01),
               fine = threshold(0.25, 0.05, 0.005);
  std::printf("threshold 0.25 ms over 0.5 mm at h = 200, 100, 50 um: %.1f %.1f %.1f uA/cm^2\n", coarse, mid,
              fine);
  CHECK(coarse == Approx(fine).epsilon(0.02));
  CHECK(mid == Approx(fine).epsilon(0.02));
  CHECK(fine > 120.0);  // the default 400 uA/cm^2 is 2.6x this
  CHECK(fine < 180.0);
  // A stimulus shorter than one element (0.1 mm at h = 200 um) still injects its charge.
  CHECK(threshold(0.1, 0.01, 0.02) == Approx(threshold(0.1, 0.01, 0.005)).epsilon(0.03));
}

TEST_CASE("stimulus: threshold against independent limits (CVODE single cell, point source)",
          "[fiber][stimulation]") {
  // Long stimulus (1 cm on a 2 cm fiber, 10 space constants): the space-clamped membrane, whose
  // threshold CVODE finds for one cell; the fiber's lies slightly above it (the ends of the
  // stimulated stretch leak current into the rest of the fiber).
  const HodgkinHuxley1952 model(HodgkinHuxleyParameters{});
  const double duration = 0.25;
  double lo = 0.0, hi = 200.0;
  while (hi - lo > 0.002 * hi) {
    const double mid = 0.5 * (lo + hi);
    const test::Trace t = test::solve_cvode(model, {0.0, duration, mid}, 10.0, 0.05, 1e-8);
    (std::isfinite(t.ap.rise_time) ? hi : lo) = mid;
  }
  const double space_clamped = hi;
  const double long_stimulus = threshold(duration, 1.0, 0.01, 2.0);
  std::printf("threshold 0.25 ms: CVODE single cell %.2f, fiber with 1 cm stimulus %.2f uA/cm^2\n",
              space_clamped, long_stimulus);
  CHECK(long_stimulus >= space_clamped * 0.99);
  CHECK(long_stimulus <= space_clamped * 1.05);
  // Short stimulus (0.05 and 0.1 mm, far below the 1 mm space constant): a point source, so
  // the threshold charge amplitude x length is the same.
  const double a = threshold(duration, 0.005, 0.0025), b = threshold(duration, 0.01, 0.0025);
  std::printf("threshold x length: 0.05 mm %.3f, 0.1 mm %.3f uA/cm\n", a * 0.005, b * 0.01);
  CHECK(a * 0.005 == Approx(b * 0.01).epsilon(0.03));
}

TEST_CASE("heat block: the default membrane fires a fiber at 32 degC, not at 34 degC",
          "[fiber][stimulation]") {
  const StimulusProtocol strong{StimulusProtocol::Kind::current, 2000.0, 0.5, 0.1};
  HodgkinHuxleyParameters cell;
  cell.temperature = 32.0;
  CHECK(fiber_fires(hodgkin_huxley_cell_model(cell), MonodomainParameters{}, SplittingParameters{}, strong,
                    fiber(0.01)));
  cell.temperature = 34.0;
  CHECK_FALSE(fiber_fires(hodgkin_huxley_cell_model(cell), MonodomainParameters{}, SplittingParameters{},
                          strong, fiber(0.01)));
  cell.temperature = 37.0;
  CHECK_FALSE(fiber_fires(hodgkin_huxley_cell_model(cell), MonodomainParameters{}, SplittingParameters{},
                          StimulusProtocol{}, fiber(0.01)));
}

TEST_CASE("stimulus at a fiber end: its threshold is that of its mirror image in the middle",
          "[fiber][stimulation]") {
  // The sealed end (no flux) is a mirror: a stimulus of length L at the end of a fiber of length
  // F acts as one of length 2 L in the middle of a fiber of length 2 F. So the end's threshold
  // follows from the middle's, and is lower than that of the same stimulus in the middle (its
  // current spreads one way only). The warning before a run tries each stimulus where it is.
  StimulusProtocol p;
  auto at = [&](double position, double length, double fiber_length) {
    p.length = length;
    TestFiber f = fiber(0.01, fiber_length);
    f.position = position;
    return fiber_threshold(hodgkin_huxley_cell_model(), MonodomainParameters{}, SplittingParameters{}, p, f,
                           0.005);
  };
  const double end = at(0.0, 0.05, 1.0), far_end = at(1.0, 0.05, 1.0);
  const double mirror = at(0.5, 0.1, 2.0), middle = at(0.5, 0.05, 1.0);
  std::printf(
      "threshold 0.5 mm, 0.25 ms: at the end %.2f (far end %.2f), mirror image %.2f, middle %.2f uA/cm^2\n",
      end, far_end, mirror, middle);
  CHECK(end == Approx(mirror).epsilon(0.02));
  CHECK(far_end == Approx(end).epsilon(0.01));
  CHECK(end < 0.8 * middle);
  p.amplitude = 0.5 * (end + middle);  // fires at the end, not in the middle
  TestFiber f = fiber(0.01);
  f.position = 0.0;
  CHECK(fiber_fires(hodgkin_huxley_cell_model(), MonodomainParameters{}, SplittingParameters{}, p, f));
  f.position = 0.5;
  CHECK_FALSE(fiber_fires(hodgkin_huxley_cell_model(), MonodomainParameters{}, SplittingParameters{}, p, f));
}
