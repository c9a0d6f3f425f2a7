#include "muscle_emg/scenario/parameter_registry.hpp"

#include <yaml-cpp/yaml.h>
#include <cmath>

#include <sstream>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

std::string number_text(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e16) return std::to_string(static_cast<long long>(v));
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

std::string unit_suffix(Dimension d) {
  const auto u = internal_unit(d);
  return u.empty() ? "" : " " + std::string(u);
}

template <typename T>
std::string list_text(const std::vector<T>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ", ";
    out += number_text(static_cast<double>(values[i]));
  }
  return out + "]";
}

}  // namespace

bool Range::bounded() const { return std::isfinite(min) && std::isfinite(max) && min <= max; }

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::describe(Dimension d) const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  const std::string u = unit_suffix(d);
  if (has_min && has_max) {
    return std::string("in ") + (min_open ? "(" : "[") + number_text(min) + ", " + number_text(max) +
           (max_open ? ")" : "]") + u;
  }
  if (has_min) return std::string(min_open ? "> " : ">= ") + number_text(min) + u;
  if (has_max) return std::string(max_open ? "< " : "<= ") + number_text(max) + u;
  return "any";
}

std::string KeySpec::type_description() const {
  const auto u = internal_unit(dimension);
  const std::string unit = u.empty() ? "" : " [" + std::string(u) + "]";
  switch (kind) {
    case ValueKind::real:
      return "number" + unit;
    case ValueKind::integer:
      return "integer";
    case ValueKind::boolean:
      return "true or false";
    case ValueKind::string:
      return "string";
    case ValueKind::choice: {
      std::string out = "one of: ";
      for (std::size_t i = 0; i < choices.size(); ++i) out += (i ? ", " : "") + choices[i];
      return out;
    }
    case ValueKind::real_list:
      return "list of numbers" + unit;
    case ValueKind::integer_list:
      return "list of integers";
    case ValueKind::records:
      return "list of maps";
    case ValueKind::string_list:
      return "list of strings";
    case ValueKind::quantity_map:
      return "map of names to numbers (with units)";
  }
  return "";
}

void ParameterRegistry::add(KeySpec spec) {
  MUSCLE_EMG_VERIFY(find(spec.path) == nullptr, "scenario key declared twice: " + spec.path);
  const bool number = spec.kind == ValueKind::real || spec.kind == ValueKind::integer ||
                      spec.kind == ValueKind::real_list || spec.kind == ValueKind::integer_list;
  MUSCLE_EMG_VERIFY(!number || spec.range.bounded(), "scenario key without finite bounds: " + spec.path);
  MUSCLE_EMG_VERIFY(!spec.doc.empty(), "scenario key without documentation: " + spec.path);
  keys_.push_back(std::move(spec));
}

void ParameterRegistry::real(std::string path, Dimension d, std::optional<double> def, Range range,
                             std::string doc) {
  KeySpec s{std::move(path), ValueKind::real, d, std::nullopt, range, {}, std::move(doc)};
  if (def) {
    MUSCLE_EMG_VERIFY(range.contains(*def), "default outside range for " + s.path);
    s.default_text = number_text(*def);
  }
  add(std::move(s));
}

void ParameterRegistry::integer(std::string path, std::optional<long> def, Range range, std::string doc) {
  KeySpec s{std::move(path), ValueKind::integer, Dimension::none, std::nullopt, range, {}, std::move(doc)};
  if (def) {
    MUSCLE_EMG_VERIFY(range.contains(static_cast<double>(*def)), "default outside range for " + s.path);
    s.default_text = std::to_string(*def);
  }
  add(std::move(s));
}

void ParameterRegistry::boolean(std::string path, bool def, std::string doc) {
  add({std::move(path), ValueKind::boolean, Dimension::none, def ? "true" : "false", {}, {}, std::move(doc)});
}

