// The scenario: declared keys, defaults, units, and the located error for every kind of bad input.
#include <catch2/catch.hpp>

#include <fstream>
#include <limits>

#include "muscle_emg/scenario/scenario.hpp"

using namespace muscle_emg;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

ParameterRegistry test_registry() {
  ParameterRegistry r;
  r.real("cell.temperature", Dimension::temperature, 6.3, Range::between(-10, 50), "Temperature.");
  r.real("time.dt", Dimension::time, 1e-3, Range::positive(1e3), "Step.");
  r.integer("fibers.count_x", 7, Range::at_least(2, 1000), "Fibers in x.");
  r.boolean("output.fibers", true, "Write fibers.");
  r.choice("geometry.shape", {"cuboid", "spindle"}, "cuboid", "Shape.");
  r.reals("probe.positions", Dimension::length, {}, Range::non_negative(100), "Positions.");
  r.string("output.directory", std::string("out"), "Directory.");
  r.real("geometry.length", Dimension::length, std::nullopt, Range::positive(100), "Length (required).");
  r.real("fiber.level", Dimension::fraction, 0.5, Range::between(0, 1), "A fraction.");
  r.records("fiber.stimuli", "Stimuli.");
  r.real("fiber.stimuli[].time", Dimension::time, std::nullopt, Range::non_negative(1e3), "Time.");
  r.real("fiber.stimuli[].amplitude", Dimension::current_density, 40.0, Range::magnitude(1e5), "Amplitude.");
  return r;
}

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const ParameterRegistry r = test_registry();
  try {
    Scenario::from_text(text, "s.yaml", overrides, r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("values, defaults and units", "[scenario]") {
  const ParameterRegistry r = test_registry();
  const Scenario s = Scenario::from_text(
      "geometry:\n  length: 14.8 cm\ntime:\n  dt: 1.5 us\nprobe:\n  positions: [1 mm, 2 cm]\n"
      "fiber:\n  stimuli:\n    - time: 1 ms\n    - {time: 2 ms, amplitude: 10}\n",
      "s.yaml", {"cell.temperature=18.5", "fibers.count_x=10"}, r);
  CHECK(s.real("geometry.length") == Approx(14.8));
  CHECK(s.real("time.dt") == Approx(1.5e-3));
  CHECK(s.real("cell.temperature") == Approx(18.5));
  CHECK(s.integer("fibers.count_x") == 10);
  CHECK(s.boolean("output.fibers"));
  CHECK(s.string("geometry.shape") == "cuboid");
  CHECK(Scenario::from_text("geometry: {length: 1 cm}\noutput: {directory: }\n", "s.yaml", {}, r)
            .string("output.directory")
            .empty());
  CHECK(Scenario::from_text("geometry: {length: 1 cm}\n", "s.yaml", {"output.directory="}, r)
            .string("output.directory")
            .empty());
  CHECK_FALSE(s.given("geometry.shape"));
  CHECK_THAT(s.reals("probe.positions"), Catch::Matchers::Approx(std::vector<double>{0.1, 2.0}));
  const auto stimuli = s.records("fiber.stimuli");
  REQUIRE(stimuli.size() == 2);
  CHECK(stimuli[0].real("amplitude") == Approx(40.0));
  CHECK(stimuli[1].real("time") == Approx(2.0));
  CHECK(stimuli[1].path("time") == "fiber.stimuli[1].time");
  const auto echo = s.resolved();
  CHECK(echo["time"]["dt"].get<double>() == Approx(1.5e-3));
  CHECK(echo["fiber"]["stimuli"][1]["amplitude"].get<double>() == Approx(10.0));
}

TEST_CASE("every kind of bad input names file, line, column and key", "[scenario]") {
  const std::string ok = "geometry:\n  length: 2 cm\n";
  SECTION("YAML syntax error, with its line") {
    CHECK_THAT(error_of("geometry:\n  length: [1, 2\n"),
               Contains("s.yaml:3:") && Contains("YAML syntax error"));
  }
  SECTION("wrong type") {
    CHECK(error_of(ok + "fibers:\n  count_x: seven\n") ==
          "s.yaml:4:12: fibers.count_x: 'seven' is not an integer (expected integer)");
    CHECK_THAT(error_of(ok + "output:\n  fibers: maybe\n"),
               Contains("s.yaml:4:11: output.fibers") && Contains("expected true or false"));
    CHECK_THAT(error_of(ok + "fibers: 3\n"), Contains("s.yaml:3:9: fibers: section is '3'"));
  }
  SECTION("out of range") {
    CHECK(error_of(ok + "cell:\n  temperature: 80\n") ==
          "s.yaml:4:16: cell.temperature: '80' is out of range (expected in [-10, 50] degC)");
    CHECK_THAT(error_of(ok + "time:\n  dt: -1 us\n"),
               Contains("time.dt") && Contains("expected in (0, 1000] ms"));
  }
  SECTION("wrong unit") {
    CHECK_THAT(error_of(ok + "time:\n  dt: 3 cm\n"),
               Contains("s.yaml:4:7: time.dt: '3 cm': unit 'cm' is not a unit of this quantity") &&
                   Contains("units: ms, s, us"));
  }
  SECTION("unknown key, with a suggestion") {
    CHECK(error_of(ok + "cell:\n  temprature: 7\n") ==
          "s.yaml:4:3: cell.temprature: unknown key (expected 'cell.temperature'?)");
    CHECK_THAT(error_of(ok + "nonsense: 1\n"), Contains("s.yaml:3:1: nonsense: unknown key"));
  }
  SECTION("unknown --set key") {
    CHECK(error_of(ok, {"cell.temprature=7"}) ==
          "--set:1:1: cell.temprature: unknown key (expected 'cell.temperature'?)");
  }
  SECTION("bad --set value is located on the command line") {
    CHECK_THAT(error_of(ok, {"time.dt=1 ms", "fibers.count_x=2.5"}),
               Contains("--set:2:16: fibers.count_x: '2.5' is not an integer"));
  }
  SECTION("missing required key") {
    CHECK_THAT(error_of("time:\n  dt: 1 us\n"), Contains("geometry.length: required key is missing"));
  }
  SECTION("bad record member") {
    CHECK_THAT(error_of(ok + "fiber:\n  stimuli:\n    - {time: 1 ms, colour: red}\n"),
               Contains("s.yaml:5:20: fiber.stimuli[0].colour: unknown key"));
    CHECK_THAT(error_of(ok + "fiber:\n  stimuli:\n    - {amplitude: 3}\n"),
               Contains("fiber.stimuli[0].time: required key is missing"));
  }
  SECTION("duplicate key") {
    CHECK_THAT(error_of(ok + "time:\n  dt: 1 us\n  dt: 2 us\n"),
               Contains("s.yaml:5:3: time.dt: key given twice"));
  }
  SECTION("choice") {
    CHECK_THAT(error_of("geometry:\n  length: 2 cm\n  shape: sphere\n"),
               Contains("expected one of: cuboid, spindle"));
  }
}

TEST_CASE("cross-key checks report the key's location", "[scenario]") {
  const ParameterRegistry r = test_registry();
  const Scenario s = Scenario::from_text("geometry:\n  length: 2 cm\ntime:\n  dt: 1 us\n", "s.yaml", {}, r);
  try {
    s.fail("time.dt", "not a divisor of the splitting step", "a divisor of 3 us");
    FAIL("fail() must throw");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "s.yaml:4:7: time.dt: not a divisor of the splitting step (expected a divisor of 3 us)");
  }
}

TEST_CASE("a missing file is an input error", "[scenario]") {
  const ParameterRegistry r = test_registry();
  CHECK_THROWS_AS(Scenario::from_file("/nonexistent/x.yaml", {}, r), InputError);
}

TEST_CASE("the reference table lists every key with unit and default", "[scenario]") {
  const std::string table = test_registry().markdown_reference();
  CHECK_THAT(table, Contains("| `time.dt` | number [ms] | `0.001 ms` | in (0, 1000] ms; units: ms, s, us"));
  CHECK_THAT(table, Contains("`geometry.length` | number [cm] | `(required)`"));
}

TEST_CASE("numbers must be finite, integers must not wrap", "[scenario]") {
  const std::string ok = "geometry:\n  length: 2 cm\n";
  for (const char* v : {"inf", "-inf", "nan", "1e999", ".inf", "-.Inf", ".nan", "1e308 s"}) {
    CAPTURE(v);
    CHECK_THAT(error_of(ok, {std::string("time.dt=") + v}),
               Contains("--set:1:9: time.dt: '" + std::string(v) + "': not a finite number"));
  }
  CHECK_THAT(error_of(ok + "probe:\n  positions: [1 cm, .inf]\n"),
             Contains("s.yaml:4:21: probe.positions: '.inf': not a finite number"));
  // 12884901901 is 2^33 + 13: it must not become 13 fibers.
  CHECK(error_of(ok, {"fibers.count_x=12884901901"}) ==
        "--set:1:16: fibers.count_x: '12884901901' is out of range (expected in [2, 1000])");
  CHECK_THAT(error_of(ok, {"fibers.count_x=99999999999999999999"}), Contains("is not an integer"));
}

TEST_CASE("every number key is bounded on both sides", "[scenario]") {
  ParameterRegistry r;
  CHECK_THROWS(
      r.real("a.b", Dimension::time, 1.0, Range::positive(std::numeric_limits<double>::infinity()), "B."));
  CHECK_THROWS(r.integer("a.c", 1, Range::at_least(0, std::numeric_limits<double>::infinity()), "C."));
  CHECK_NOTHROW(r.integer("a.d", 1, Range::at_least(0, 10), "D."));
}

TEST_CASE("files that are not scenarios are errors", "[scenario]") {
  const ParameterRegistry r = test_registry();
  CHECK_THAT(error_of(""), Contains("s.yaml:1:1: the scenario file is empty"));
  CHECK_THAT(error_of("# nothing but a comment\n\n"), Contains("the scenario file is empty"));
  CHECK_THAT(error_of("geometry:\n  length: 2 cm\n---\ngeometry:\n  length: 3 cm\n"),
             Contains("s.yaml:4:1: a second YAML document"));
  CHECK_THAT(error_of("geometry:\n  length: 2 cm\n---\n"), Contains("s.yaml:3:1: a second YAML document"));
  CHECK_NOTHROW(Scenario::from_text("---\ngeometry:\n  length: 2 cm\n", "s.yaml", {}, r));  // one document
  try {
    Scenario::from_file(MUSCLE_EMG_SOURCE_DIR "/inputs", {}, r);
    FAIL("a directory must be refused");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("/inputs: the scenario is a directory"));
  }
}

