#include "muscle_emg/scenario/scenario.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "muscle_emg/util/edit_distance.hpp"

namespace muscle_emg {

namespace {

std::string first_key_in(const ParameterRegistry& registry, const std::string& section) {
  for (const auto& k : registry.keys()) {
    if (k.path.compare(0, section.size() + 1, section + ".") == 0) return k.path;
  }
  return section;
}

std::string closest_key(const ParameterRegistry& registry, const std::string& path) {
  std::string best;
  std::size_t best_d = 4;  // suggest only near misses
  auto consider = [&](const std::string& candidate) {
    const std::size_t d = edit_distance(candidate, path);
    if (d < best_d) {
      best_d = d;
      best = candidate;
    }
  };
  for (const auto& k : registry.keys()) {
    consider(k.path);
    // and its sections ("motor_unit" is a near miss of the section motor_units, not of a key)
    for (auto dot = k.path.find('.'); dot != std::string::npos; dot = k.path.find('.', dot + 1))
      consider(k.path.substr(0, dot));
  }
  return best;
}

// "fiber.stimuli[].amplitude" spelled with the indices of `path` ("fiber.stimuli[3].amplitud"):
// the hint for a list item names the item the user wrote.
std::string with_indices_of(const std::string& spec_path, const std::string& path) {
  std::string out;
  std::size_t from = 0;
  for (const char c : spec_path) {
    out += c;
    if (c != '[') continue;
    const auto open = path.find('[', from);
    const auto close = open == std::string::npos ? open : path.find(']', open);
    if (close == std::string::npos) continue;
    out += path.substr(open + 1, close - open - 1);
    from = close + 1;
  }
  return out;
}

// "fiber.stimuli[3].time" -> "fiber.stimuli[].time"
std::string spec_path_of(const std::string& path) {
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    out += path[i];
    if (path[i] == '[') {
      while (i + 1 < path.size() && path[i + 1] != ']') ++i;
    }
  }
  return out;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  for (const char c : path) {
    if (c == '.') {
      parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  parts.push_back(part);
  return parts;
}

// The hint of an unknown key: the nearest declared key, in the spelling of `path`'s list items.
std::string unknown_key_hint(const ParameterRegistry& registry, const std::string& path) {
  const std::string near = closest_key(registry, spec_path_of(path));
  return near.empty() ? "a key listed in docs/scenario.md" : "'" + with_indices_of(near, path) + "'?";
}

bool parse_integer(const std::string& text, long* out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0') return false;
  *out = v;
  return true;
}

std::string kind_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "no value";
    default:
      return "'" + n.Scalar() + "'";
  }
}

// Where the second document of `text` starts: its first node, or else its '---' line.
SourceLocation document_start(const std::string& text, const YAML::Node& document, const std::string& name) {
  if (!document.Mark().is_null() && !document.IsNull()) {
    return SourceLocation{name, document.Mark().line + 1, document.Mark().column + 1};
  }
  std::istringstream in(text);
  std::string line;
  int number = 0, markers = 0;
  bool content = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("---", 0) == 0) {
      if (content || ++markers > 1) return SourceLocation{name, number, 1};
    } else if (!line.empty() && line[0] != '#' && line.find_first_not_of(" \t") != std::string::npos) {
      content = true;
    }
  }
  return SourceLocation{name, 1, 1};
}

}  // namespace

// ---------------------------------------------------------------- ScenarioView

std::string ScenarioView::path(const std::string& key) const { return prefix_ + key; }

const KeySpec& ScenarioView::spec(const std::string& key) const {
  const KeySpec* s = owner_->registry_->find(spec_prefix_ + key);
  MUSCLE_EMG_VERIFY(s != nullptr, "scenario key read but never declared: " + spec_prefix_ + key);
  return *s;
}

YAML::Node ScenarioView::lookup(const std::string& key) const {
  YAML::Node n = node_;  // yaml-cpp nodes are handles: rebinding below never edits the tree
  for (const auto& part : split_path(key)) {
    if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    YAML::Node child = n[part];
    if (!child.IsDefined()) return child;
    n.reset(child);
  }
  return n;
}

