// The CellML reader: libxml2 parses the file (with line numbers), this file walks the tree,
// resolves units and connections, parses the MathML and sorts the algebraic equations.
#include "muscle_emg/cell/cellml_model.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <set>
#include <sstream>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg::cellml {

namespace {

constexpr const char* cellml10 = "http://www.cellml.org/cellml/1.0#";
constexpr const char* cellml11 = "http://www.cellml.org/cellml/1.1#";
constexpr const char* mathml = "http://www.w3.org/1998/Math/MathML";

const char* const supported_model_elements = "units, component, group, connection";
const char* const supported_component_elements = "units, variable, math";
const char* const supported_math =
    "apply, ci, cn, piecewise, pi, exponentiale, true, false, notanumber, infinity; operators eq, plus, "
    "minus, times, divide, power, root, exp, ln, log, abs, floor, ceiling, min, max, sin, cos, tan, sinh, "
    "cosh, tanh, arcsin, arccos, arctan, lt, leq, gt, geq, neq, and, or, xor, not";

std::string line_prefix(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& element, const std::string& what,
                       const std::string& supported = "") {
  std::string message = line_prefix(file, line) + element + ": " + what;
  if (!supported.empty()) message += " (supported: " + supported + ")";
  throw InputError(message);
}

std::string local_name(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }
std::string ns_of(const xmlNode* n) {
  return n->ns != nullptr && n->ns->href != nullptr ? reinterpret_cast<const char*>(n->ns->href) : "";
}
bool is_cellml_ns(const std::string& ns) { return ns == cellml10 || ns == cellml11; }
int line_of(const xmlNode* n) { return static_cast<int>(xmlGetLineNo(n)); }

std::vector<xmlNode*> element_children(xmlNode* n) {
  std::vector<xmlNode*> out;
  for (xmlNode* c = n->children; c != nullptr; c = c->next)
    if (c->type == XML_ELEMENT_NODE) out.push_back(c);
  return out;
}

/// An attribute without namespace (CellML's own attributes) or in `ns`.
std::optional<std::string> attribute(const xmlNode* n, const char* name, const char* ns = nullptr) {
  for (xmlAttr* a = n->properties; a != nullptr; a = a->next) {
    if (std::string(reinterpret_cast<const char*>(a->name)) != name) continue;
    const std::string a_ns = a->ns != nullptr ? reinterpret_cast<const char*>(a->ns->href) : "";
    if (ns == nullptr ? !a_ns.empty() && !is_cellml_ns(a_ns) : a_ns != ns) continue;
    xmlChar* v = xmlNodeListGetString(n->doc, a->children, 1);
    std::string value = v != nullptr ? reinterpret_cast<const char*>(v) : "";
    xmlFree(v);
    return value;
  }
  return std::nullopt;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string text_of(const xmlNode* n) {
  xmlChar* v = xmlNodeGetContent(n);
  std::string s = v != nullptr ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return trim(s);
}

std::optional<double> parse_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || trim(end).size() != 0) return std::nullopt;
  return v;
}

// ------------------------------------------------------------------ units

struct UnitsDefinition {
  xmlNode* node = nullptr;
  std::string component;  // empty: model level
};

const std::map<std::string, UnitsValue>& standard_table() {
  static const std::map<std::string, UnitsValue> table = [] {
    std::map<std::string, UnitsValue> t;
    auto def = [&t](const std::string& name, double factor, std::map<std::string, double> e) {
      t[name] = UnitsValue{factor, std::move(e)};
    };
    def("dimensionless", 1, {});
    def("ampere", 1, {{"ampere", 1}});
    def("candela", 1, {{"candela", 1}});
    def("kelvin", 1, {{"kelvin", 1}});
    def("celsius", 1, {{"kelvin", 1}});  // differences only: offsets are not supported
    def("kilogram", 1, {{"kilogram", 1}});
    def("gram", 1e-3, {{"kilogram", 1}});
    def("metre", 1, {{"metre", 1}});
    def("meter", 1, {{"metre", 1}});
    def("mole", 1, {{"mole", 1}});
    def("second", 1, {{"second", 1}});
    def("becquerel", 1, {{"second", -1}});
    def("hertz", 1, {{"second", -1}});
    def("coulomb", 1, {{"ampere", 1}, {"second", 1}});
    def("farad", 1, {{"metre", -2}, {"kilogram", -1}, {"second", 4}, {"ampere", 2}});
    def("gray", 1, {{"metre", 2}, {"second", -2}});
    def("sievert", 1, {{"metre", 2}, {"second", -2}});
    def("henry", 1, {{"metre", 2}, {"kilogram", 1}, {"second", -2}, {"ampere", -2}});
    def("joule", 1, {{"metre", 2}, {"kilogram", 1}, {"second", -2}});
    def("katal", 1, {{"second", -1}, {"mole", 1}});
    def("litre", 1e-3, {{"metre", 3}});
    def("liter", 1e-3, {{"metre", 3}});
    def("lumen", 1, {{"candela", 1}});
    def("lux", 1, {{"candela", 1}, {"metre", -2}});
    def("newton", 1, {{"metre", 1}, {"kilogram", 1}, {"second", -2}});
    def("ohm", 1, {{"metre", 2}, {"kilogram", 1}, {"second", -3}, {"ampere", -2}});
    def("pascal", 1, {{"metre", -1}, {"kilogram", 1}, {"second", -2}});
    def("radian", 1, {});
    def("steradian", 1, {});
    def("siemens", 1, {{"metre", -2}, {"kilogram", -1}, {"second", 3}, {"ampere", 2}});
    def("tesla", 1, {{"kilogram", 1}, {"second", -2}, {"ampere", -1}});
    def("volt", 1, {{"metre", 2}, {"kilogram", 1}, {"second", -3}, {"ampere", -1}});
    def("watt", 1, {{"metre", 2}, {"kilogram", 1}, {"second", -3}});
    def("weber", 1, {{"metre", 2}, {"kilogram", 1}, {"second", -2}, {"ampere", -1}});
    return t;
  }();
  return table;
}

