// The volume.* and electrodes.* scenario keys: defaults, units, located errors; and the
// PETSc options pass-through under the phi_e prefix.
#include <petscsys.h>

#include <catch2/catch.hpp>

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
            "  grids:\n    - {name: g, rows: 4, columns: 2, orientation: 90}\n"));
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