void ParameterRegistry::string(std::string path, std::optional<std::string> def, std::string doc) {
  std::optional<std::string> text;
  if (def) text = YAML::Dump(YAML::Node(*def));
  add({std::move(path), ValueKind::string, Dimension::none, text, {}, {}, std::move(doc)});
}

void ParameterRegistry::choice(std::string path, std::vector<std::string> choices, std::string def,
                               std::string doc) {
  bool known = false;
  for (const auto& c : choices) known = known || c == def;
  MUSCLE_EMG_VERIFY(known, "default is not a choice for " + path);
  add({std::move(path), ValueKind::choice, Dimension::none, def, {}, std::move(choices), std::move(doc)});
}

void ParameterRegistry::reals(std::string path, Dimension d, std::vector<double> def, Range range,
                              std::string doc) {
  add({std::move(path), ValueKind::real_list, d, list_text(def), range, {}, std::move(doc)});
}

void ParameterRegistry::integers(std::string path, std::vector<long> def, Range range, std::string doc) {
  add({std::move(path), ValueKind::integer_list, Dimension::none, list_text(def), range, {}, std::move(doc)});
}

void ParameterRegistry::records(std::string path, std::string doc) {
  add({std::move(path), ValueKind::records, Dimension::none, "[]", {}, {}, std::move(doc)});
}

void ParameterRegistry::strings(std::string path, std::vector<std::string> def, std::string doc) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& d : def) list.push_back(d);
  YAML::Emitter out;
  out << YAML::Flow << list;
  add({std::move(path),
       ValueKind::string_list,
       Dimension::none,
       std::string(out.c_str()),
       {},
       {},
       std::move(doc)});
}

void ParameterRegistry::quantity_map(std::string path, std::string doc) {
  add({std::move(path), ValueKind::quantity_map, Dimension::none, "{}", {}, {}, std::move(doc)});
}

const KeySpec* ParameterRegistry::map_of_entry(const std::string& path) const {
  const auto dot = path.rfind('.');
  if (dot == std::string::npos) return nullptr;
  const KeySpec* s = find(path.substr(0, dot));
  return s && s->kind == ValueKind::quantity_map ? s : nullptr;
}

const KeySpec* ParameterRegistry::find(const std::string& path) const {
  for (const auto& k : keys_) {
    if (k.path == path) return &k;
  }
  return nullptr;
}

bool ParameterRegistry::is_section(const std::string& path) const {
  const std::string prefix = path + ".";
  for (const auto& k : keys_) {
    if (k.path.compare(0, prefix.size(), prefix) == 0) return true;
  }
  return false;
}

std::string ParameterRegistry::markdown_reference() const {
  std::ostringstream os;
  os << "| key | type | default | allowed | meaning |\n";
  os << "|---|---|---|---|---|\n";
  for (const auto& k : keys_) {
    std::string def = k.default_text ? *k.default_text : "(required)";
    if (def.empty()) def = "\"\"";
    if (k.default_text && (k.kind == ValueKind::real || k.kind == ValueKind::real_list)) {
      def += unit_suffix(k.dimension);
    }
    std::string allowed;
    if (k.kind == ValueKind::real || k.kind == ValueKind::integer || k.kind == ValueKind::real_list ||
        k.kind == ValueKind::integer_list) {
      allowed = k.range.describe(k.dimension);
    }
    if (k.kind == ValueKind::real || k.kind == ValueKind::real_list) {
      const std::string units = accepted_units(k.dimension);
      if (!units.empty()) allowed += "; units: " + units;
    }
    std::string type = k.type_description();
    for (auto* text : {&type, &def, &allowed}) {
      for (std::size_t p = 0; (p = text->find('|', p)) != std::string::npos; p += 2) text->insert(p, "\\");
    }
    os << "| `" << k.path << "` | " << type << " | `" << def << "` | " << allowed << " | " << k.doc << " |\n";
  }
  return os.str();
}

}  // namespace muscle_emg