std::optional<int> prefix_exponent(const std::string& p) {
  static const std::map<std::string, int> prefixes = {
      {"yotta", 24}, {"zetta", 21},  {"exa", 18},   {"peta", 15}, {"tera", 12},  {"giga", 9},
      {"mega", 6},   {"kilo", 3},    {"hecto", 2},  {"deka", 1},  {"deca", 1},   {"deci", -1},
      {"centi", -2}, {"milli", -3},  {"micro", -6}, {"nano", -9}, {"pico", -12}, {"femto", -15},
      {"atto", -18}, {"zepto", -21}, {"yocto", -24}};
  if (auto it = prefixes.find(p); it != prefixes.end()) return it->second;
  if (auto v = parse_number(p); v && *v == std::floor(*v)) return static_cast<int>(*v);
  return std::nullopt;
}

class UnitsResolver {
 public:
  UnitsResolver(std::string file) : file_(std::move(file)) {}

  void define(const std::string& component, const std::string& name, xmlNode* node) {
    auto key = std::make_pair(component, name);
    if (definitions_.count(key) != 0)
      fail(file_, line_of(node), "units", "units '" + name + "' defined twice");
    if (standard_table().count(name) != 0)
      fail(file_, line_of(node), "units", "units '" + name + "' redefines a CellML standard units");
    definitions_[key] = UnitsDefinition{node, component};
  }

  /// The value of units `name` as seen from `component` (empty: model level).
  UnitsValue resolve(const std::string& component, const std::string& name, int line,
                     const std::string& element) {
    auto key = std::make_pair(component, name);
    if (!component.empty() && definitions_.count(key) == 0) return resolve("", name, line, element);
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    auto def = definitions_.find(key);
    if (def == definitions_.end()) {
      auto s = standard_table().find(name);
      if (s == standard_table().end())
        fail(file_, line, element, "units '" + name + "' are not defined",
             "units defined in the model or its component, and the CellML standard units");
      return s->second;
    }
    if (!in_progress_.insert(key).second)
      fail(file_, line_of(def->second.node), "units",
           "units '" + name + "' are defined in terms of themselves");
    UnitsValue value;
    xmlNode* node = def->second.node;
    if (attribute(node, "base_units").value_or("no") == "yes") {
      value.exponents[name] = 1;
    } else {
      for (xmlNode* u : element_children(node)) {
        if (!is_cellml_ns(ns_of(u))) continue;
        if (local_name(u) != "unit") fail(file_, line_of(u), local_name(u), "unexpected in units", "unit");
        const auto units = attribute(u, "units");
        if (!units) fail(file_, line_of(u), "unit", "has no units attribute");
        const UnitsValue base = resolve(component, *units, line_of(u), "unit");
        double prefix = 0, exponent = 1, multiplier = 1;
        if (auto p = attribute(u, "prefix")) {
          auto e = prefix_exponent(*p);
          if (!e)
            fail(file_, line_of(u), "unit", "unknown prefix '" + *p + "'", "SI prefix names or integers");
          prefix = *e;
        }
        if (auto e = attribute(u, "exponent")) {
          auto v = parse_number(*e);
          if (!v) fail(file_, line_of(u), "unit", "exponent '" + *e + "' is not a number");
          exponent = *v;
        }
        if (auto m = attribute(u, "multiplier")) {
          auto v = parse_number(*m);
          if (!v) fail(file_, line_of(u), "unit", "multiplier '" + *m + "' is not a number");
          multiplier = *v;
        }
        if (auto o = attribute(u, "offset"); o && parse_number(*o).value_or(1) != 0)
          fail(file_, line_of(u), "unit", "offset units (e.g. degrees Fahrenheit) are not supported",
               "prefix, exponent, multiplier");
        value.factor *= multiplier * std::pow(std::pow(10.0, prefix) * base.factor, exponent);
        for (const auto& [b, x] : base.exponents) value.exponents[b] += x * exponent;
      }
      for (auto it = value.exponents.begin(); it != value.exponents.end();)
        it = std::abs(it->second) < 1e-12 ? value.exponents.erase(it) : std::next(it);
    }
    in_progress_.erase(key);
    cache_[key] = value;
    return value;
  }

 private:
  std::string file_;
  std::map<std::pair<std::string, std::string>, UnitsDefinition> definitions_;
  std::map<std::pair<std::string, std::string>, UnitsValue> cache_;
  std::set<std::pair<std::string, std::string>> in_progress_;
};

// ------------------------------------------------------------------ the reader

struct RawVariable {
  std::string public_interface = "none", private_interface = "none";
  std::optional<std::string> initial_value;
};

struct Reader {
  std::string file;
  Model model;
  UnitsResolver units{""};
  std::map<std::string, std::map<std::string, int>> by_component;  // component -> name -> index
  std::vector<RawVariable> raw;
  std::map<std::string, std::string> parent;  // encapsulation: child component -> parent component
  std::map<std::string, int> component_line;
  int time_local_line = 0;

