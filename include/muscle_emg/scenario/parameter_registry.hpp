#pragma once
/// @file
/// The one place where scenario keys are declared: path, type, unit, default, range and a
/// sentence of documentation. Validation of a scenario, its echo in summary.json and the key
/// reference in docs/scenario.md all come from these declarations.
///
/// Components declare their own keys (`XParameters::declare(ParameterRegistry&)`) and read
/// them back from a validated Scenario (`XParameters::from(const Scenario&)`); there is no
/// global configuration object.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "muscle_emg/util/units.hpp"

namespace muscle_emg {

enum class ValueKind {
  real,
  integer,
  boolean,
  string,
  choice,
  real_list,
  integer_list,
  records,
  string_list,   ///< a YAML sequence of strings (names)
  quantity_map,  ///< a YAML map of free names to scalars (e.g. cell.parameters); its owner checks them
};

/// Closed or open bounds of a number, in internal units. Every number key is bounded on both
/// sides (the registry refuses an unbounded declaration): by what the build can hold and by
/// what is physically meaningful, with the reason in the key's documentation.
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool min_open = false;
  bool max_open = false;

  /// (0, max]
  static Range positive(double max) { return {0.0, max, true, false}; }
  /// [0, max]
  static Range non_negative(double max) { return {0.0, max}; }
  /// [lo, max]
  static Range at_least(double lo, double max) { return {lo, max}; }
  /// [lo, hi]
  static Range between(double lo, double hi) { return {lo, hi}; }
  /// [-bound, bound]
  static Range magnitude(double bound) { return {-bound, bound}; }

  bool bounded() const;
  bool contains(double v) const;
  /// Human-readable, e.g. "> 0", "in [1, 100]", "any number".
  std::string describe(Dimension d) const;
};

struct KeySpec {
  std::string path;  ///< "cell.temperature"; members of record lists: "fiber.stimuli[].time"
  ValueKind kind = ValueKind::real;
  Dimension dimension = Dimension::none;
  /// The default as YAML text in internal units; std::nullopt means the key is required.
  std::optional<std::string> default_text;
  Range range;
  std::vector<std::string> choices;  ///< for ValueKind::choice
  std::string doc;

  /// "number [ms]", "integer", "one of: a, b", "list of numbers [cm]" ... for messages and docs.
  std::string type_description() const;
};

class ParameterRegistry {
 public:
  /// A quantity with a unit (bare numbers are taken in the internal unit of `d`).
  void real(std::string path, Dimension d, std::optional<double> def, Range range, std::string doc);
  void integer(std::string path, std::optional<long> def, Range range, std::string doc);
  void boolean(std::string path, bool def, std::string doc);
  void string(std::string path, std::optional<std::string> def, std::string doc);
  void choice(std::string path, std::vector<std::string> choices, std::string def, std::string doc);
  /// A YAML sequence of quantities; `def` may be empty.
  void reals(std::string path, Dimension d, std::vector<double> def, Range range, std::string doc);
  void integers(std::string path, std::vector<long> def, Range range, std::string doc);
  /// A YAML sequence of maps whose members are declared as `path[].member` (default: empty list).
  void records(std::string path, std::string doc);
  /// A YAML sequence of strings.
  void strings(std::string path, std::vector<std::string> def, std::string doc);
  /// A YAML map whose names are not declared (the owner checks them, e.g. a cell model's
  /// parameters) to scalar values (quantities with units); default: empty. Names may not hold '.'.
  void quantity_map(std::string path, std::string doc);

  /// The declaration of `path` ("a.b", or "a.list[].member"), or nullptr when undeclared.
  const KeySpec* find(const std::string& path) const;
  /// The quantity_map key whose entry `path` ("a.map.name") is, or nullptr.
  const KeySpec* map_of_entry(const std::string& path) const;
  /// True when `path` is a proper prefix of some declared key (a section such as "cell").
  bool is_section(const std::string& path) const;
  const std::vector<KeySpec>& keys() const { return keys_; }

  /// The markdown table of all keys that docs/scenario.md carries (between its markers).
  std::string markdown_reference() const;

 private:
  void add(KeySpec spec);
  std::vector<KeySpec> keys_;
};

}  // namespace muscle_emg
