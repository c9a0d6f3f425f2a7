// The motor_units.* scenario keys: units, defaults and the cross-key checks.
#include <catch2/catch.hpp>

#include "muscle_emg/motor/motor_units.hpp"
#include "muscle_emg/scenario/scenario.hpp"

using namespace muscle_emg;

namespace {

const ParameterRegistry& registry() {
  static const ParameterRegistry r = [] {
    ParameterRegistry p;
    MotorUnitParameters::declare(p);
    return p;
  }();
  return r;
}

MotorUnitParameters parse(const std::string& yaml) {
  return MotorUnitParameters::from(Scenario::from_text(yaml, "test.yaml", {}, registry()));
}

}  // namespace

TEST_CASE("motor-unit keys read with units and defaults", "[motor]") {
  const MotorUnitParameters p = parse(R"(
motor_units:
  enabled: true
  count: 40
  excitation:
    - {time: 0 ms, level: 0 %}
    - {time: 1 s, level: 60 %}
    - {time: 2 s, level: 60 %}
  recruitment: {peak_rate: 0.04 kHz, isi_cv: 0.1}
  innervation: {spread: 20 %}
  stimulus: {kind: clamp}
)");
  CHECK(p.enabled);
  CHECK(p.pool.count == 40);
  CHECK(p.pool.size_ratio == 10.0);
  REQUIRE(p.excitation.size() == 3);
  CHECK(p.excitation[1].time == Approx(1000.0));
  CHECK(p.excitation[1].level == Approx(0.6));
  CHECK(p.recruitment.peak_rate == Approx(40.0));
  CHECK(p.recruitment.minimum_rate == 8.0);
  CHECK(p.innervation.spread == Approx(0.2));
  CHECK(p.stimulus.kind == StimulusProtocol::Kind::clamp);
  CHECK(p.stimulus.duration == Approx(0.01));  // opendihu's clamp length when none is given
  CHECK(p.source == FiringSource::recruitment);
}

TEST_CASE("inconsistent motor-unit keys are located input errors", "[motor]") {
  CHECK_THROWS_AS(parse("motor_units: {enabled: true}\n"), InputError);  // no excitation
  CHECK_THROWS_AS(parse("motor_units:\n  excitation: [{time: 5 ms, level: 1 %}, {time: 1 ms, level: 2 %}]\n"),
                  InputError);
  CHECK_THROWS_AS(parse("motor_units: {firings: {source: csv}}\n"), InputError);           // no file
  CHECK_THROWS_AS(parse("motor_units: {recruitment: {peak_rate: 15 Hz}}\n"), InputError);  // PFR_n < MFR
  CHECK_THROWS_AS(parse("motor_units: {innervation: {centre: 0.98}}\n"), InputError);
  CHECK_THROWS_AS(parse("motor_units: {size_ratio: 5, size_basis: 1.02}\n"), InputError);
  try {
    parse("motor_units:\n  excitation:\n    - {time: 5 ms, level: 1 %}\n    - {time: 1 ms, level: 2 %}\n");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("motor_units.excitation[1].time"));
  }
}