  struct RawEquation {
    int variable = -1;  // local variable (index)
    bool is_rate = false;
    int bvar = -1;  // local bound variable (rates)
    ExpressionPtr expression;
    int line = 0;
  };
  std::vector<RawEquation> equations;

  ExpressionPtr make(Op op, std::vector<ExpressionPtr> args, int line, double value = 0, int variable = -1) {
    auto e = std::make_shared<Expression>();
    e->op = op;
    e->args = std::move(args);
    e->line = line;
    e->value = value;
    e->variable = variable;
    return e;
  }

  int local_variable(const std::string& component, const std::string& name, int line,
                     const std::string& element) {
    auto c = by_component.find(component);
    if (c != by_component.end()) {
      auto v = c->second.find(name);
      if (v != c->second.end()) return v->second;
    }
    fail(file, line, element, "no variable '" + name + "' in component '" + component + "'");
  }

  // ---- MathML

  ExpressionPtr number(xmlNode* n, const std::string& component) {
    const int line = line_of(n);
    if (auto u = attribute(n, "units", cellml10); u)
      units.resolve(component, *u, line, "cn");
    else if (auto u11 = attribute(n, "units", cellml11); u11)
      units.resolve(component, *u11, line, "cn");
    const std::string type = attribute(n, "type").value_or("real");
    if (auto b = attribute(n, "base"); b && *b != "10")
      fail(file, line, "cn", "base " + *b + " numbers are not supported", "base 10");
    if (type == "real" || type == "integer" || type == "double") {
      auto v = parse_number(text_of(n));
      if (!v) fail(file, line, "cn", "'" + text_of(n) + "' is not a number");
      return make(Op::number, {}, line, *v);
    }
    if (type == "e-notation" || type == "rational") {
      std::string a, b;
      bool after_sep = false;
      for (xmlNode* c = n->children; c != nullptr; c = c->next) {
        if (c->type == XML_ELEMENT_NODE && local_name(c) == "sep") {
          after_sep = true;
        } else if (c->type == XML_TEXT_NODE) {
          (after_sep ? b : a) += reinterpret_cast<const char*>(c->content);
        }
      }
      auto x = parse_number(trim(a)), y = parse_number(trim(b));
      if (!after_sep || !x || !y)
        fail(file, line, "cn", "a " + type + " number needs two numbers around <sep/>");
      return make(Op::number, {}, line, type == "rational" ? *x / *y : *x * std::pow(10.0, *y));
    }
    fail(file, line, "cn", "number type '" + type + "' is not supported",
         "real, integer, e-notation, rational");
  }

  ExpressionPtr variable_reference(int local, int line) {
    const int source = model.variables[static_cast<std::size_t>(local)].source;
    auto ref = make(Op::variable, {}, line, 0, source);
    const double ratio = model.variables[static_cast<std::size_t>(source)].units_value.factor /
                         model.variables[static_cast<std::size_t>(local)].units_value.factor;
    if (std::abs(ratio - 1.0) < 1e-14) return ref;
    return make(Op::times, {make(Op::number, {}, line, ratio), ref}, line);
  }

  ExpressionPtr expression(xmlNode* n, const std::string& component) {
    const int line = line_of(n);
    if (ns_of(n) != mathml)
      fail(file, line, local_name(n), "element outside MathML inside math", supported_math);
    const std::string tag = local_name(n);
    if (tag == "ci") {
      return variable_reference(local_variable(component, text_of(n), line, "ci"), line);
    }
    if (tag == "cn") return number(n, component);
    if (tag == "pi") return make(Op::number, {}, line, M_PI);
    if (tag == "exponentiale") return make(Op::number, {}, line, M_E);
    if (tag == "true") return make(Op::number, {}, line, 1.0);
    if (tag == "false") return make(Op::number, {}, line, 0.0);
    if (tag == "notanumber") return make(Op::number, {}, line, std::nan(""));
    if (tag == "infinity") return make(Op::number, {}, line, HUGE_VAL);
    if (tag == "piecewise") {
      auto e = std::make_shared<Expression>();
      e->op = Op::piecewise;
      e->line = line;
      for (xmlNode* c : element_children(n)) {
        const auto kids = element_children(c);
        if (local_name(c) == "piece" && kids.size() == 2) {
          e->args.push_back(expression(kids[0], component));
          e->args.push_back(expression(kids[1], component));
        } else if (local_name(c) == "otherwise" && kids.size() == 1 && !e->has_otherwise) {
          e->args.push_back(expression(kids[0], component));
          e->has_otherwise = true;
        } else {
          fail(file, line_of(c), local_name(c), "unexpected in piecewise",
               "piece with a value and a condition, one otherwise with a value");
        }
      }
      return e;
    }
    if (tag == "apply") return apply(n, component);
    fail(file, line, tag, "MathML element not supported", supported_math);
  }

