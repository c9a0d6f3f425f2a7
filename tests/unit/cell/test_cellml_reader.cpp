// The CellML reader: units conversions across connections, and every unsupported input a
// located error `FILE:LINE: element: what (supported: ...)`.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "muscle_emg/cell/cellml_codegen.hpp"
#include "muscle_emg/cell/cellml_model.hpp"
#include "muscle_emg/util/error.hpp"

using namespace muscle_emg;

namespace {

const char* const head = R"(<?xml version="1.0"?>
<model name="test" xmlns="http://www.cellml.org/cellml/1.0#" xmlns:cellml="http://www.cellml.org/cellml/1.0#">
  <units name="ms"><unit prefix="milli" units="second"/></units>
  <units name="mV"><unit prefix="milli" units="volt"/></units>
  <units name="uA_per_cm2"><unit prefix="micro" units="ampere"/><unit prefix="centi" units="metre" exponent="-2"/></units>
  <units name="uF_per_cm2"><unit prefix="micro" units="farad"/><unit prefix="centi" units="metre" exponent="-2"/></units>
  <units name="mS_per_cm2"><unit prefix="milli" units="siemens"/><unit prefix="centi" units="metre" exponent="-2"/></units>
)";

/// A passive membrane: Cm dV/dt = i_stim - g (V - E), the current in a second component that
/// reads V in volts and writes i_ion in A/m^2 (both converted across the connection).
std::string passive_membrane(const std::string& extra_math = "", const std::string& extra_variables = "",
                             const std::string& v_initial = R"( initial_value="-80")") {
  return std::string(head) + R"(  <component name="membrane">
    <variable name="time" units="ms" public_interface="out"/>
    <variable name="V" units="mV" public_interface="out")" +
         v_initial + R"(/>
    <variable name="Cm" units="uF_per_cm2" initial_value="2"/>
    <variable name="i_stim" units="uA_per_cm2" initial_value="0"/>
    <variable name="i_ion" units="uA_per_cm2" public_interface="in"/>
)" + extra_variables +
         R"(    <math xmlns="http://www.w3.org/1998/Math/MathML">
      <apply><eq/><apply><diff/><bvar><ci>time</ci></bvar><ci>V</ci></apply>
        <apply><divide/><apply><minus/><ci>i_stim</ci><ci>i_ion</ci></apply><ci>Cm</ci></apply></apply>
)" + extra_math +
         R"(    </math>
  </component>
  <component name="leak">
    <variable name="V" units="volt" public_interface="in"/>
    <variable name="g" units="mS_per_cm2" initial_value="0.5"/>
    <variable name="E" units="volt" initial_value="-0.07"/>
    <variable name="i_ion" units="ampere_per_m2" public_interface="out"/>
    <units name="ampere_per_m2"><unit units="ampere"/><unit units="metre" exponent="-2"/></units>
    <units name="S_per_m2"><unit units="siemens"/><unit units="metre" exponent="-2"/></units>
    <variable name="g_SI" units="S_per_m2"/>
    <math xmlns="http://www.w3.org/1998/Math/MathML">
      <apply><eq/><ci>g_SI</ci><apply><times/><cn cellml:units="dimensionless">10</cn><ci>g</ci></apply></apply>
      <apply><eq/><ci>i_ion</ci><apply><times/><ci>g_SI</ci><apply><minus/><ci>V</ci><ci>E</ci></apply></apply></apply>
    </math>
  </component>
  <connection><map_components component_1="membrane" component_2="leak"/>
    <map_variables variable_1="V" variable_2="V"/><map_variables variable_1="i_ion" variable_2="i_ion"/>
  </connection>
</model>
)";
}

std::string write(const std::string& name, const std::string& text) {
  const std::string dir = std::string(MUSCLE_EMG_BINARY_DIR) + "/tests/cellml_reader";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name + ".cellml";
  std::ofstream(path) << text;
  return path;
}