YAML::Node ScenarioView::value_or_default(const std::string& key, const KeySpec& s) const {
  YAML::Node n = lookup(key);
  if (n.IsDefined()) return n;
  MUSCLE_EMG_VERIFY(s.default_text.has_value(), "required key missing after validation: " + path(key));
  return YAML::Load(*s.default_text);
}

bool ScenarioView::given(const std::string& key) const { return lookup(key).IsDefined(); }

double ScenarioView::real(const std::string& key) const {
  const KeySpec& s = spec(key);
  MUSCLE_EMG_VERIFY(s.kind == ValueKind::real, path(key) + " is not a number key");
  return *parse_quantity(value_or_default(key, s).Scalar(), s.dimension);
}

long ScenarioView::integer(const std::string& key) const {
  const KeySpec& s = spec(key);
  MUSCLE_EMG_VERIFY(s.kind == ValueKind::integer, path(key) + " is not an integer key");
  long v = 0;
  parse_integer(value_or_default(key, s).Scalar(), &v);
  return v;
}

bool ScenarioView::boolean(const std::string& key) const {
  const KeySpec& s = spec(key);
  MUSCLE_EMG_VERIFY(s.kind == ValueKind::boolean, path(key) + " is not a boolean key");
  return value_or_default(key, s).as<bool>();
}

std::string ScenarioView::string(const std::string& key) const {
  const KeySpec& s = spec(key);
  MUSCLE_EMG_VERIFY(s.kind == ValueKind::string || s.kind == ValueKind::choice,
                    path(key) + " is not a string key");
  const YAML::Node n = value_or_default(key, s);
  return n.IsNull() ? std::string() : n.Scalar();
}

std::vector<double> ScenarioView::reals(const std::string& key) const {
  const KeySpec& s = spec(key);
  MUSCLE_EMG_VERIFY(s.kind == ValueKind::real_list, path(key) + " is not a list key");
  std::vector<double> out;
  for (const auto& item : value_or_default(key, s))
    out.push_back(*parse_quantity(item.Scalar(), s.dimension));
  return out;
}