  ExpressionPtr apply(xmlNode* n, const std::string& component) {
    const int line = line_of(n);
    auto kids = element_children(n);
    if (kids.empty()) fail(file, line, "apply", "empty apply");
    const std::string op = local_name(kids[0]);
    std::vector<ExpressionPtr> args;
    std::optional<ExpressionPtr> degree, logbase;
    for (std::size_t k = 1; k < kids.size(); ++k) {
      const std::string t = local_name(kids[k]);
      if (t == "degree" || t == "logbase") {
        auto q = element_children(kids[k]);
        if (q.size() != 1) fail(file, line_of(kids[k]), t, "needs one child");
        (t == "degree" ? degree : logbase) = expression(q[0], component);
      } else if (t == "bvar") {
        fail(file, line_of(kids[k]), "bvar", "derivatives are supported only as the left side of an equation",
             "eq with diff(bvar time, ci state) on the left");
      } else {
        args.push_back(expression(kids[k], component));
      }
    }
    static const std::map<std::string, std::pair<Op, int>> ops = {
        // arity: -1 any, -2 one or two
        {"plus", {Op::plus, -1}},    {"minus", {Op::minus, -2}},  {"times", {Op::times, -1}},
        {"divide", {Op::divide, 2}}, {"power", {Op::power, 2}},   {"root", {Op::root, 1}},
        {"exp", {Op::exp, 1}},       {"ln", {Op::ln, 1}},         {"log", {Op::log, 1}},
        {"abs", {Op::abs, 1}},       {"floor", {Op::floor, 1}},   {"ceiling", {Op::ceiling, 1}},
        {"sin", {Op::sin, 1}},       {"cos", {Op::cos, 1}},       {"tan", {Op::tan, 1}},
        {"sinh", {Op::sinh, 1}},     {"cosh", {Op::cosh, 1}},     {"tanh", {Op::tanh, 1}},
        {"arcsin", {Op::arcsin, 1}}, {"arccos", {Op::arccos, 1}}, {"arctan", {Op::arctan, 1}},
        {"min", {Op::min, -1}},      {"max", {Op::max, -1}},      {"lt", {Op::lt, 2}},
        {"leq", {Op::leq, 2}},       {"gt", {Op::gt, 2}},         {"geq", {Op::geq, 2}},
        {"eq", {Op::eq, 2}},         {"neq", {Op::neq, 2}},       {"and", {Op::and_, -1}},
        {"or", {Op::or_, -1}},       {"xor", {Op::xor_, -1}},     {"not", {Op::not_, 1}}};
    auto it = ops.find(op);
    if (it == ops.end() || ns_of(kids[0]) != mathml)
      fail(file, line_of(kids[0]), op, "MathML operator not supported", supported_math);
    const auto [code, arity] = it->second;
    const std::size_t count = args.size();
    const bool ok = arity == -1   ? count >= 1
                    : arity == -2 ? (count == 1 || count == 2)
                                  : count == static_cast<std::size_t>(arity);
    if (!ok) fail(file, line, op, "wrong number of arguments (" + std::to_string(count) + ")");
    if ((degree && code != Op::root) || (logbase && code != Op::log))
      fail(file, line, op, "unexpected qualifier", "degree in root, logbase in log");
    if (code == Op::root) args.push_back(degree ? *degree : make(Op::number, {}, line, 2.0));
    if (code == Op::log) args.push_back(logbase ? *logbase : make(Op::number, {}, line, 10.0));
    return make(code, std::move(args), line);
  }

  void math(xmlNode* m, const std::string& component) {
    for (xmlNode* a : element_children(m)) {
      const int line = line_of(a);
      if (ns_of(a) != mathml)
        fail(file, line, local_name(a), "element outside MathML inside math", supported_math);
      auto kids = element_children(a);
      if (local_name(a) != "apply" || kids.size() != 3 || local_name(kids[0]) != "eq")
        fail(file, line, local_name(a), "only equations are supported at the top of math", "apply with eq");
      xmlNode* lhs = kids[1];
      RawEquation eq;
      eq.line = line;
      if (local_name(lhs) == "ci") {
        eq.variable = local_variable(component, text_of(lhs), line_of(lhs), "ci");
      } else if (local_name(lhs) == "apply") {
        auto d = element_children(lhs);
        if (d.size() != 3 || local_name(d[0]) != "diff" || local_name(d[1]) != "bvar" ||
            local_name(d[2]) != "ci")
          fail(file, line_of(lhs), "apply",
               "the left side of an equation must be a variable or its first derivative (implicit equations "
               "are "
               "not supported)",
               "ci, or diff with one bvar and a ci");
        auto b = element_children(d[1]);
        if (b.size() != 1 || local_name(b[0]) != "ci")
          fail(file, line_of(d[1]), "bvar", "the bound variable must be one ci (no degree)",
               "first derivatives");
        eq.is_rate = true;
        eq.bvar = local_variable(component, text_of(b[0]), line_of(b[0]), "ci");
        eq.variable = local_variable(component, text_of(d[2]), line_of(d[2]), "ci");
      } else {
        fail(file, line_of(lhs), local_name(lhs),
             "the left side of an equation must be a variable or its derivative",
             "ci, or diff with one bvar and a ci");
      }
      eq.expression = expression(kids[2], component);
      equations.push_back(std::move(eq));
    }
  }

  // ---- structure

