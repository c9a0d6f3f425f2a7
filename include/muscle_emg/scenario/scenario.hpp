#pragma once
/// @file
/// A validated scenario: the YAML file, with the command line's `--set key.path=value`
/// overrides applied, checked against the ParameterRegistry (unknown keys, types, units,
/// ranges). Accessors return values in internal units, falling back to declared defaults.
/// Every error is an InputError reading `FILE:LINE:COL: key.path: what (expected ...)`.

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "muscle_emg/scenario/parameter_registry.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

class Scenario;

/// Typed read access to one map of the scenario: the root, or one item of a record list.
class ScenarioView {
 public:
  double real(const std::string& key) const;
  long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  std::vector<double> reals(const std::string& key) const;
  std::vector<long> integers(const std::string& key) const;
  std::vector<std::string> strings(const std::string& key) const;
  /// The entries of a quantity_map key in the order given: {name, value text}. The location of
  /// entry `name` is location(key + "." + name).
  std::vector<std::pair<std::string, std::string>> quantity_map(const std::string& key) const;
  /// The items of a record list, each a view whose keys are the members.
  std::vector<ScenarioView> records(const std::string& key) const;
  /// True when the key was given (in the file or by --set), false when it takes its default.
  bool given(const std::string& key) const;

  /// Where `key` was given (or where its section is, when it takes its default).
  SourceLocation location(const std::string& key) const;
  /// Throws InputError pointing at `key`: for checks that involve several keys.
  [[noreturn]] void fail(const std::string& key, const std::string& what,
                         const std::string& expected = "") const;
  /// Fails (at `key`) unless the string key names a readable, non-empty regular file: files a
  /// scenario names are found missing before the run creates anything.
  void check_readable_file(const std::string& key) const;
  /// Runs `read` (which reads the file that string key `key` names) and turns its InputError
  /// ("FILE:LINE: what") into one located at `key`.
  template <class Read>
  void check_file_content(const std::string& key, Read&& read) const {
    check_readable_file(key);
    try {
      read();
    } catch (const InputError& e) {
      fail(key, e.what());
    }
  }
  /// The full key path, e.g. "fiber.stimuli[1].time".
  std::string path(const std::string& key) const;

 private:
  friend class Scenario;
  ScenarioView(const Scenario* owner, YAML::Node node, std::string prefix, std::string spec_prefix)
      : owner_(owner),
        node_(std::move(node)),
        prefix_(std::move(prefix)),
        spec_prefix_(std::move(spec_prefix)) {}
  const KeySpec& spec(const std::string& key) const;
  YAML::Node lookup(const std::string& key) const;  // null node when absent
  YAML::Node value_or_default(const std::string& key, const KeySpec& s) const;

  const Scenario* owner_;
  YAML::Node node_;
  std::string prefix_;       // "fiber.stimuli[1]." or ""
  std::string spec_prefix_;  // "fiber.stimuli[]." or ""
};

class Scenario : public ScenarioView {
 public:
  /// Reads and validates `file`; `overrides` are "key.path=value" strings (YAML values).
  /// Throws InputError on any problem; reads nothing else and writes nothing.
  static Scenario from_file(const std::string& file, const std::vector<std::string>& overrides,
                            const ParameterRegistry& registry);
  /// The same from text in memory (`name` stands for the file name in messages).
  static Scenario from_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides, const ParameterRegistry& registry);

  Scenario(const Scenario& other);
  Scenario& operator=(const Scenario&) = delete;

  const std::string& file() const { return file_; }
  /// Every declared key with its value in internal units (defaults included): the echo
  /// that summary.json carries.
  nlohmann::json resolved() const;

 private:
  friend class ScenarioView;
  Scenario(std::string file, YAML::Node root, const ParameterRegistry& registry);
  void apply_override(const std::string& text, int index);
  void validate() const;
  void validate_map(const YAML::Node& map, const std::string& prefix, const std::string& spec_prefix) const;
  void validate_value(const YAML::Node& node, const KeySpec& spec, const std::string& path) const;
  SourceLocation location_of(const YAML::Node& node, const std::string& path) const;
  /// The --set that changed a key beside `path` (in the same section or list item) when `path`
  /// itself was not set by one: where a check of keys together is located.
  std::optional<SourceLocation> override_beside(const std::string& path) const;

  std::string file_;
  const ParameterRegistry* registry_;
  YAML::Node root_;
  std::map<std::string, SourceLocation> override_locations_;  // path -> --set argument
};

}  // namespace muscle_emg
