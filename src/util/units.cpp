#include "muscle_emg/util/units.hpp"

#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <span>
#include <utility>

namespace muscle_emg {

namespace {

struct UnitFactor {
  std::string_view symbol;
  double to_internal;  // internal = value * to_internal
};

// One table of accepted spellings per dimension; the first entry is the internal unit.
std::span<const UnitFactor> units_of(Dimension d);

constexpr UnitFactor time_units[] = {{"ms", 1.0}, {"s", 1e3}, {"us", 1e-3}, {"µs", 1e-3}, {"ns", 1e-6}};
constexpr UnitFactor length_units[] = {{"cm", 1.0}, {"m", 1e2}, {"mm", 0.1}, {"um", 1e-4}, {"µm", 1e-4}};
constexpr UnitFactor voltage_units[] = {{"mV", 1.0}, {"V", 1e3}, {"uV", 1e-3}, {"µV", 1e-3}};
constexpr UnitFactor conductivity_units[] = {{"mS/cm", 1.0}, {"S/m", 10.0}, {"S/cm", 1e3}};
constexpr UnitFactor conductance_density_units[] = {
    {"mS/cm^2", 1.0}, {"mS/cm2", 1.0}, {"S/cm^2", 1e3}, {"S/m^2", 0.1}};
constexpr UnitFactor capacitance_units[] = {
    {"uF/cm^2", 1.0}, {"uF/cm2", 1.0}, {"µF/cm^2", 1.0}, {"F/m^2", 100.0}};
constexpr UnitFactor current_density_units[] = {
    {"uA/cm^2", 1.0}, {"uA/cm2", 1.0}, {"µA/cm^2", 1.0}, {"mA/cm^2", 1e3}, {"A/m^2", 100.0}};
constexpr UnitFactor surface_to_volume_units[] = {
    {"1/cm", 1.0}, {"cm^-1", 1.0}, {"1/m", 1e-2}, {"1/mm", 10.0}};
constexpr UnitFactor frequency_units[] = {{"Hz", 1.0}, {"1/s", 1.0}, {"kHz", 1e3}};
constexpr UnitFactor temperature_units[] = {{"degC", 1.0}, {"C", 1.0}, {"°C", 1.0}};
constexpr UnitFactor resistivity_units[] = {
    {"Ohm*cm", 1.0}, {"Ohm cm", 1.0}, {"Ω·cm", 1.0}, {"Ohm*m", 100.0}};
constexpr UnitFactor fraction_units[] = {{"", 1.0}, {"%", 0.01}};
constexpr UnitFactor no_units[] = {{"", 1.0}};

std::span<const UnitFactor> units_of(Dimension d) {
  switch (d) {
    case Dimension::time:
      return time_units;
    case Dimension::length:
      return length_units;
    case Dimension::voltage:
      return voltage_units;
    case Dimension::conductivity:
      return conductivity_units;
    case Dimension::conductance_density:
      return conductance_density_units;
    case Dimension::capacitance_density:
      return capacitance_units;
    case Dimension::current_density:
      return current_density_units;
    case Dimension::surface_to_volume:
      return surface_to_volume_units;
    case Dimension::frequency:
      return frequency_units;
    case Dimension::temperature:
      return temperature_units;
    case Dimension::resistivity:
      return resistivity_units;
    case Dimension::fraction:
      return fraction_units;
    case Dimension::none:
      return no_units;
  }
  return no_units;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string_view internal_unit(Dimension d) { return units_of(d).front().symbol; }

std::string accepted_units(Dimension d) {
  std::string out;
  for (const auto& u : units_of(d)) {
    if (u.symbol.empty()) continue;
    if (!out.empty()) out += ", ";
    out += u.symbol;
  }
  return out;
}

std::optional<double> parse_quantity(std::string_view text, Dimension d, std::string* why) {
  text = trim(text);
  const std::string buffer(text);
  // YAML's spellings of infinity and NaN (.inf, -.Inf, .NaN ...) are no values either.
  const std::string_view word = !text.empty() && (text[0] == '-' || text[0] == '+') ? text.substr(1) : text;
  for (const std::string_view special : {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN"}) {
    if (word.substr(0, special.size()) == special) {
      if (why) *why = "not a finite number";
      return std::nullopt;
    }
  }
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(buffer.c_str(), &end);
  if (end == buffer.c_str()) {
    if (why) *why = "not a number";
    return std::nullopt;
  }
  // strtod reads "inf", "nan" and overflows ("1e999") to infinity: none is a value of a
  // quantity, and each would only fail later (a time loop without end, NaN fields).
  const bool overflow = errno == ERANGE && std::abs(value) > 1.0;
  const auto finite = [&](double v) -> std::optional<double> {
    if (std::isfinite(v) && !overflow) return v;
    if (why) *why = "not a finite number";
    return std::nullopt;
  };
  const std::string_view unit = trim(std::string_view(buffer).substr(end - buffer.c_str()));
  if (unit.empty()) return finite(value);  // a bare number is in the internal unit
  for (const auto& u : units_of(d)) {
    if (u.symbol == unit) return finite(value * u.to_internal);
  }
  if (why) {
    *why = d == Dimension::none ? "a plain number takes no unit"
                                : "unit '" + std::string(unit) + "' is not a unit of this quantity";
  }
  return std::nullopt;
}

}  // namespace muscle_emg