std::vector<long> ScenarioView::integers(const std::string& key) const {
  const KeySpec& s = spec(key);
  MUSCLE_EMG_VERIFY(s.kind == ValueKind::integer_list, path(key) + " is not an integer list key");
  std::vector<long> out;
  for (const auto& item : value_or_default(key, s)) {
    long v = 0;
    parse_integer(item.Scalar(), &v);
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> ScenarioView::strings(const std::string& key) const {
  const KeySpec& s = spec(key);
  MUSCLE_EMG_VERIFY(s.kind == ValueKind::string_list, path(key) + " is not a string list key");
  std::vector<std::string> out;
  for (const auto& item : value_or_default(key, s)) out.push_back(item.Scalar());
  return out;
}

std::vector<std::pair<std::string, std::string>> ScenarioView::quantity_map(const std::string& key) const {
  const KeySpec& s = spec(key);
  MUSCLE_EMG_VERIFY(s.kind == ValueKind::quantity_map, path(key) + " is not a map key");
  std::vector<std::pair<std::string, std::string>> out;
  const YAML::Node map = value_or_default(key, s);
  for (auto it = map.begin(); it != map.end(); ++it)
    out.emplace_back(it->first.Scalar(), it->second.Scalar());
  return out;
}

std::vector<ScenarioView> ScenarioView::records(const std::string& key) const {
  const KeySpec& s = spec(key);
  MUSCLE_EMG_VERIFY(s.kind == ValueKind::records, path(key) + " is not a record list key");
  std::vector<ScenarioView> out;
  const YAML::Node list = lookup(key);
  if (!list.IsDefined()) return out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.push_back(ScenarioView(owner_, list[i], path(key) + "[" + std::to_string(i) + "].",
                               spec_prefix_ + key + "[]."));
  }
  return out;
}

// True when `path` is `p` or lies inside it (a key of its section, an item of its list).
static bool within(const std::string& path, const std::string& p) {
  return path == p || (path.size() > p.size() && path.compare(0, p.size(), p) == 0 &&
                       (path[p.size()] == '.' || path[p.size()] == '['));
}

SourceLocation ScenarioView::location(const std::string& key) const {
  // The deepest part of the key's path that exists in the tree.
  YAML::Node n = node_;
  std::string reached = prefix_.empty() ? "" : prefix_.substr(0, prefix_.size() - 1);
  for (const auto& part : split_path(key)) {
    if (!n.IsMap() || !n[part].IsDefined()) break;
    n.reset(n[part]);
    reached += (reached.empty() ? "" : ".") + part;
  }
  return owner_->location_of(n, reached);
}

void ScenarioView::fail(const std::string& key, const std::string& what, const std::string& expected) const {
  // A check of a list item's keys together (a grid too wide for its face): when --set changed a
  // key beside this one in the item, and this one is the file's, the --set made it wrong.
  throw InputError(owner_->override_beside(path(key)).value_or(location(key)), path(key), what, expected);
}

std::optional<SourceLocation> Scenario::override_beside(const std::string& path) const {
  const auto dot = path.rfind('.');
  const std::string parent = dot == std::string::npos ? "" : path.substr(0, dot + 1);
  // Only within a list item (an electrode grid, a stimulus): the keys of one record describe
  // one thing together; a section's keys are checked together with their own locations.
  if (parent.size() < 2 || parent[parent.size() - 2] != ']') return std::nullopt;
  std::optional<SourceLocation> found;
  for (const auto& [p, loc] : override_locations_) {
    if (within(path, p)) return std::nullopt;  // its own override is located already
    if (p.compare(0, parent.size(), parent) == 0 && p.find('.', parent.size()) == std::string::npos &&
        (!found || loc.line > found->line))
      found = loc;
  }
  return found;
}

void ScenarioView::check_readable_file(const std::string& key) const {
  const std::string file = string(key);
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) fail(key, "'" + file + "' is a directory", "a file");
  if (std::filesystem::exists(file, ec) && !std::filesystem::is_regular_file(file, ec))
    fail(key, "'" + file + "' is not a regular file (a device or a pipe, read without end)", "a file");
  if (!std::ifstream(file)) {
    fail(key, "cannot read '" + file + "'",
         "a readable file (a relative path starts at the working directory)");
  }
  if (std::filesystem::file_size(file, ec) == 0 && !ec)
    fail(key, "'" + file + "' is empty", "a file with data");
}

// ---------------------------------------------------------------- Scenario

Scenario::Scenario(std::string file, YAML::Node root, const ParameterRegistry& registry)
    : ScenarioView(this, root, "", ""), file_(std::move(file)), registry_(&registry), root_(root) {}

Scenario::Scenario(const Scenario& other)
    : ScenarioView(this, YAML::Clone(other.root_), "", ""),
      file_(other.file_),
      registry_(other.registry_),
      override_locations_(other.override_locations_) {
  root_ = node_;
}

Scenario Scenario::from_file(const std::string& file, const std::vector<std::string>& overrides,
                             const ParameterRegistry& registry) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(file + ": the scenario is a directory (expected a YAML file, e.g. inputs/demo.yaml)");
  }
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the scenario file (expected a readable YAML file)");
  std::stringstream text;
  text << in.rdbuf();
  return from_text(text.str(), file, overrides, registry);
}

Scenario Scenario::from_text(const std::string& text, const std::string& name,
                             const std::vector<std::string>& overrides, const ParameterRegistry& registry) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InputError(SourceLocation{name, e.mark.line + 1, e.mark.column + 1}, "",
                     "YAML syntax error: " + e.msg);
  }
  if (documents.size() > 1) {
    // yaml-cpp would read the first document only: the rest would be ignored silently.
    throw InputError(document_start(text, documents[1], name), "",
                     "a second YAML document (after '---'): the scenario is one document",
                     "one map of sections, without a second '---'");
  }
  YAML::Node root = documents.empty() ? YAML::Node() : documents.front();
  if (root.IsNull()) {
    throw InputError(SourceLocation{name, 1, 1}, "", "the scenario file is empty",
                     "a map of sections, e.g. inputs/demo.yaml; write {} to run on the defaults");
  }
  if (!root.IsMap()) {
    throw InputError(SourceLocation{name, root.Mark().line + 1, root.Mark().column + 1}, "",
                     "the scenario is " + kind_name(root), "a map of sections");
  }
  Scenario s(name, root, registry);
  for (std::size_t i = 0; i < overrides.size(); ++i) s.apply_override(overrides[i], static_cast<int>(i) + 1);
  s.validate();
  return s;
}