TEST_CASE("hints: a percentage written as a plain number, and list items named as written", "[scenario]") {
  const std::string ok = "geometry:\n  length: 2 cm\n";
  CHECK(error_of(ok + "fiber:\n  level: 30\n") ==
        "s.yaml:4:10: fiber.level: '30' is out of range (expected in [0, 1]; write 30 % for a percentage)");
  CHECK_THAT(error_of(ok + "fiber:\n  level: 300\n"), !Contains("write"));  // 300 % is out of range too
  CHECK_THAT(error_of(ok + "fiber:\n  level: 30 %\n"), Equals(""));
  CHECK(error_of(ok + "fiber:\n  stimuli:\n    - {time: 1}\n    - {time: 2, amplitde: 3}\n") ==
        "s.yaml:6:17: fiber.stimuli[1].amplitde: unknown key (expected 'fiber.stimuli[1].amplitude'?)");
  CHECK(error_of(ok + "fiber:\n  stimuli:\n    - {time: 1}\n", {"fiber.stimuli[0].tme=2"}) ==
        "--set:1:1: fiber.stimuli[0].tme: unknown key (expected 'fiber.stimuli[0].time'?)");
  CHECK(error_of(ok, {"geometry=3"}) ==
        "--set:1:1: geometry: is a section, not a key (expected a key in it, e.g. geometry.shape)");
}