  void read(const std::string& path, const ReadOptions& options) {
    file = path;
    model.file = path;
    units = UnitsResolver(path);
    xmlDoc* doc =
        xmlReadFile(path.c_str(), nullptr,
                    XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOWARNING | XML_PARSE_NOERROR);
    if (doc == nullptr) {
      const xmlError* e = xmlGetLastError();
      if (e == nullptr) throw InputError(path + ": cannot read the file");
      std::string msg = e->message != nullptr ? trim(e->message) : "not well-formed";
      if (e->code == XML_IO_LOAD_ERROR || e->line == 0)
        throw InputError(path + ": cannot read the file: " + msg);
      fail(path, e->line, "xml", "malformed XML: " + msg, "well-formed XML 1.0");
    }
    std::unique_ptr<xmlDoc, void (*)(xmlDoc*)> guard(doc, xmlFreeDoc);
    xmlNode* root = xmlDocGetRootElement(doc);
    if (root == nullptr || local_name(root) != "model" || !is_cellml_ns(ns_of(root)))
      fail(path, root != nullptr ? line_of(root) : 1, root != nullptr ? local_name(root) : "xml",
           "not a CellML model (root element in namespace '" + (root != nullptr ? ns_of(root) : "") + "')",
           "model in the CellML 1.0 or 1.1 namespace");
    model.name = attribute(root, "name").value_or("");

    std::vector<xmlNode*> components, groups, connections;
    for (xmlNode* c : element_children(root)) {
      if (!is_cellml_ns(ns_of(c))) continue;  // metadata, documentation: extension elements
      const std::string t = local_name(c);
      if (t == "units") {
        units.define("", attribute(c, "name").value_or(""), c);
      } else if (t == "component") {
        components.push_back(c);
      } else if (t == "group") {
        groups.push_back(c);
      } else if (t == "connection") {
        connections.push_back(c);
      } else {
        fail(path, line_of(c), t,
             t == "import" ? "imports are not supported (flatten the model first, e.g. with OpenCOR)"
                           : "CellML element not supported",
             supported_model_elements);
      }
    }
    // Components: their units first (variables may use them), then variables, then math.
    for (xmlNode* c : components) {
      const std::string name = attribute(c, "name").value_or("");
      if (name.empty()) fail(path, line_of(c), "component", "has no name");
      if (component_line.count(name) != 0)
        fail(path, line_of(c), "component", "'" + name + "' defined twice");
      component_line[name] = line_of(c);
      by_component[name];
      for (xmlNode* k : element_children(c))
        if (is_cellml_ns(ns_of(k)) && local_name(k) == "units")
          units.define(name, attribute(k, "name").value_or(""), k);
    }
    for (xmlNode* c : components) {
      const std::string name = attribute(c, "name").value_or("");
      for (xmlNode* k : element_children(c)) {
        const std::string t = local_name(k);
        if (ns_of(k) == mathml && t == "math") continue;
        if (!is_cellml_ns(ns_of(k))) continue;
        if (t == "units") continue;
        if (t != "variable")
          fail(path, line_of(k), t,
               t == "reaction" ? "reactions are not supported" : "element not supported in a component",
               supported_component_elements);
        add_variable(name, k);
      }
    }
    incoming.assign(model.variables.size(), -1);
    for (xmlNode* g : groups) group(g);
    for (xmlNode* c : connections) connection(c);
    resolve_sources();
    for (xmlNode* c : components) {
      const std::string name = attribute(c, "name").value_or("");
      for (xmlNode* k : element_children(c))
        if (ns_of(k) == mathml && local_name(k) == "math") math(k, name);
    }
    classify(options);
  }

  void add_variable(const std::string& component, xmlNode* k) {
    const int line = line_of(k);
    Variable v;
    v.component = component;
    v.name = attribute(k, "name").value_or("");
    if (v.name.empty()) fail(file, line, "variable", "has no name");
    v.units = attribute(k, "units").value_or("");
    if (v.units.empty()) fail(file, line, "variable", "'" + v.name + "' has no units");
    v.units_value = units.resolve(component, v.units, line, "variable");
    v.line = line;
    RawVariable r;
    r.public_interface = attribute(k, "public_interface").value_or("none");
    r.private_interface = attribute(k, "private_interface").value_or("none");
    r.initial_value = attribute(k, "initial_value");
    if (by_component[component].count(v.name) != 0)
      fail(file, line, "variable", "'" + v.name + "' defined twice in component '" + component + "'");
    const int index = static_cast<int>(model.variables.size());
    by_component[component][v.name] = index;
    v.source = -1;
    model.variables.push_back(std::move(v));
    raw.push_back(std::move(r));
  }

  void group(xmlNode* g) {
    bool encapsulation = false;
    for (xmlNode* k : element_children(g)) {
      if (local_name(k) != "relationship_ref") continue;
      const std::string rel = attribute(k, "relationship").value_or("");
      if (rel == "encapsulation")
        encapsulation = true;
      else if (rel != "containment")
        fail(file, line_of(k), "relationship_ref", "relationship '" + rel + "' not supported",
             "encapsulation, containment");
    }
    if (!encapsulation) return;  // containment is only documentation
    std::function<void(xmlNode*, const std::string&)> walk = [&](xmlNode* node, const std::string& up) {
      for (xmlNode* k : element_children(node)) {
        if (local_name(k) != "component_ref") continue;
        const std::string c = attribute(k, "component").value_or("");
        if (component_line.count(c) == 0) fail(file, line_of(k), "component_ref", "no component '" + c + "'");
        if (!up.empty()) {
          if (parent.count(c) != 0 && parent[c] != up)
            fail(file, line_of(k), "component_ref", "component '" + c + "' has two parents");
          parent[c] = up;
        }
        walk(k, c);
      }
    };
    walk(g, "");
  }

  std::vector<int> incoming;  // per variable: the variable it takes its value from, or -1

  /// The interface of a variable of component `c` towards component `other`.
  std::string interface_towards(int v, const std::string& c, const std::string& other) {
    auto p = parent.find(other);
    const bool other_is_child = p != parent.end() && p->second == c;
    return other_is_child ? raw[static_cast<std::size_t>(v)].private_interface
                          : raw[static_cast<std::size_t>(v)].public_interface;
  }