SourceLocation Scenario::location_of(const YAML::Node& node, const std::string& path) const {
  for (const auto& [p, loc] : override_locations_) {
    if (!within(path, p)) continue;
    // A node inside a one-line --set value: its column in the argument.
    SourceLocation here = loc;
    if (!node.Mark().is_null() && node.Mark().line == 0) here.column += node.Mark().column;
    return here;
  }
  for (const auto& [p, loc] : override_locations_) {  // a section that only an override created
    if (node.Mark().is_null() && !path.empty() && p.compare(0, path.size() + 1, path + ".") == 0) return loc;
  }
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return SourceLocation{file_, 1, 1};
  return SourceLocation{file_, m.line + 1, m.column + 1};
}

void Scenario::apply_override(const std::string& text, int index) {
  const auto eq = text.find('=');
  SourceLocation where{"--set", index, 1};
  if (eq == std::string::npos || eq == 0) {
    throw InputError(where, "", "'" + text + "' is not an assignment", "--set key.path=value");
  }
  const std::string path = text.substr(0, eq);
  const std::string value = text.substr(eq + 1);
  where.column = static_cast<int>(eq) + 2;
  if (registry_->is_section(spec_path_of(path))) {
    throw InputError(
        SourceLocation{"--set", index, 1}, path, "is a section, not a key",
        "a key in it, e.g. " + with_indices_of(first_key_in(*registry_, spec_path_of(path)), path));
  }
  if (!registry_->find(spec_path_of(path)) && !registry_->map_of_entry(spec_path_of(path))) {
    throw InputError(SourceLocation{"--set", index, 1}, path, "unknown key",
                     unknown_key_hint(*registry_, path));
  }
  YAML::Node parsed;
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(value);
    if (documents.size() > 1) {  // yaml-cpp's Load would keep the first and drop the rest silently
      throw InputError(where, path, "the value holds a second YAML document ('---')", "one value");
    }
    if (!documents.empty()) parsed = documents.front();
  } catch (const YAML::Exception& e) {
    throw InputError(SourceLocation{"--set", index, where.column + (e.mark.is_null() ? 0 : e.mark.column)},
                     path, "value is not valid YAML: " + e.msg);
  }
  // Walk to the parent map, creating sections and stepping into list items ("a.list[2].b").
  YAML::Node n = root_;
  const auto parts = split_path(path);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    std::string part = parts[i];
    const auto bracket = part.find('[');
    long item = -1;
    if (bracket != std::string::npos) {
      parse_integer(part.substr(bracket + 1, part.size() - bracket - 2), &item);
      part = part.substr(0, bracket);
    }
    if (!n[part].IsDefined() || n[part].IsNull()) n[part] = YAML::Node(YAML::NodeType::Map);
    YAML::Node child = n[part];
    if (item >= 0) {
      if (!child.IsSequence() || item >= static_cast<long>(child.size())) {
        throw InputError(where, path, "there is no item " + std::to_string(item) + " in " + part,
                         "an index below the list's length");
      }
      child.reset(child[static_cast<std::size_t>(item)]);
    }
    if (!child.IsMap()) throw InputError(where, path, part + " is not a section");
    n.reset(child);
  }
  n[parts.back()] = parsed;
  override_locations_[path] = where;
}

void Scenario::validate() const { validate_map(root_, "", ""); }