int line_of(const std::string& text, const std::string& marker) {
  const auto at = text.find(marker);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

/// The reader's error for `text`, which must start `PATH:LINE: element: ` and contain `what`.
void require_error(const std::string& name, const std::string& text, int line, const std::string& element,
                   const std::string& what) {
  const std::string path = write(name, text);
  try {
    cellml::read_cellml_model(path, {"membrane/i_stim"});
    FAIL("no error for " << name);
  } catch (const InputError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.rfind(path + ":" + std::to_string(line) + ": " + element + ": ", 0) == 0);
    CHECK(message.find(what) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("the CellML reader converts connected variables of different scales", "[cellml]") {
  const std::string path = write("passive", passive_membrane());
  const cellml::Model m = cellml::read_cellml_model(path, {"membrane/i_stim"});
  REQUIRE(m.states.size() == 1);
  CHECK(m.variables[static_cast<std::size_t>(m.states[0])].full_name() == "membrane/V");
  CHECK(m.parameters.size() == 3);  // Cm, g, E (i_stim is the stimulus)
  std::vector<double> values(m.variables.size(), 0.0);
  for (int p : m.parameters)
    values[static_cast<std::size_t>(p)] = m.variables[static_cast<std::size_t>(p)].initial_value;
  values[static_cast<std::size_t>(m.states[0])] = -60.0;  // mV
  for (const auto& eq : m.algebraic)
    values[static_cast<std::size_t>(eq.variable)] = cellml::evaluate(*eq.expression, values, 0.0, 3.0);
  // i_ion = 0.5 mS/cm^2 (-60 - -70) mV = 5 uA/cm^2; dV/dt = (3 - 5) / 2 = -1 mV/ms.
  CHECK(cellml::evaluate(*m.rates[0].expression, values, 0.0, 3.0) == Approx(-1.0).epsilon(1e-13));
}

TEST_CASE("the generator writes a kernel source for a user's model", "[cellml]") {
  const std::string path = write("passive_source", passive_membrane());
  const std::string source = generate_cell_kernel_source(path, {});
  CHECK(source.find("extern \"C\" const CellKernelTable* muscle_emg_cell_kernel(void)") != std::string::npos);
  CHECK(source.find("#pragma omp simd") != std::string::npos);
  CHECK(source.find("\"membrane/i_stim\"") != std::string::npos);  // detected by its name
  CodegenOptions other;
  other.name = "x";
  CHECK(cellml_source_hash(path, {}) != cellml_source_hash(path, other));
  CHECK(cellml_source_hash(path, {}).size() == 64);
}

TEST_CASE("CellML reader errors are located", "[cellml]") {
  SECTION("malformed XML") {
    std::string text = passive_membrane();
    text.replace(text.find("<variable name=\"Cm\""), 9, "<variable <");
    require_error("malformed", text, line_of(text, "<variable <"), "xml", "malformed XML");
  }
  SECTION("an unsupported element") {
    const std::string text = passive_membrane("", "    <reaction/>\n");
    require_error("reaction", text, line_of(text, "<reaction/>"), "reaction", "not supported");
  }
  SECTION("an import") {
    std::string text = passive_membrane();
    text.replace(text.find("  <component name=\"membrane\">"), 0, "  <import xlink:href=\"x.cellml\"/>\n");
    require_error("import", text, line_of(text, "<import"), "import", "imports are not supported");
  }
  SECTION("an unsupported MathML operator") {
    const std::string math =
        "      <apply><eq/><ci>x</ci><apply><factorial/><cn "
        "cellml:units=\"dimensionless\">3</cn></apply></apply>\n";
    const std::string text = passive_membrane(math, "    <variable name=\"x\" units=\"dimensionless\"/>\n");
    require_error("factorial", text, line_of(text, "<factorial/>"), "factorial", "supported: ");
  }
  SECTION("a cyclic algebraic system") {
    const std::string math =
        "      <apply><eq/><ci>a</ci><apply><plus/><ci>b</ci><cn "
        "cellml:units=\"dimensionless\">1</cn></apply></apply>\n"
        "      <apply><eq/><ci>b</ci><apply><times/><ci>a</ci><cn "
        "cellml:units=\"dimensionless\">2</cn></apply></apply>\n"
        "      <apply><eq/><ci>i_extra</ci><ci>a</ci></apply>\n";
    std::string text = passive_membrane(math,
                                        "    <variable name=\"a\" units=\"dimensionless\"/>\n"
                                        "    <variable name=\"b\" units=\"dimensionless\"/>\n"
                                        "    <variable name=\"i_extra\" units=\"dimensionless\"/>\n");
    const std::string currents = "<ci>i_stim</ci><ci>i_ion</ci>";
    text.replace(text.find(currents), currents.size(),
                 "<ci>i_stim</ci><apply><plus/><ci>i_ion</ci><ci>i_extra</ci></apply>");
    const std::string path = write("cycle", text);
    try {
      cellml::read_cellml_model(path, {"membrane/i_stim"});
      FAIL("no error");
    } catch (const InputError& e) {
      const std::string message = e.what();
      INFO(message);
      const bool at_a =
          message.rfind(path + ":" + std::to_string(line_of(text, "<ci>a</ci><apply><plus/>")) + ": math: ",
                        0) == 0;
      const bool at_b =
          message.rfind(path + ":" + std::to_string(line_of(text, "<ci>b</ci><apply><times/>")) + ": math: ",
                        0) == 0;
      CHECK((at_a || at_b));
      CHECK(message.find("algebraic loop: membrane/") != std::string::npos);
    }
  }
  SECTION("a units mismatch across a connection") {
    std::string text = passive_membrane();
    text.replace(text.find("<variable name=\"V\" units=\"volt\""), 31,
                 "<variable name=\"V\" units=\"second\"");
    require_error("mismatch", text, line_of(text, "<map_variables variable_1=\"V\""), "map_variables",
                  "units mismatch: membrane/V [mV] and leak/V [second]");
  }
  SECTION("a state without an initial value") {
    const std::string text = passive_membrane("", "", "");
    require_error("no_initial", text, line_of(text, "<variable name=\"V\" units=\"mV\""), "variable",
                  "the state membrane/V has no initial_value");
  }
  SECTION("a constant without a value") {
    std::string text = passive_membrane();
    text.replace(text.find(" initial_value=\"0.5\""), 20, "");
    require_error("no_value", text, line_of(text, "<variable name=\"g\""), "variable",
                  "leak/g has no initial_value and no equation");
  }
  SECTION("undefined units") {
    std::string text = passive_membrane();
    text.replace(text.find("units=\"uF_per_cm2\" initial_value"), 18, "units=\"uF_per_cm3\"");
    require_error("units", text, line_of(text, "uF_per_cm3"), "variable",
                  "units 'uF_per_cm3' are not defined");
  }
}