  void connection(xmlNode* c) {
    std::string c1, c2;
    for (xmlNode* k : element_children(c))
      if (local_name(k) == "map_components") {
        c1 = attribute(k, "component_1").value_or("");
        c2 = attribute(k, "component_2").value_or("");
        for (const auto& name : {c1, c2})
          if (component_line.count(name) == 0)
            fail(file, line_of(k), "map_components", "no component '" + name + "'");
      }
    if (c1.empty()) fail(file, line_of(c), "connection", "has no map_components");
    for (xmlNode* k : element_children(c)) {
      if (local_name(k) == "map_components") continue;
      if (local_name(k) != "map_variables")
        fail(file, line_of(k), local_name(k), "unexpected in a connection", "map_components, map_variables");
      const int line = line_of(k);
      const int v1 = local_variable(c1, attribute(k, "variable_1").value_or(""), line, "map_variables");
      const int v2 = local_variable(c2, attribute(k, "variable_2").value_or(""), line, "map_variables");
      const Variable& a = model.variables[static_cast<std::size_t>(v1)];
      const Variable& b = model.variables[static_cast<std::size_t>(v2)];
      if (!a.units_value.same_dimension(b.units_value))
        fail(file, line, "map_variables",
             "units mismatch: " + a.full_name() + " [" + a.units + "] and " + b.full_name() + " [" + b.units +
                 "] are of different dimensions",
             "connected variables of the same dimension; their scales may differ (converted)");
      const std::string i1 = interface_towards(v1, c1, c2), i2 = interface_towards(v2, c2, c1);
      int into = -1, from = -1;
      if (i1 == "in" && i2 == "out")
        into = v1, from = v2;
      else if (i1 == "out" && i2 == "in")
        into = v2, from = v1;
      else
        fail(file, line, "map_variables",
             "interfaces of " + a.full_name() + " (" + i1 + ") and " + b.full_name() + " (" + i2 +
                 ") do not connect",
             "one 'in' and one 'out' (public between siblings, private from a parent to its child)");
      if (incoming[static_cast<std::size_t>(into)] >= 0 && incoming[static_cast<std::size_t>(into)] != from)
        fail(file, line, "map_variables",
             model.variables[static_cast<std::size_t>(into)].full_name() +
                 " is the 'in' end of two connections");
      incoming[static_cast<std::size_t>(into)] = from;
    }
  }

  void resolve_sources() {
    for (std::size_t v = 0; v < model.variables.size(); ++v) {
      int s = static_cast<int>(v);
      for (std::size_t hops = 0; incoming[static_cast<std::size_t>(s)] >= 0; ++hops) {
        if (hops > model.variables.size())
          fail(file, model.variables[v].line, "map_variables",
               model.variables[v].full_name() + " is connected in a cycle of 'in' ends");
        s = incoming[static_cast<std::size_t>(s)];
      }
      model.variables[v].source = s;
    }
  }