void Scenario::validate_map(const YAML::Node& map, const std::string& prefix,
                            const std::string& spec_prefix) const {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string path = prefix + key;
    const std::string spec_path = spec_prefix + key;
    const SourceLocation key_loc = location_of(it->first, path);
    if (!seen.insert(key).second) throw InputError(key_loc, path, "key given twice");
    if (const KeySpec* spec = registry_->find(spec_path)) {
      validate_value(it->second, *spec, path);
    } else if (registry_->is_section(spec_path)) {
      if (!it->second.IsMap()) {
        throw InputError(location_of(it->second, path), path, "section is " + kind_name(it->second),
                         "a map of keys");
      }
      validate_map(it->second, path + ".", spec_path + ".");
    } else {
      throw InputError(key_loc, path, "unknown key", unknown_key_hint(*registry_, path));
    }
  }
  // Required keys directly in this map (sections are checked when present or when required below).
  for (const auto& k : registry_->keys()) {
    if (k.default_text || k.path.compare(0, spec_prefix.size(), spec_prefix) != 0) continue;
    const std::string rest = k.path.substr(spec_prefix.size());
    if (rest.find('[') != std::string::npos) continue;
    YAML::Node n = map;
    bool present = true;
    for (const auto& part : split_path(rest)) {
      if (!n.IsMap() || !n[part].IsDefined()) {
        present = false;
        break;
      }
      n.reset(n[part]);
    }
    if (!present) {
      throw InputError(location_of(map, prefix), prefix + rest, "required key is missing",
                       k.type_description() + ": " + k.doc);
    }
  }
}

void Scenario::validate_value(const YAML::Node& node, const KeySpec& spec, const std::string& path) const {
  const SourceLocation loc = location_of(node, path);
  const std::string expected = spec.type_description();
  auto check_number = [&](const YAML::Node& n) {
    const SourceLocation here = location_of(n, path);
    if (!n.IsScalar()) throw InputError(here, path, "value is " + kind_name(n), expected);
    double v = 0;
    if (spec.kind == ValueKind::integer || spec.kind == ValueKind::integer_list) {
      long iv = 0;
      if (!parse_integer(n.Scalar(), &iv)) {
        throw InputError(here, path, "'" + n.Scalar() + "' is not an integer", expected);
      }
      v = static_cast<double>(iv);
    } else {
      std::string why;
      // A bare length is ambiguous (`thickness: 4`: cm or mm?): it needs its unit, but for 0.
      if (spec.dimension == Dimension::length && parse_quantity(n.Scalar(), Dimension::none) &&
          *parse_quantity(n.Scalar(), Dimension::none) != 0.0) {
        throw InputError(here, path, "'" + n.Scalar() + "' has no unit",
                         "a length with its unit: write " + n.Scalar() + " cm or " + n.Scalar() + " mm");
      }
      const auto q = parse_quantity(n.Scalar(), spec.dimension, &why);
      if (!q) {
        const std::string units = accepted_units(spec.dimension);
        throw InputError(here, path, "'" + n.Scalar() + "': " + why,
                         expected + (units.empty() ? "" : "; units: " + units));
      }
      v = *q;
    }
    if (!spec.range.contains(v)) {
      std::string hint;
      if (spec.dimension == Dimension::fraction && n.Scalar().find('%') == std::string::npos && v > 1.0 &&
          spec.range.contains(v / 100.0)) {
        hint = "; write " + n.Scalar() + " % for a percentage";  // `level: 30` meant 30 %
      }
      throw InputError(here, path, "'" + n.Scalar() + "' is out of range",
                       spec.range.describe(spec.dimension) + hint);
    }
  };
  switch (spec.kind) {
    case ValueKind::real:
    case ValueKind::integer:
      check_number(node);
      break;
    case ValueKind::real_list:
    case ValueKind::integer_list:
      if (!node.IsSequence()) throw InputError(loc, path, "value is " + kind_name(node), expected);
      for (const auto& item : node) check_number(item);
      break;
    case ValueKind::boolean: {
      bool b = false;
      if (!node.IsScalar() || !YAML::convert<bool>::decode(node, b)) {
        throw InputError(loc, path, "value is " + kind_name(node), expected);
      }
      break;
    }
    case ValueKind::string:  // an empty value (`key:` or `--set key=`) is the empty string
      if (!node.IsScalar() && !node.IsNull())
        throw InputError(loc, path, "value is " + kind_name(node), expected);
      break;
    case ValueKind::choice:
      if (!node.IsScalar() ||
          std::find(spec.choices.begin(), spec.choices.end(), node.Scalar()) == spec.choices.end()) {
        throw InputError(loc, path, "value is " + kind_name(node), expected);
      }
      break;
    case ValueKind::string_list:
      if (!node.IsSequence()) throw InputError(loc, path, "value is " + kind_name(node), expected);
      for (const auto& item : node)
        if (!item.IsScalar())
          throw InputError(location_of(item, path), path, "item is " + kind_name(item), "a name");
      break;
    case ValueKind::quantity_map: {
      if (!node.IsMap()) throw InputError(loc, path, "value is " + kind_name(node), expected);
      std::set<std::string> names;
      for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string name = it->first.Scalar(), entry = path + "." + name;
        if (name.empty() || name.find('.') != std::string::npos)
          throw InputError(location_of(it->first, entry), entry, "a name with '.' or an empty name",
                           "names such as component/variable");
        if (!names.insert(name).second) throw InputError(location_of(it->first, entry), entry, "given twice");
        if (!it->second.IsScalar())
          throw InputError(location_of(it->second, entry), entry, "value is " + kind_name(it->second),
                           "a number with its unit, e.g. 120 mS/cm^2");
      }
      break;
    }
    case ValueKind::records:
      if (!node.IsSequence()) throw InputError(loc, path, "value is " + kind_name(node), expected);
      for (std::size_t i = 0; i < node.size(); ++i) {
        const std::string item_path = path + "[" + std::to_string(i) + "]";
        if (!node[i].IsMap()) {
          throw InputError(location_of(node[i], item_path), item_path, "item is " + kind_name(node[i]),
                           "a map of keys");
        }
        validate_map(node[i], item_path + ".", spec.path + "[].");
      }
      break;
  }
}

