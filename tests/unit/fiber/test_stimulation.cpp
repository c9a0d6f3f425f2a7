// Stimulation: ownership, the charge-conserving mean current per step, clamps, scenario records.
#include <catch2/catch.hpp>
#include <vector>

#include "muscle_emg/fiber/monodomain_1d.hpp"
#include "muscle_emg/fiber/stimulation.hpp"
#include "muscle_emg/scenario/scenario.hpp"

using namespace muscle_emg;

TEST_CASE("stimulation: a pulse gives each step its mean current, so the charge is exact",
          "[fiber][stimulation]") {
  Stimulation s(GridBox{2, 0, 10, 3, 2, 5}, 20, 0.01);  // fibers i 2..4, j 0..1, nodes 10..14
  const int pulse = s.add_protocol({StimulusProtocol::Kind::current, 100.0, 0.25});
  CHECK_FALSE(s.schedule(1, 0, 12, 0.1, pulse));  // not owned
  CHECK_FALSE(s.schedule(2, 0, 15, 0.1, pulse));
  CHECK(s.schedule(3, 1, 12, 0.1, pulse));
  const PetscInt node = (3 - 2) + 3 * ((1 - 0) + 2 * (12 - 10));
  std::vector<double> i_stim(30, 0.0);
  double charge = 0;  // [uA/cm^2 ms]
  const double dt = 0.03;
  for (int k = 0; k < 20; ++k) {
    const bool any = s.current(k * dt, (k + 1) * dt, i_stim.data());
    for (PetscInt n = 0; n < 30; ++n)
      if (n != node) REQUIRE(i_stim[n] == 0.0);
    CHECK(any == (i_stim[node] != 0.0));
    charge += i_stim[node] * dt;
  }
  CHECK(charge == Approx(100.0 * 0.25).epsilon(1e-12));
  CHECK(s.pending() == 0);
}

TEST_CASE("stimulation: a clamp holds Vm during its window only", "[fiber][stimulation]") {
  Stimulation s(GridBox{0, 0, 0, 1, 1, 4}, 4, 0.01);
  const int clamp = s.add_protocol({StimulusProtocol::Kind::clamp, 20.0, 0.01});
  s.schedule(0, 0, 2, 0.5, clamp);
  std::vector<double> vm(4, -75.0);
  CHECK_FALSE(s.clamp(0.49, 0.495, vm.data()));
  CHECK(s.clamp(0.495, 0.5015, vm.data()));
  CHECK(vm[2] == 20.0);
  vm[2] = -10.0;
  CHECK_FALSE(s.clamp(0.51, 0.52, vm.data()));
  CHECK(vm[2] == -10.0);
  CHECK(vm[1] == -75.0);
}

TEST_CASE("stimulation: scenario records, all fibers at the innervation zone", "[fiber][stimulation]") {
  ParameterRegistry r;
  StimuliParameters::declare(r);
  const Scenario sc = Scenario::from_text(
      "fiber:\n  stimuli:\n    - {times: [1 ms, 2 ms], length: 0.3 mm}\n    - {fibers: [1, 0], times: [0.5 "
      "ms], "
      "kind: clamp}\n",
      "s.yaml", {}, r);
  const StimuliParameters p = StimuliParameters::from(sc, 2, 2);
  REQUIRE(p.stimuli.size() == 2);
  CHECK(p.stimuli[1].protocol.kind == StimulusProtocol::Kind::clamp);
  CHECK(p.stimuli[1].protocol.amplitude == 20.0);
  CHECK(p.stimuli[1].protocol.duration == Approx(0.01));
  Stimulation s(GridBox{0, 0, 0, 2, 2, 11}, 11, 0.01);  // 100 um elements
  s.schedule(p);
  // 4 fibers x 2 times x 3 nodes (4, 5, 6) + a clamp of the default 0.5 mm: nodes 3..7.
  CHECK(s.pending() == 4 * 2 * 3 + 5);
  std::vector<double> i_stim(44, 0.0);
  REQUIRE(s.current(1.0, 1.01, i_stim.data()));
  for (PetscInt k = 0; k < 11; ++k) CHECK(i_stim[4 * k] == (k >= 4 && k <= 6 ? 400.0 : 0.0));
  try {
    StimuliParameters::from(
        Scenario::from_text("fiber:\n  stimuli:\n    - {fibers: [5, 0], times: [1]}\n", "s.yaml", {}, r), 2,
        2);
    FAIL("a fiber outside the grid must be rejected");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("fiber.stimuli[0].fibers") != std::string::npos);
  }
}

TEST_CASE("fiber.conductivity: derived from volume.sigma_i and sigma_e along the fibers unless given",
          "[fiber]") {
  ParameterRegistry r;
  MonodomainParameters::declare(r);
  r.reals("volume.sigma_i", Dimension::conductivity, {8.93, 0.893}, Range::non_negative(1000), "sigma_i.");
  r.reals("volume.sigma_e", Dimension::conductivity, {6.7, 6.7}, Range::positive(1000), "sigma_e.");
  auto parse = [&](const std::string& text) {
    return MonodomainParameters::from(Scenario::from_text(text, "s.yaml", {}, r));
  };
  CHECK(parse("fiber: {}\n").conductivity == Approx(8.93 * 6.7 / (8.93 + 6.7)));  // 3.828
  CHECK(parse("fiber: {}\n").conductivity == Approx(3.828).epsilon(1e-4));
  CHECK(parse("volume: {sigma_i: [4, 1], sigma_e: [4, 4]}\n").conductivity == Approx(2.0));
  CHECK(parse("volume: {sigma_i: [4, 1]}\nfiber: {conductivity: 1.5}\n").conductivity == Approx(1.5));
  CHECK_THROWS_WITH(parse("volume: {sigma_i: [0, 0]}\n"), Catch::Contains("volume.sigma_i"));
}