  void classify(const ReadOptions& options) {
    auto& vars = model.variables;
    auto var = [&vars](int i) -> Variable& { return vars[static_cast<std::size_t>(i)]; };
    for (std::size_t v = 0; v < vars.size(); ++v) {
      if (vars[v].source != static_cast<int>(v)) {
        if (raw[v].initial_value)
          fail(file, vars[v].line, "variable",
               vars[v].full_name() + " takes its value from a connection and has an initial_value too",
               "initial_value only on the connection's 'out' end");
        vars[v].kind = Kind::unused;
        continue;
      }
      if (auto iv = raw[v].initial_value) {
        auto x = parse_number(trim(*iv));
        if (!x)
          fail(file, vars[v].line, "variable",
               vars[v].full_name() + ": initial_value '" + *iv + "' is not a number",
               "numbers (initial values by variable name are not supported)");
        vars[v].has_initial_value = true;
        vars[v].initial_value = *x;
      }
    }
    std::vector<int> equation_of(vars.size(), -1);
    int time_source = -1;
    for (std::size_t k = 0; k < equations.size(); ++k) {
      RawEquation& eq = equations[k];
      const Variable& lhs = var(eq.variable);
      if (lhs.source != eq.variable)
        fail(file, eq.line, "math",
             lhs.full_name() + " takes its value from a connection ('in'): it cannot be computed here",
             "equations for variables of their own component");
      if (equation_of[static_cast<std::size_t>(eq.variable)] >= 0)
        fail(file, eq.line, "math",
             "a second equation for " + lhs.full_name() + " (first at line " +
                 std::to_string(
                     equations[static_cast<std::size_t>(equation_of[static_cast<std::size_t>(eq.variable)])]
                         .line) +
                 ")");
      equation_of[static_cast<std::size_t>(eq.variable)] = static_cast<int>(k);
      if (eq.is_rate) {
        const int t = var(eq.bvar).source;
        if (time_source >= 0 && t != time_source)
          fail(file, eq.line, "bvar", "a second independent variable " + var(t).full_name(),
               "one time variable for all derivatives");
        time_source = t;
      }
    }
    int stimulus = -1;
    if (!options.stimulus.empty()) {
      stimulus = model.find(options.stimulus);
      if (stimulus < 0) throw InputError(file + ": no variable '" + options.stimulus + "' (the stimulus)");
      if (equation_of[static_cast<std::size_t>(stimulus)] >= 0 &&
          equations[static_cast<std::size_t>(equation_of[static_cast<std::size_t>(stimulus)])].is_rate)
        throw InputError(file + ": the stimulus " + options.stimulus + " is a state, not a current");
    }
    if (time_source < 0) fail(file, 0, "model", "no rate equation (diff) found", "models with states");
    model.time = time_source;
    var(time_source).kind = Kind::time;
    if (var(time_source).has_initial_value || equation_of[static_cast<std::size_t>(time_source)] >= 0)
      fail(file, var(time_source).line, "variable",
           "the time " + var(time_source).full_name() + " has a value");

    // Which variables the rates need (the rest is ignored, so that loose ends do not matter).
    std::vector<char> needed(vars.size(), 0);
    std::function<void(const Expression&)> mark = [&](const Expression& e) {
      if (e.op == Op::variable && !needed[static_cast<std::size_t>(e.variable)]) {
        needed[static_cast<std::size_t>(e.variable)] = 1;
        const int q = equation_of[static_cast<std::size_t>(e.variable)];
        if (q >= 0 && e.variable != stimulus) mark(*equations[static_cast<std::size_t>(q)].expression);
      }
      for (const auto& a : e.args) mark(*a);
    };
    for (const auto& eq : equations)
      if (eq.is_rate) {
        needed[static_cast<std::size_t>(eq.variable)] = 1;
        mark(*eq.expression);
      }

    for (std::size_t v = 0; v < vars.size(); ++v) {
      if (vars[v].source != static_cast<int>(v) || static_cast<int>(v) == time_source) continue;
      const int q = equation_of[v];
      if (static_cast<int>(v) == stimulus) {
        vars[v].kind = Kind::stimulus;
      } else if (q >= 0 && equations[static_cast<std::size_t>(q)].is_rate) {
        vars[v].kind = Kind::state;
        if (!vars[v].has_initial_value)
          fail(file, vars[v].line, "variable", "the state " + vars[v].full_name() + " has no initial_value",
               "states with a numeric initial_value");
      } else if (q >= 0) {
        vars[v].kind = Kind::algebraic;
        if (vars[v].has_initial_value)
          fail(file, vars[v].line, "variable",
               vars[v].full_name() + " has an initial_value and an equation (line " +
                   std::to_string(equations[static_cast<std::size_t>(q)].line) + ")",
               "an initial_value only for states and constants");
      } else if (vars[v].has_initial_value) {
        vars[v].kind = Kind::parameter;
      } else if (needed[v]) {
        fail(file, vars[v].line, "variable",
             vars[v].full_name() + " has no initial_value and no equation (a missing initial value)",
             "constants with an initial_value, or an equation");
      } else {
        vars[v].kind = Kind::unused;
      }
    }
    // An equation nothing needs that reads a variable without a value is dropped too (a loose
    // end of the file, e.g. a diagnostic variable): it is never computed.
    std::function<bool(const Expression&)> reads_unused = [&](const Expression& e) {
      if (e.op == Op::variable && var(e.variable).kind == Kind::unused) return true;
      return std::any_of(e.args.begin(), e.args.end(),
                         [&](const ExpressionPtr& a) { return reads_unused(*a); });
    };
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t v = 0; v < vars.size(); ++v)
        if (vars[v].kind == Kind::algebraic && !needed[v] &&
            reads_unused(*equations[static_cast<std::size_t>(equation_of[v])].expression)) {
          vars[v].kind = Kind::unused;
          changed = true;
        }
    }
    model.stimulus = stimulus;
    // The expressions: stimulus and time references replaced.
    std::function<ExpressionPtr(const ExpressionPtr&)> substitute =
        [&](const ExpressionPtr& e) -> ExpressionPtr {
      if (e->op == Op::variable) {
        const Kind k = var(e->variable).kind;
        if (k == Kind::time || k == Kind::stimulus) {
          auto r = std::make_shared<Expression>(*e);
          r->op = k == Kind::time ? Op::time : Op::stimulus;
          r->variable = -1;
          return r;
        }
        return e;
      }
      if (e->args.empty()) return e;
      auto r = std::make_shared<Expression>(*e);
      for (auto& a : r->args) a = substitute(a);
      return r;
    };
    for (std::size_t v = 0; v < vars.size(); ++v)
      if (vars[v].kind == Kind::parameter) model.parameters.push_back(static_cast<int>(v));
    for (const auto& eq : equations) {
      if (!eq.is_rate) continue;
      model.states.push_back(eq.variable);
      // d v / d t_local -> d v / d t_source: times factor(t_source) / factor(t_local).
      const double ratio = var(time_source).units_value.factor / var(eq.bvar).units_value.factor;
      ExpressionPtr rhs = substitute(eq.expression);
      if (std::abs(ratio - 1.0) > 1e-14)
        rhs = make(Op::times, {make(Op::number, {}, eq.line, ratio), rhs}, eq.line);
      model.rates.push_back({eq.variable, rhs, eq.line});
    }
    // Topological order of the needed algebraic equations; a cycle is an algebraic loop.
    std::vector<int> state(vars.size(), 0);  // 0 new, 1 on the path, 2 done
    std::vector<int> path;
    std::function<void(int)> visit;
    std::function<void(const Expression&)> visit_expression = [&](const Expression& e) {
      if (e.op == Op::variable && var(e.variable).kind == Kind::algebraic) visit(e.variable);
      for (const auto& a : e.args) visit_expression(*a);
    };
    visit = [&](int v) {
      if (state[static_cast<std::size_t>(v)] == 2) return;
      const RawEquation& eq = equations[static_cast<std::size_t>(equation_of[static_cast<std::size_t>(v)])];
      if (state[static_cast<std::size_t>(v)] == 1) {
        std::string cycle;
        auto start = std::find(path.begin(), path.end(), v);
        for (auto it = start; it != path.end(); ++it) cycle += var(*it).full_name() + " -> ";
        fail(file, eq.line, "math", "algebraic loop: " + cycle + var(v).full_name(),
             "explicit equations that can be ordered; no algebraic loops");
      }
      state[static_cast<std::size_t>(v)] = 1;
      path.push_back(v);
      visit_expression(*eq.expression);
      path.pop_back();
      state[static_cast<std::size_t>(v)] = 2;
      model.algebraic.push_back({v, substitute(eq.expression), eq.line});
    };
    for (std::size_t v = 0; v < vars.size(); ++v)
      if (vars[v].kind == Kind::algebraic) visit(static_cast<int>(v));
  }
};

}  // namespace