TEST_CASE("a bare length is refused with its units; a section typo is hinted", "[scenario]") {
  CHECK(
      error_of("geometry:\n  length: 4\n") ==
      "s.yaml:2:11: geometry.length: '4' has no unit (expected a length with its unit: write 4 cm or 4 mm)");
  CHECK_THAT(error_of("geometry:\n  length: 2 cm\n", {"geometry.length=0.5"}),
             Contains("--set:1:17: geometry.length: '0.5' has no unit"));
  CHECK_THAT(error_of("geometry:\n  length: 2 cm\nprobe:\n  positions: [1 cm, 2]\n"),
             Contains("s.yaml:4:21: probe.positions: '2' has no unit"));
  CHECK_THAT(error_of("geometry:\n  length: 2 cm\nprobe:\n  positions: [0, 1 mm]\n"), Equals(""));  // 0 is 0
  CHECK_THAT(error_of("geometry:\n  length: 2 cm\ntime:\n  dt: 2\n"), Equals(""));  // a bare time is in ms
  CHECK(error_of("geometry:\n  length: 2 cm\ngeometri:\n  shape: cuboid\n") ==
        "s.yaml:3:1: geometri: unknown key (expected 'geometry'?)");
}

TEST_CASE("the errors of a --set are located in its argument", "[scenario]") {
  const std::string ok = "geometry:\n  length: 2 cm\nfiber:\n  stimuli:\n    - {time: 1, amplitude: 3}\n";
  // the bad item of a list, at its column in the argument
  CHECK_THAT(error_of(ok, {"time.dt=1 ms", "probe.positions=[1 cm, x]"}),
             Contains("--set:2:24: probe.positions: 'x': not a number"));
  // a bad key of a list item given whole by --set
  CHECK_THAT(error_of(ok, {"fiber.stimuli=[{time: 1}, {time: -2}]"}),
             Contains("--set:1:34: fiber.stimuli[1].time: '-2' is out of range"));
  // a second YAML document in a value is refused, not dropped
  CHECK_THAT(error_of(ok, {"time.dt=1 ms\n---\n2 ms"}),
             Contains("--set:1:9: time.dt: the value holds a second YAML document"));
}

TEST_CASE("files a scenario names are checked before the run", "[scenario]") {
  ParameterRegistry r;
  r.string("data.file", std::string(""), "A file.");
  const std::string dir = MUSCLE_EMG_BINARY_DIR "/tests/unit/scenario";
  const std::string empty = dir + "/empty_data.txt", full = dir + "/full_data.txt";
  std::ofstream(empty).close();
  std::ofstream(full) << "1 2 3\n";
  auto error_for = [&](const std::string& path) -> std::string {
    try {
      Scenario::from_text("data:\n  file: " + path + "\n", "s.yaml", {}, r).check_readable_file("data.file");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  CHECK_THAT(error_for(dir + "/no_such.txt"), Contains("s.yaml:2:9: data.file: cannot read"));
  CHECK_THAT(error_for(dir), Contains("is a directory"));
  CHECK_THAT(error_for(empty), Contains("is empty"));
  CHECK(error_for(full).empty());
  const Scenario s = Scenario::from_text("data:\n  file: " + full + "\n", "s.yaml", {}, r);
  try {
    s.check_file_content("data.file", [] { throw InputError("full_data.txt:1: not a table"); });
    FAIL("the reader's error must come through");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "s.yaml:2:9: data.file: full_data.txt:1: not a table");
  }
}