nlohmann::json Scenario::resolved() const {
  nlohmann::json out = nlohmann::json::object();
  std::function<void(const ScenarioView&, const std::string&, nlohmann::json&)> fill;
  fill = [&](const ScenarioView& view, const std::string& spec_prefix, nlohmann::json& target) {
    for (const auto& k : registry_->keys()) {
      if (k.path.compare(0, spec_prefix.size(), spec_prefix) != 0) continue;
      const std::string rest = k.path.substr(spec_prefix.size());
      if (rest.find('[') != std::string::npos) continue;
      if (!k.default_text && !view.given(rest)) continue;
      nlohmann::json::json_pointer ptr("/" + [&] {
        std::string p = rest;
        std::replace(p.begin(), p.end(), '.', '/');
        return p;
      }());
      switch (k.kind) {
        case ValueKind::real:
          target[ptr] = view.real(rest);
          break;
        case ValueKind::integer:
          target[ptr] = view.integer(rest);
          break;
        case ValueKind::boolean:
          target[ptr] = view.boolean(rest);
          break;
        case ValueKind::string:
        case ValueKind::choice:
          target[ptr] = view.string(rest);
          break;
        case ValueKind::real_list:
          target[ptr] = view.reals(rest);
          break;
        case ValueKind::integer_list:
          target[ptr] = view.integers(rest);
          break;
        case ValueKind::string_list:
          target[ptr] = view.strings(rest);
          break;
        case ValueKind::quantity_map: {
          nlohmann::json map = nlohmann::json::object();
          for (const auto& [name, text] : view.quantity_map(rest)) map[name] = text;
          target[ptr] = map;
          break;
        }
        case ValueKind::records: {
          nlohmann::json items = nlohmann::json::array();
          for (const auto& item : view.records(rest)) {
            nlohmann::json obj = nlohmann::json::object();
            fill(item, k.path + "[].", obj);
            items.push_back(obj);
          }
          target[ptr] = items;
          break;
        }
      }
    }
  };
  fill(*this, "", out);
  return out;
}

}  // namespace muscle_emg
