// Quantities in scenario text convert to the internal units (ms, cm, mV, mS/cm, ...).
#include <catch2/catch.hpp>

#include "muscle_emg/util/units.hpp"

using namespace muscle_emg;

TEST_CASE("quantities convert to internal units", "[units]") {
  CHECK(*parse_quantity("1.5 us", Dimension::time) == Approx(1.5e-3));
  CHECK(*parse_quantity("1.5 µs", Dimension::time) == Approx(1.5e-3));
  CHECK(*parse_quantity("2 s", Dimension::time) == Approx(2000.0));
  CHECK(*parse_quantity("0.5", Dimension::time) == Approx(0.5));  // bare number: internal unit
  CHECK(*parse_quantity("14.8 cm", Dimension::length) == Approx(14.8));
  CHECK(*parse_quantity("100 um", Dimension::length) == Approx(0.01));
  CHECK(*parse_quantity("2mm", Dimension::length) == Approx(0.2));
  CHECK(*parse_quantity("3.828 mS/cm", Dimension::conductivity) == Approx(3.828));
  CHECK(*parse_quantity("0.3828 S/m", Dimension::conductivity) == Approx(3.828));
  CHECK(*parse_quantity("120 mS/cm^2", Dimension::conductance_density) == Approx(120.0));
  CHECK(*parse_quantity("0.01 F/m^2", Dimension::capacitance_density) == Approx(1.0));
  CHECK(*parse_quantity("500 1/cm", Dimension::surface_to_volume) == Approx(500.0));
  CHECK(*parse_quantity("5e4 1/m", Dimension::surface_to_volume) == Approx(500.0));
  CHECK(*parse_quantity("35.4 Ohm*cm", Dimension::resistivity) == Approx(35.4));
  CHECK(*parse_quantity("20 %", Dimension::fraction) == Approx(0.2));
  CHECK(*parse_quantity("-75 mV", Dimension::voltage) == Approx(-75.0));
  CHECK(*parse_quantity("0.02 V", Dimension::voltage) == Approx(20.0));
}

TEST_CASE("wrong units and non-numbers are rejected with a reason", "[units]") {
  std::string why;
  CHECK_FALSE(parse_quantity("3 cm", Dimension::time, &why));
  CHECK(why.find("'cm'") != std::string::npos);
  CHECK_FALSE(parse_quantity("fast", Dimension::time, &why));
  CHECK(why == "not a number");
  CHECK_FALSE(parse_quantity("3 ms", Dimension::none, &why));
  CHECK(accepted_units(Dimension::time).find("us") != std::string::npos);
}

TEST_CASE("infinities, NaNs and overflows are no quantities", "[units]") {
  std::string why;
  for (const char* text :
       {"inf", "-inf", "INF", "nan", "NaN", "1e999", "-1e400", ".inf", "-.inf", ".NaN", "inf ms"}) {
    CAPTURE(text);
    CHECK_FALSE(parse_quantity(text, Dimension::time, &why));
    CHECK(why == "not a finite number");
  }
  CHECK_FALSE(parse_quantity("1e307 s", Dimension::time, &why));  // finite, but not in ms
  CHECK(why == "not a finite number");
  CHECK(*parse_quantity("1e-300", Dimension::time) == 1e-300);  // tiny is finite: ranges judge it
}
