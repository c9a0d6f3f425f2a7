#pragma once
/// @file
/// Physical quantities in scenario text ("1.5 us", "14.8 cm", "3.828 mS/cm") and their
/// conversion to the internal units, fixed once for the whole code:
///
/// | dimension            | internal unit | also accepted                      |
/// |----------------------|---------------|------------------------------------|
/// | time                 | ms            | s, us, µs, ns                      |
/// | length               | cm            | m, mm, um, µm                      |
/// | voltage              | mV            | V, uV, µV                          |
/// | conductivity         | mS/cm         | S/m, S/cm                          |
/// | conductance density  | mS/cm^2       | S/cm^2, S/m^2                      |
/// | capacitance density  | uF/cm^2       | F/m^2, µF/cm^2                     |
/// | current density      | uA/cm^2       | A/m^2, mA/cm^2, µA/cm^2            |
/// | surface-to-volume    | 1/cm          | 1/m, 1/mm, cm^-1                   |
/// | frequency            | Hz            | kHz, 1/s                           |
/// | temperature          | degC          | C, °C                              |
/// | resistivity          | Ohm*cm        | Ohm cm, Ω·cm, Ohm*m                |
/// | fraction             | 1             | %                                  |

#include <optional>
#include <string>
#include <string_view>

namespace muscle_emg {

enum class Dimension {
  none,
  time,
  length,
  voltage,
  conductivity,
  conductance_density,
  capacitance_density,
  current_density,
  surface_to_volume,
  frequency,
  temperature,
  resistivity,
  fraction,
};

/// The internal unit's symbol (e.g. "ms"), or "" for a dimensionless number.
std::string_view internal_unit(Dimension d);

/// Every unit symbol accepted for `d`, comma separated (for error messages).
std::string accepted_units(Dimension d);

/// Parses "<number> [unit]" into internal units. A bare number is already in internal units.
/// Returns std::nullopt when the text is not a number, not a finite one (inf, nan, .inf,
/// 1e999, or a value that overflows on conversion) or the unit does not fit `d`; `why` then
/// says which.
std::optional<double> parse_quantity(std::string_view text, Dimension d, std::string* why = nullptr);

}  // namespace muscle_emg