int Model::find(const std::string& full_name) const {
  const auto slash = full_name.find('/');
  if (slash == std::string::npos) return -1;
  const std::string c = full_name.substr(0, slash), n = full_name.substr(slash + 1);
  for (const auto& v : variables)
    if (v.component == c && v.name == n) return v.source;
  return -1;
}

UnitsValue standard_units(const std::string& name) {
  auto it = standard_table().find(name);
  if (it == standard_table().end()) throw InputError("no CellML standard units '" + name + "'");
  return it->second;
}

Model read_cellml_model(const std::string& path, const ReadOptions& options) {
  Reader r;
  r.read(path, options);
  return std::move(r.model);
}

double evaluate(const Expression& e, const std::vector<double>& values, double time, double stimulus) {
  auto arg = [&](std::size_t k) { return evaluate(*e.args[k], values, time, stimulus); };
  const std::size_t n = e.args.size();
  switch (e.op) {
    case Op::number:
      return e.value;
    case Op::variable:
      return values[static_cast<std::size_t>(e.variable)];
    case Op::time:
      return time;
    case Op::stimulus:
      return stimulus;
    case Op::plus: {
      double s = 0;
      for (std::size_t k = 0; k < n; ++k) s += arg(k);
      return s;
    }
    case Op::minus:
      return n == 1 ? -arg(0) : arg(0) - arg(1);
    case Op::times: {
      double p = 1;
      for (std::size_t k = 0; k < n; ++k) p *= arg(k);
      return p;
    }
    case Op::divide:
      return arg(0) / arg(1);
    case Op::power:
      return std::pow(arg(0), arg(1));
    case Op::root:
      return arg(1) == 2.0 ? std::sqrt(arg(0)) : std::pow(arg(0), 1.0 / arg(1));
    case Op::exp:
      return std::exp(arg(0));
    case Op::ln:
      return std::log(arg(0));
    case Op::log:
      return arg(1) == 10.0 ? std::log10(arg(0)) : std::log(arg(0)) / std::log(arg(1));
    case Op::abs:
      return std::abs(arg(0));
    case Op::floor:
      return std::floor(arg(0));
    case Op::ceiling:
      return std::ceil(arg(0));
    case Op::sin:
      return std::sin(arg(0));
    case Op::cos:
      return std::cos(arg(0));
    case Op::tan:
      return std::tan(arg(0));
    case Op::sinh:
      return std::sinh(arg(0));
    case Op::cosh:
      return std::cosh(arg(0));
    case Op::tanh:
      return std::tanh(arg(0));
    case Op::arcsin:
      return std::asin(arg(0));
    case Op::arccos:
      return std::acos(arg(0));
    case Op::arctan:
      return std::atan(arg(0));
    case Op::min: {
      double m = arg(0);
      for (std::size_t k = 1; k < n; ++k) m = std::min(m, arg(k));
      return m;
    }
    case Op::max: {
      double m = arg(0);
      for (std::size_t k = 1; k < n; ++k) m = std::max(m, arg(k));
      return m;
    }
    case Op::lt:
      return arg(0) < arg(1) ? 1 : 0;
    case Op::leq:
      return arg(0) <= arg(1) ? 1 : 0;
    case Op::gt:
      return arg(0) > arg(1) ? 1 : 0;
    case Op::geq:
      return arg(0) >= arg(1) ? 1 : 0;
    case Op::eq:
      return arg(0) == arg(1) ? 1 : 0;
    case Op::neq:
      return arg(0) != arg(1) ? 1 : 0;
    case Op::and_: {
      for (std::size_t k = 0; k < n; ++k)
        if (arg(k) == 0) return 0;
      return 1;
    }
    case Op::or_: {
      for (std::size_t k = 0; k < n; ++k)
        if (arg(k) != 0) return 1;
      return 0;
    }
    case Op::xor_: {
      int c = 0;
      for (std::size_t k = 0; k < n; ++k) c += arg(k) != 0;
      return c % 2;
    }
    case Op::not_:
      return arg(0) == 0 ? 1 : 0;
    case Op::piecewise: {
      const std::size_t pieces = e.has_otherwise ? n - 1 : n;
      for (std::size_t k = 0; k + 1 < pieces + 1 && k < pieces; k += 2)
        if (arg(k + 1) != 0) return arg(k);
      return e.has_otherwise ? arg(n - 1) : std::nan("");
    }
  }
  return std::nan("");
}

}  // namespace muscle_emg::cellml
