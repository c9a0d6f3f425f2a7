// The volume.* and electrodes.* scenario keys: defaults, units, located errors; and the
// PETSc options pass-through under the phi_e prefix.
#include <petscsys.h>

#include <catch2/catch.hpp>

#include "muscle_emg/fiber/operator_splitting.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"

using namespace muscle_emg;

namespace {
const ParameterRegistry& registry() {
  static const ParameterRegistry r = [] {
    ParameterRegistry p;
    MeshParameters::declare(p);
    VolumeParameters::declare(p);
    ElectrodeParameters::declare(p);
    SplittingParameters::declare(p);
    return p;
  }();
  return r;
}
Scenario parse(const std::string& text) { return Scenario::from_text(text, "test.yaml", {}, registry()); }
}  // namespace

TEST_CASE("volume keys: defaults and units") {
  const VolumeParameters d = VolumeParameters::from(parse("{}"));
  CHECK(d.dt == 0.5);
  CHECK(d.sigma_i_along == 8.93);
  CHECK(d.sigma_i_across == 0.893);
  CHECK(d.sigma_e_along == 6.7);
  CHECK(d.solver.preconditioner == "gamg");
  CHECK(d.solver.rtol == 1e-8);
  const VolumeParameters v = VolumeParameters::from(
      parse("volume:\n  dt: 400 us\n  sigma_i: [1 S/m, 0.1 S/m]\n  petsc: \"-ksp_monitor\"\n"));
  CHECK(v.dt == Approx(0.4));
  CHECK(v.sigma_i_along == Approx(10.0));
  CHECK(v.sigma_i_across == Approx(1.0));
  CHECK(v.solver.petsc_options == "-ksp_monitor");
}

TEST_CASE("volume keys: a conductivity pair of the wrong length is a located input error") {
  try {
    VolumeParameters::from(parse("volume:\n  sigma_e: [6.7, 6.7, 6.7]\n"));
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK(what.find("test.yaml:2") != std::string::npos);
    CHECK(what.find("volume.sigma_e") != std::string::npos);
    CHECK(what.find("[along, across]") != std::string::npos);
  }
}

TEST_CASE("electrode keys: needles, grids with their defaults, bad positions") {
  const ElectrodeParameters e = ElectrodeParameters::from(
      parse("geometry:\n  length: 6 cm\nelectrodes:\n  needles:\n    - {name: a, position: [1 mm, 0, 2 cm]}\n"
            "  grids:\n    - {name: g, rows: 2, columns: 2, orientation: 90}\n"));
  REQUIRE(e.needles.size() == 1);
  CHECK(e.needles[0].position[0] == Approx(0.1));
  CHECK(e.needles[0].position[2] == Approx(2.0));
  REQUIRE(e.grids.size() == 1);
  CHECK(e.grids[0].face == "y+");
  CHECK(e.grids[0].spacing == Approx(0.4));
  CHECK(e.grids[0].centre_along == Approx(3.0));  // the middle of the face
  CHECK(e.grids[0].bipolar);
  CHECK(e.grids[0].orientation == 90.0);
  CHECK_THROWS_AS(
      ElectrodeParameters::from(parse("electrodes:\n  needles:\n    - {name: a, position: [1, 2]}\n")),
      InputError);
  CHECK_THROWS_AS(parse("electrodes:\n  grids:\n    - {name: g, face: z+}\n"), InputError);
}

// The message of the input error that parsing `text` throws ("" when none).
std::string electrode_error(const std::string& text) {
  try {
    ElectrodeParameters::from(parse(text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("electrode geometry is checked from the mesh keys alone: located errors before any run") {
  const std::string mesh =
      "geometry:\n  length: 2 cm\n  width: 0.4 cm\n  height: 0.4 cm\nfibers:\n  elements: 48\n"
      "tissue:\n  layers:\n    - {name: fat, thickness: 1 mm}\n";
  // Inside the muscle, in the fat, on the face: valid.
  CHECK(electrode_error(mesh + "electrodes:\n  needles:\n    - {name: a, position: [1 mm, 0, 1 cm]}\n"
                               "    - {name: fat, position: [0.25 cm, 0, 1 cm]}\n"
                               "  grids:\n    - {name: g, rows: 4, columns: 3, spacing: 2 mm}\n") == "");
  // A needle beyond the fat (0.2 + 0.1 cm): its position, located.
  const std::string needle =
      electrode_error(mesh + "electrodes:\n  needles:\n    - {name: a, position: [3.5 mm, 0, 1 cm]}\n");
  CHECK(needle.find("test.yaml:12:") != std::string::npos);
  CHECK(needle.find("electrodes.needles[0].position") != std::string::npos);
  CHECK(needle.find("outside the 3D mesh") != std::string::npos);
  CHECK(electrode_error(mesh + "electrodes:\n  needles:\n    - {name: a, position: [0, 0, 2.1 cm]}\n") != "");
  // A grid wider than its face (0.6 cm across): the grid's spacing, located, with the face's size.
  const std::string grid =
      electrode_error(mesh + "electrodes:\n  grids:\n    - {name: g, rows: 2, columns: 5, spacing: 2 mm}\n");
  CHECK(grid.find("test.yaml:12:") != std::string::npos);
  CHECK(grid.find("electrodes.grids[0].spacing") != std::string::npos);
  CHECK(grid.find("x in [-0.3, 0.3] cm") != std::string::npos);
  // A grid centred beyond the muscle's end: its centre.
  CHECK(electrode_error(mesh +
                        "electrodes:\n  grids:\n    - {name: g, rows: 2, columns: 1, centre: [0, 3 cm]}\n")
            .find("electrodes.grids[0].centre") != std::string::npos);
}

TEST_CASE("electrode sampling interval: the default becomes a whole number of splitting steps") {
  const ElectrodeParameters d = ElectrodeParameters::from(parse("{}"));
  CHECK(d.interval == Approx(0.048));  // 16 steps of 3 us: at least 20 kHz
  CHECK(ElectrodeParameters::from(parse("electrodes:\n  interval: 0.3 ms\n")).interval == Approx(0.3));
  const std::string error = electrode_error("electrodes:\n  interval: 0.1 ms\n");
  CHECK(error.find("electrodes.interval") != std::string::npos);
  CHECK(error.find("99 us or 102 us") != std::string::npos);
}
