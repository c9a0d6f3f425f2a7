// The CellML code generator: the model's equations become one expression DAG (hash-consed, so
// equal sub-expressions are computed once), rewritten for the kernel (x/(e^x - 1) by a branch-free
// series-or-quotient select, exponentials of commensurate affine arguments from one exp and its
// integer powers), split by what they depend on (parameters only: once per call; time only: once
// per stage; states: per cell) and printed as C++. See docs/cell.md.
#include "muscle_emg/cell/cellml_codegen.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "muscle_emg/cell/cellml_model.hpp"
#include "muscle_emg/util/error.hpp"
#include "sha256.hpp"

namespace muscle_emg {

namespace {

using cellml::Expression;
using cellml::Kind;
using cellml::Model;
using cellml::Op;

constexpr const char* generator_version = "muscle-emg-cellml-codegen 1";

enum class Leaf { none, number, parameter, state, time, stimulus, exprel };

struct Node {
  Leaf leaf = Leaf::none;  // none: an operator (op)
  Op op = Op::number;
  double value = 0.0;  // number
  int index = -1;      // parameter or state index
  bool has_otherwise = false;
  std::vector<int> args;
  int level = 0;  // 0: parameters only, 1: time, 2: per cell
  bool boolean = false;
};

bool is_relation(Op op) {
  return op == Op::lt || op == Op::leq || op == Op::gt || op == Op::geq || op == Op::eq || op == Op::neq ||
         op == Op::and_ || op == Op::or_ || op == Op::xor_ || op == Op::not_;
}

double apply_op(Op op, const std::vector<double>& a) {
  auto e = std::make_shared<Expression>();
  e->op = op;
  for (double x : a) {
    auto c = std::make_shared<Expression>();
    c->op = Op::number;
    c->value = x;
    e->args.push_back(c);
  }
  return cellml::evaluate(*e, {}, 0.0, 0.0);
}

/// The expression DAG: nodes are interned, so a node's id is its identity; args precede nodes.
class Dag {
 public:
  std::vector<Node> nodes;

  int number(double v) {
    Node n;
    n.leaf = Leaf::number;
    n.value = v;
    return add(std::move(n));
  }
  int leaf(Leaf kind, int index = -1) {
    Node n;
    n.leaf = kind;
    n.index = index;
    return add(std::move(n));
  }
  int op(Op o, std::vector<int> args, bool otherwise = false) {
    Node n;
    n.op = o;
    n.args = std::move(args);
    n.has_otherwise = otherwise;
    return add(std::move(n));
  }
  /// exprel(u) = u / (e^u - 1) from u and e = e^u.
  int exprel_node(int u, int e) {
    Node n;
    n.leaf = Leaf::exprel;
    n.args = {u, e};
    return add(std::move(n));
  }
  const Node& operator[](int id) const { return nodes[static_cast<std::size_t>(id)]; }
  bool is_number(int id, double v) const {
    return (*this)[id].leaf == Leaf::number && (*this)[id].value == v;
  }

 private:
  std::map<std::tuple<int, int, std::uint64_t, int, bool, std::vector<int>>, int> index_;

  int add(Node n) {
    if (n.leaf == Leaf::none) {
      // Simplifications that keep the value: unary plus/times, numbers folded, integer powers.
      if ((n.op == Op::plus || n.op == Op::times || n.op == Op::min || n.op == Op::max) && n.args.size() == 1)
        return n.args[0];
      const bool all_numbers = std::all_of(n.args.begin(), n.args.end(),
                                           [this](int a) { return (*this)[a].leaf == Leaf::number; });
      if (all_numbers && n.op != Op::piecewise) {
        std::vector<double> values;
        for (int a : n.args) values.push_back((*this)[a].value);
        return number(apply_op(n.op, values));
      }
      if (n.op == Op::power && (*this)[n.args[1]].leaf == Leaf::number) {
        const double p = (*this)[n.args[1]].value;
        if (p == std::round(p) && std::abs(p) <= 16 && p != 0)
          return integer_power(n.args[0], static_cast<int>(p));
        if (p == 0.5) return op(Op::root, {n.args[0], number(2.0)});
      }
      if (n.op == Op::divide) {
        if (auto r = removable_singularity(n.args[0], n.args[1])) return *r;
      }
    }
    std::uint64_t bits;
    static_assert(sizeof bits == sizeof n.value);
    std::memcpy(&bits, &n.value, sizeof bits);
    auto key = std::make_tuple(static_cast<int>(n.leaf), static_cast<int>(n.op), bits, n.index,
                               n.has_otherwise, n.args);
    if (auto it = index_.find(key); it != index_.end()) return it->second;
    n.level = n.leaf == Leaf::time ? 1 : (n.leaf == Leaf::state || n.leaf == Leaf::stimulus) ? 2 : 0;
    for (int a : n.args) n.level = std::max(n.level, (*this)[a].level);
    n.boolean = n.leaf == Leaf::none && is_relation(n.op);
    const int id = static_cast<int>(nodes.size());
    nodes.push_back(std::move(n));
    index_[key] = id;
    return id;
  }

 public:
  /// x^k by squarings, k != 0 (negative: the reciprocal).
  int integer_power(int x, int k) {
    if (k < 0) return op(Op::divide, {number(1.0), integer_power(x, -k)});
    int result = -1, square = x;
    for (int bit = 0; (1 << bit) <= k; ++bit) {
      if (bit > 0) square = op(Op::times, {square, square});
      if (k & (1 << bit)) result = result < 0 ? square : op(Op::times, {result, square});
    }
    return result;
  }

 private:
  /// A product's numeric coefficient and its other factors with their powers.
  struct Factors {
    double coefficient = 1.0;
    std::map<int, int> powers;
  };
  Factors factors(int id) const {
    Factors f;
    const Node& n = (*this)[id];
    if (n.leaf == Leaf::number) {
      f.coefficient = n.value;
    } else if (n.leaf == Leaf::none && n.op == Op::times) {
      for (int a : n.args) {
        Factors g = factors(a);
        f.coefficient *= g.coefficient;
        for (auto [k, p] : g.powers) f.powers[k] += p;
      }
    } else if (n.leaf == Leaf::none && n.op == Op::divide) {
      Factors a = factors(n.args[0]), b = factors(n.args[1]);
      f.coefficient = a.coefficient / b.coefficient;
      f.powers = a.powers;
      for (auto [k, p] : b.powers) f.powers[k] -= p;
    } else if (n.leaf == Leaf::none && n.op == Op::minus && n.args.size() == 1) {
      f = factors(n.args[0]);
      f.coefficient = -f.coefficient;
    } else {
      f.powers[id] = 1;
    }
    for (auto it = f.powers.begin(); it != f.powers.end();)
      it = it->second == 0 ? f.powers.erase(it) : std::next(it);
    return f;
  }

  /// N / (e^u - 1) or N / (1 - e^u) with N = K u, K free of the states: K * exprel(u) (or -K *
  /// exprel(u)), exprel(u) = u / (e^u - 1) continued by 1 at u = 0 (a removable singularity).
  std::optional<int> removable_singularity(int numerator, int denominator) {
    const Node& d = (*this)[denominator];
    if (d.leaf != Leaf::none || d.args.size() != 2) return std::nullopt;
    int e = -1;
    double sign = 0;
    if (d.op == Op::minus && is_number(d.args[1], 1.0) && is_exp(d.args[0])) e = d.args[0], sign = 1;
    if (d.op == Op::minus && is_number(d.args[0], 1.0) && is_exp(d.args[1])) e = d.args[1], sign = -1;
    if (d.op == Op::plus && is_number(d.args[1], -1.0) && is_exp(d.args[0])) e = d.args[0], sign = 1;
    if (d.op == Op::plus && is_number(d.args[0], -1.0) && is_exp(d.args[1])) e = d.args[1], sign = 1;
    if (e < 0) return std::nullopt;
    const int u = (*this)[e].args[0];
    if ((*this)[u].level < 2) return std::nullopt;  // no singularity in the hot loop to guard
    Factors fn = factors(numerator), fu = factors(u);
    if (fu.coefficient == 0) return std::nullopt;
    double k = sign * fn.coefficient / fu.coefficient;
    std::map<int, int> rest = fn.powers;
    for (auto [id, p] : fu.powers) rest[id] -= p;
    std::vector<int> constant_factors;
    for (auto [id, p] : rest) {
      if (p == 0) continue;
      if ((*this)[id].level >= 2) return std::nullopt;  // N is not proportional to u
      constant_factors.push_back(integer_power(id, p));
    }
    const int exprel = exprel_node(u, e);
    if (constant_factors.empty() && k == 1.0) return exprel;
    std::vector<int> product = {number(k)};
    product.insert(product.end(), constant_factors.begin(), constant_factors.end());
    product.push_back(exprel);
    return op(Op::times, product);
  }
  bool is_exp(int id) const { return (*this)[id].leaf == Leaf::none && (*this)[id].op == Op::exp; }
};

// ------------------------------------------------------------------ exponential merging

/// a * x + (c + sum of level-0/1 terms): an affine form in one per-cell node x (-1: constant).
struct Affine {
  int x = -1;
  double slope = 0.0;
  double constant = 0.0;
  std::vector<std::pair<double, int>> terms;  // coefficient, node (level <= 1)
};

std::optional<Affine> affine(const Dag& dag, int id) {
  const Node& n = dag[id];
  Affine a;
  if (n.leaf == Leaf::number) {
    a.constant = n.value;
    return a;
  }
  if (n.level < 2) {
    a.terms.push_back({1.0, id});
    return a;
  }
  auto scaled = [](Affine f, double c) {
    f.slope *= c;
    f.constant *= c;
    for (auto& t : f.terms) t.first *= c;
    return f;
  };
  auto atomic = [&] {
    Affine f;
    f.x = id;
    f.slope = 1.0;
    return f;
  };
  if (n.leaf != Leaf::none) return atomic();
  if (n.op == Op::plus || (n.op == Op::minus && n.args.size() == 2)) {
    Affine sum;
    for (std::size_t k = 0; k < n.args.size(); ++k) {
      auto f = affine(dag, n.args[k]);
      if (!f) return atomic();
      if (n.op == Op::minus && k == 1) f = scaled(*f, -1.0);
      if (f->x >= 0 && sum.x >= 0 && f->x != sum.x) return atomic();
      if (f->x >= 0) sum.x = f->x;
      sum.slope += f->slope;
      sum.constant += f->constant;
      sum.terms.insert(sum.terms.end(), f->terms.begin(), f->terms.end());
    }
    return sum;
  }
  if (n.op == Op::minus) {
    auto f = affine(dag, n.args[0]);
    return f ? scaled(*f, -1.0) : atomic();
  }
  if (n.op == Op::times) {
    double c = 1.0;
    int variable = -1;
    for (int arg : n.args) {
      if (dag[arg].leaf == Leaf::number)
        c *= dag[arg].value;
      else if (variable < 0)
        variable = arg;
      else
        return atomic();
    }
    auto f = affine(dag, variable);
    return f ? scaled(*f, c) : atomic();
  }
  if (n.op == Op::divide && dag[n.args[1]].leaf == Leaf::number) {
    auto f = affine(dag, n.args[0]);
    return f ? scaled(*f, 1.0 / dag[n.args[1]].value) : atomic();
  }
  return atomic();
}

/// p/q with q <= 1000 within 1e-12 relative of r, by continued fractions.
std::optional<std::pair<long, long>> rational(double r) {
  long p0 = 0, q0 = 1, p1 = 1, q1 = 0;
  double x = r;
  for (int k = 0; k < 20; ++k) {
    const double a = std::floor(x);
    const long p2 = static_cast<long>(a) * p1 + p0, q2 = static_cast<long>(a) * q1 + q0;
    if (q2 > 1000) break;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
    if (std::abs(static_cast<double>(p1) / static_cast<double>(q1) - r) <= 1e-12 * std::abs(r))
      return {{p1, q1}};
    if (x - a == 0) break;
    x = 1.0 / (x - a);
  }
  return std::nullopt;
}

/// Rebuilds the DAG with exponentials of commensurate affine arguments in the same per-cell
/// node x merged: e^(a_i x + b_i) = e^(b_i) * (e^(s x))^(k_i), k_i integers, |k_i| <= 256.
std::pair<Dag, std::vector<int>> merge_exponentials(const Dag& old, const std::vector<int>& roots) {
  std::map<int, std::vector<std::pair<int, Affine>>> groups;  // x -> exps
  for (std::size_t id = 0; id < old.nodes.size(); ++id) {
    const Node& n = old.nodes[id];
    if (n.leaf != Leaf::none || n.op != Op::exp || n.level < 2) continue;
    auto f = affine(old, n.args[0]);
    if (f && f->x >= 0 && f->slope != 0) groups[f->x].push_back({static_cast<int>(id), *f});
  }
  struct Plan {
    int x;
    double s;
    int k;
    Affine form;
  };
  std::map<int, Plan> plans;  // exp node -> how to rebuild it
  for (auto& [x, members] : groups) {
    std::set<double> slopes;
    for (auto& m : members) slopes.insert(m.second.slope);
    if (members.size() < 2) continue;
    double reference = *slopes.begin();
    for (double a : slopes) reference = std::abs(a) < std::abs(reference) ? a : reference;
    std::vector<std::pair<long, long>> ratios;
    bool ok = true;
    for (auto& m : members) {
      auto r = rational(m.second.slope / reference);
      if (!r)
        ok = false;
      else
        ratios.push_back(*r);
    }
    if (!ok) continue;
    long lcm = 1;
    for (auto [p, q] : ratios) lcm = std::lcm(lcm, q);
    long gcd = 0;
    std::vector<long> ks;
    for (auto [p, q] : ratios) {
      ks.push_back(p * (lcm / q));
      gcd = std::gcd(gcd, std::abs(ks.back()));
    }
    for (long& k : ks) k /= gcd;
    if (std::any_of(ks.begin(), ks.end(), [](long k) { return std::abs(k) > 256; })) continue;
    const double s = reference * static_cast<double>(gcd) / static_cast<double>(lcm);
    for (std::size_t i = 0; i < members.size(); ++i)
      plans[members[i].first] = Plan{x, s, static_cast<int>(ks[i]), members[i].second};
  }
  Dag dag;
  std::vector<int> map(old.nodes.size(), -1);
  std::map<std::pair<int, double>, int> bases;
  for (std::size_t id = 0; id < old.nodes.size(); ++id) {
    const Node& n = old.nodes[id];
    std::vector<int> args;
    for (int a : n.args) args.push_back(map[static_cast<std::size_t>(a)]);
    if (auto p = plans.find(static_cast<int>(id)); p != plans.end()) {
      const Plan& plan = p->second;
      const int x = map[static_cast<std::size_t>(plan.x)];
      auto [it, fresh] = bases.try_emplace({x, plan.s}, -1);
      if (fresh) it->second = dag.op(Op::exp, {dag.op(Op::times, {dag.number(plan.s), x})});
      const int power = dag.integer_power(it->second, plan.k);
      std::vector<int> intercept = {dag.number(plan.form.constant)};
      for (auto [c, t] : plan.form.terms)
        intercept.push_back(dag.op(Op::times, {dag.number(c), map[static_cast<std::size_t>(t)]}));
      const int b = dag.op(Op::plus, intercept);
      map[id] = dag.is_number(b, 0.0) ? power : dag.op(Op::times, {dag.op(Op::exp, {b}), power});
      continue;
    }
    switch (n.leaf) {
      case Leaf::number:
        map[id] = dag.number(n.value);
        break;
      case Leaf::parameter:
      case Leaf::state:
      case Leaf::time:
      case Leaf::stimulus:
        map[id] = dag.leaf(n.leaf, n.index);
        break;
      case Leaf::exprel:
        map[id] = dag.exprel_node(args[0], args[1]);
        break;
      case Leaf::none:
        // A per-cell value divided by one that is not: times the reciprocal, computed once per
        // call (a division costs several multiplications, and the kernel has many of these).
        if (n.op == Op::divide && dag[args[0]].level == 2 && dag[args[1]].level < 2) {
          const int reciprocal = dag[args[1]].leaf == Leaf::number
                                     ? dag.number(1.0 / dag[args[1]].value)
                                     : dag.op(Op::divide, {dag.number(1.0), args[1]});
          map[id] = dag.op(Op::times, {args[0], reciprocal});
        } else {
          map[id] = dag.op(n.op, args, n.has_otherwise);
        }
        break;
    }
  }
  std::vector<int> new_roots;
  for (int r : roots) new_roots.push_back(map[static_cast<std::size_t>(r)]);
  return {std::move(dag), new_roots};
}

// ------------------------------------------------------------------ the analysed model

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the CellML file");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool has_dimension(const cellml::UnitsValue& u, std::map<std::string, double> exponents) {
  return u.exponents == exponents;
}
const std::map<std::string, double> volt = {{"metre", 2}, {"kilogram", 1}, {"second", -3}, {"ampere", -1}};
const std::map<std::string, double> current_density = {{"ampere", 1}, {"metre", -2}};
const std::map<std::string, double> capacitance_density = {
    {"metre", -4}, {"kilogram", -1}, {"second", 4}, {"ampere", 2}};

/// The model with its roles (Vm, stimulus, Cm, temperature) and the conversions to the project's
/// units: kernel value of state k = model value * state_scale[k]; model time = t [ms] *
/// time_scale; model stimulus = stimulus_sign * stimulus_scale * i_stim [uA/cm^2].
struct Analysis {
  Model model;
  int vm = -1;                             // index into model.states
  int capacitance = -1, temperature = -1;  // indices into model.parameters
  double time_scale = 1.0, stimulus_scale = 1.0, stimulus_sign = 1.0;
  std::vector<double> state_scale;
  std::vector<int> outputs;  // variables
};

/// Values of every variable at the initial state, t = 0, the given stimulus (model units).
std::vector<double> initial_values(const Model& m, double stimulus) {
  std::vector<double> values(m.variables.size(), 0.0);
  for (int p : m.parameters)
    values[static_cast<std::size_t>(p)] = m.variables[static_cast<std::size_t>(p)].initial_value;
  for (int s : m.states)
    values[static_cast<std::size_t>(s)] = m.variables[static_cast<std::size_t>(s)].initial_value;
  for (const auto& eq : m.algebraic)
    values[static_cast<std::size_t>(eq.variable)] = cellml::evaluate(*eq.expression, values, 0.0, stimulus);
  return values;
}

std::string candidates(const Model& m, const std::vector<int>& variables) {
  std::string s;
  for (int v : variables) s += (s.empty() ? "" : ", ") + m.variables[static_cast<std::size_t>(v)].full_name();
  return s.empty() ? "none" : s;
}

Analysis analyse(const std::string& path, const CodegenOptions& options) {
  Analysis a;
  std::string stimulus = options.stimulus;
  if (stimulus.empty()) {
    const Model probe = cellml::read_cellml_model(path);
    std::vector<int> found;
    for (std::size_t v = 0; v < probe.variables.size(); ++v) {
      const auto& var = probe.variables[v];
      if (var.source == static_cast<int>(v) && (var.kind == Kind::parameter || var.kind == Kind::algebraic) &&
          has_dimension(var.units_value, current_density) &&
          lower(var.name).find("stim") != std::string::npos)
        found.push_back(static_cast<int>(v));
    }
    if (found.size() != 1)
      throw InputError(path +
                       ": model: cannot tell the stimulus variable (candidates: " + candidates(probe, found) +
                       "; a current density whose name contains 'stim'): name it (codegen --stimulus "
                       "component/variable)");
    stimulus = probe.variables[static_cast<std::size_t>(found[0])].full_name();
  }
  a.model = cellml::read_cellml_model(path, {stimulus});
  const Model& m = a.model;
  const auto& stim = m.variables[static_cast<std::size_t>(m.stimulus)];
  if (!has_dimension(stim.units_value, current_density))
    throw InputError(path + ":" + std::to_string(stim.line) + ": variable: the stimulus " + stim.full_name() +
                     " [" + stim.units +
                     "] is not a current density (supported: units of A/m^2, e.g. uA/cm^2)");
  a.stimulus_scale = 1e-2 / stim.units_value.factor;  // 1 uA/cm^2 = 1e-2 A/m^2
  const auto& time = m.variables[static_cast<std::size_t>(m.time)];
  if (!has_dimension(time.units_value, {{"second", 1}}))
    throw InputError(path + ":" + std::to_string(time.line) + ": variable: the time " + time.full_name() +
                     " [" + time.units + "] is not a time (supported: units of seconds, e.g. ms)");
  a.time_scale = 1e-3 / time.units_value.factor;

  // Vm: named, or the only voltage state, or the voltage state whose rate reads the stimulus.
  std::vector<int> voltages;
  for (std::size_t k = 0; k < m.states.size(); ++k)
    if (has_dimension(m.variables[static_cast<std::size_t>(m.states[k])].units_value, volt))
      voltages.push_back(static_cast<int>(k));
  if (!options.vm.empty()) {
    const int v = m.find(options.vm);
    auto it = std::find(m.states.begin(), m.states.end(), v);
    if (v < 0 || it == m.states.end())
      throw InputError(path + ": no state '" + options.vm +
                       "' (the membrane potential; states of units volt: " +
                       [&] {
                         std::vector<int> vs;
                         for (int k : voltages) vs.push_back(m.states[static_cast<std::size_t>(k)]);
                         return candidates(m, vs);
                       }() +
                       ")");
    a.vm = static_cast<int>(it - m.states.begin());
  } else {
    const auto with = initial_values(m, 1.0), without = initial_values(m, 0.0);
    std::vector<int> reading;
    for (int k : voltages) {
      const auto& rate = *m.rates[static_cast<std::size_t>(k)].expression;
      if (cellml::evaluate(rate, with, 0.0, 1.0) != cellml::evaluate(rate, without, 0.0, 0.0))
        reading.push_back(k);
    }
    if (voltages.size() == 1)
      a.vm = voltages[0];
    else if (reading.size() == 1)
      a.vm = reading[0];
    std::vector<int> vs;
    for (int k : voltages) vs.push_back(m.states[static_cast<std::size_t>(k)]);
    if (a.vm < 0)
      throw InputError(path + ": model: cannot tell the membrane potential (states of units volt: " +
                       candidates(m, vs) + "): name it (codegen --vm component/variable)");
  }
  const auto& vm = m.variables[static_cast<std::size_t>(m.states[static_cast<std::size_t>(a.vm)])];
  if (!has_dimension(vm.units_value, volt))
    throw InputError(path + ":" + std::to_string(vm.line) + ": variable: the membrane potential " +
                     vm.full_name() + " [" + vm.units +
                     "] is not a voltage (supported: units of volt, e.g. mV)");
  a.state_scale.assign(m.states.size(), 1.0);
  a.state_scale[static_cast<std::size_t>(a.vm)] = vm.units_value.factor / 1e-3;

  // The sign: positive i_stim must depolarize.
  {
    const auto& rate = *m.rates[static_cast<std::size_t>(a.vm)].expression;
    const double d1 = cellml::evaluate(rate, initial_values(m, 1.0), 0.0, 1.0);
    const double d0 = cellml::evaluate(rate, initial_values(m, 0.0), 0.0, 0.0);
    if (!(d1 != d0) || !std::isfinite(d1 - d0))
      throw InputError(path + ": model: the stimulus " + stim.full_name() +
                       " does not act on the membrane potential " + vm.full_name() +
                       " (supported: a stimulus current in the membrane's equation)");
    a.stimulus_sign = d1 > d0 ? 1.0 : -1.0;
  }
  for (std::size_t p = 0; p < m.parameters.size(); ++p) {
    const auto& var = m.variables[static_cast<std::size_t>(m.parameters[p])];
    if (has_dimension(var.units_value, capacitance_density) &&
        (a.capacitance < 0 ||
         (var.component == vm.component &&
          m.variables[static_cast<std::size_t>(m.parameters[static_cast<std::size_t>(a.capacitance)])]
                  .component != vm.component)))
      a.capacitance = static_cast<int>(p);
    if (has_dimension(var.units_value, {{"kelvin", 1}}) && a.temperature < 0)
      a.temperature = static_cast<int>(p);
  }
  for (const auto& name : options.outputs) {
    const int v = m.find(name);
    if (v < 0 || (m.variables[static_cast<std::size_t>(v)].kind != Kind::algebraic &&
                  m.variables[static_cast<std::size_t>(v)].kind != Kind::state))
      throw InputError(path + ": no algebraic variable or state '" + name + "' (an output)");
    a.outputs.push_back(v);
  }
  return a;
}

// ------------------------------------------------------------------ DAG from the model

struct Built {
  Dag dag;
  std::vector<int> rates;    // kernel units: per ms, Vm in mV
  std::vector<int> outputs;  // model units
};

Built build(const Analysis& a, bool merge) {
  const Model& m = a.model;
  Built b;
  Dag& dag = b.dag;
  std::vector<int> node_of(m.variables.size(), -1);
  for (std::size_t p = 0; p < m.parameters.size(); ++p)
    node_of[static_cast<std::size_t>(m.parameters[p])] = dag.leaf(Leaf::parameter, static_cast<int>(p));
  for (std::size_t k = 0; k < m.states.size(); ++k) {
    const int leaf = dag.leaf(Leaf::state, static_cast<int>(k));
    node_of[static_cast<std::size_t>(m.states[k])] =
        a.state_scale[k] == 1.0 ? leaf : dag.op(Op::times, {dag.number(1.0 / a.state_scale[k]), leaf});
  }
  const int time_leaf = dag.leaf(Leaf::time);
  const int stimulus_leaf = dag.leaf(Leaf::stimulus);
  std::function<int(const Expression&)> convert = [&](const Expression& e) -> int {
    switch (e.op) {
      case Op::number:
        return dag.number(e.value);
      case Op::variable: {
        const int n = node_of[static_cast<std::size_t>(e.variable)];
        MUSCLE_EMG_VERIFY(n >= 0, "codegen: a variable is read before it is computed");
        return n;
      }
      case Op::time:
        return time_leaf;
      case Op::stimulus:
        return stimulus_leaf;
      default:
        break;
    }
    std::vector<int> args;
    for (const auto& x : e.args) args.push_back(convert(*x));
    return dag.op(e.op, args, e.has_otherwise);
  };
  for (const auto& eq : m.algebraic) node_of[static_cast<std::size_t>(eq.variable)] = convert(*eq.expression);
  for (std::size_t k = 0; k < m.rates.size(); ++k) {
    const double c = a.time_scale * a.state_scale[k];
    const int r = convert(*m.rates[k].expression);
    b.rates.push_back(c == 1.0 ? r : dag.op(Op::times, {dag.number(c), r}));
  }
  for (int v : a.outputs) b.outputs.push_back(node_of[static_cast<std::size_t>(v)]);
  if (merge) {
    std::vector<int> roots = b.rates;
    roots.insert(roots.end(), b.outputs.begin(), b.outputs.end());
    auto [merged, new_roots] = merge_exponentials(b.dag, roots);
    Built out;
    out.dag = std::move(merged);
    out.rates.assign(new_roots.begin(), new_roots.begin() + static_cast<long>(b.rates.size()));
    out.outputs.assign(new_roots.begin() + static_cast<long>(b.rates.size()), new_roots.end());
    return out;
  }
  return b;
}

// ------------------------------------------------------------------ printing C++

std::string literal(double v) {
  if (std::isnan(v)) return "__builtin_nan(\"\")";
  if (std::isinf(v)) return v > 0 ? "__builtin_inf()" : "(-__builtin_inf())";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return v < 0 ? "(" + s + ")" : s;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// Names nodes in one context: 'a'/'b' (the two Heun stages) or 'c' (one evaluation).
class Printer {
 public:
  /// kernel: e^x by the inline kernel_exp (vectorized kernels); otherwise std::exp (reference).
  Printer(const Dag& dag, char context, bool kernel = false)
      : dag_(dag), context_(context), kernel_(kernel) {}

  std::string name(int id) const {
    const Node& n = dag_[id];
    switch (n.leaf) {
      case Leaf::number:
        return literal(n.value);
      case Leaf::parameter:
        return "P" + std::to_string(n.index);
      case Leaf::state:
        return std::string("y") + context_ + std::to_string(n.index);
      case Leaf::time:
        return std::string("tm") + (context_ == 'c' ? "" : std::string(1, context_));
      case Leaf::stimulus:
        return "s";
      default:
        break;
    }
    if (n.level == 0) return "k" + std::to_string(id);
    if (n.level == 1)
      return (context_ == 'c' ? std::string("t") : std::string("t") + context_) + std::to_string(id);
    return std::string(1, context_) + std::to_string(id);
  }

  std::string number(int id) const { return dag_[id].boolean ? "(" + name(id) + " ? 1.0 : 0.0)" : name(id); }
  std::string condition(int id) const { return dag_[id].boolean ? name(id) : "(" + name(id) + " != 0.0)"; }

  /// The defining expression of an operator node or exprel.
  std::string expression(int id) const {
    const Node& n = dag_[id];
    auto arg = [&](std::size_t k) { return number(n.args[k]); };
    auto cond = [&](std::size_t k) { return condition(n.args[k]); };
    auto joined = [&](const char* sep, bool logical) {
      std::string s;
      for (std::size_t k = 0; k < n.args.size(); ++k) s += (k ? sep : "") + (logical ? cond(k) : arg(k));
      return s;
    };
    auto call = [&](const char* f) { return std::string(f) + "(" + arg(0) + ")"; };
    if (n.leaf == Leaf::exprel) return "exprel(" + arg(0) + ", " + arg(1) + ")";
    switch (n.op) {
      case Op::plus:
        return joined(" + ", false);
      case Op::minus:
        return n.args.size() == 1 ? "-" + arg(0) : arg(0) + " - " + arg(1);
      case Op::times:
        return joined(" * ", false);
      case Op::divide:
        return arg(0) + " / " + arg(1);
      case Op::power:
        return "std::pow(" + arg(0) + ", " + arg(1) + ")";
      case Op::root:
        return dag_.is_number(n.args[1], 2.0) ? call("std::sqrt")
                                              : "std::pow(" + arg(0) + ", 1.0 / " + arg(1) + ")";
      case Op::exp:
        return call(kernel_ ? "kernel_exp" : "std::exp");
      case Op::ln:
        return call("std::log");
      case Op::log:
        return dag_.is_number(n.args[1], 10.0) ? call("std::log10")
                                               : "std::log(" + arg(0) + ") / std::log(" + arg(1) + ")";
      case Op::abs:
        return call("std::fabs");
      case Op::floor:
        return call("std::floor");
      case Op::ceiling:
        return call("std::ceil");
      case Op::sin:
        return call("std::sin");
      case Op::cos:
        return call("std::cos");
      case Op::tan:
        return call("std::tan");
      case Op::sinh:
        return call("std::sinh");
      case Op::cosh:
        return call("std::cosh");
      case Op::tanh:
        return call("std::tanh");
      case Op::arcsin:
        return call("std::asin");
      case Op::arccos:
        return call("std::acos");
      case Op::arctan:
        return call("std::atan");
      case Op::min:
      case Op::max: {
        std::string s = arg(0);
        for (std::size_t k = 1; k < n.args.size(); ++k)
          s = "select_" + std::string(n.op == Op::min ? "min" : "max") + "(" + s + ", " + arg(k) + ")";
        return s;
      }
      case Op::lt:
        return arg(0) + " < " + arg(1);
      case Op::leq:
        return arg(0) + " <= " + arg(1);
      case Op::gt:
        return arg(0) + " > " + arg(1);
      case Op::geq:
        return arg(0) + " >= " + arg(1);
      case Op::eq:
        return arg(0) + " == " + arg(1);
      case Op::neq:
        return arg(0) + " != " + arg(1);
      case Op::and_:
        return joined(" & ", true);
      case Op::or_:
        return joined(" | ", true);
      case Op::xor_:
        return joined(" ^ ", true);
      case Op::not_:
        return "!" + cond(0);
      case Op::piecewise: {
        const std::size_t pieces = n.has_otherwise ? n.args.size() - 1 : n.args.size();
        std::string s = n.has_otherwise ? arg(n.args.size() - 1) : "__builtin_nan(\"\")";
        for (std::size_t k = pieces; k >= 2; k -= 2)
          s = "(" + cond(k - 1) + " ? " + arg(k - 2) + " : " + s + ")";
        return s;
      }
      default:
        break;
    }
    MUSCLE_EMG_VERIFY(false, "codegen: an operator without a printer");
    return "";
  }

  /// `const double NAME = EXPR;` for every node of `level` reachable from the marked set.
  void definitions(std::ostream& os, const std::vector<char>& reachable, int level,
                   const std::string& indent) const {
    for (std::size_t id = 0; id < dag_.nodes.size(); ++id) {
      const Node& n = dag_.nodes[id];
      if (!reachable[id] || n.level != level) continue;
      if (n.leaf != Leaf::none && n.leaf != Leaf::exprel) continue;
      os << indent << "const " << (n.boolean ? "bool " : "double ") << name(static_cast<int>(id)) << " = "
         << expression(static_cast<int>(id)) << ";\n";
    }
  }

 private:
  const Dag& dag_;
  char context_;
  bool kernel_;
};

std::vector<char> reachable_from(const Dag& dag, const std::vector<int>& roots) {
  std::vector<char> r(dag.nodes.size(), 0);
  std::vector<int> stack(roots.begin(), roots.end());
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    if (r[static_cast<std::size_t>(id)]) continue;
    r[static_cast<std::size_t>(id)] = 1;
    for (int a : dag[id].args) stack.push_back(a);
  }
  return r;
}

std::string identifier(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

std::string options_text(const CodegenOptions& o) {
  std::string s = std::string(generator_version) + "\nname=" + o.name + "\nvm=" + o.vm +
                  "\nstimulus=" + o.stimulus + "\nentry_point=" + o.entry_point +
                  "\nmerge=" + (o.merge_exponentials ? "1" : "0");
  for (const auto& x : o.outputs) s += "\noutput=" + x;
  return s;
}

std::string stem_of(const std::string& path) {
  std::string base =
      path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  const auto dot = base.find_last_of('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

/// Parameters read by the nodes that are printed: `const double P3 = p[3];`.
void parameter_locals(std::ostream& os, const Dag& dag, const std::vector<char>& reachable,
                      const std::string& indent) {
  for (std::size_t id = 0; id < dag.nodes.size(); ++id)
    if (reachable[id] && dag.nodes[id].leaf == Leaf::parameter)
      os << indent << "const double P" << dag.nodes[id].index << " = p[" << dag.nodes[id].index << "];\n";
}

/// `const double yc3 = SOURCE(3);` for the states the printed nodes read.
void state_locals(std::ostream& os, const Dag& dag, const std::vector<char>& reachable,
                  const std::string& indent, const std::string& before, const std::string& after) {
  for (std::size_t id = 0; id < dag.nodes.size(); ++id)
    if (reachable[id] && dag.nodes[id].leaf == Leaf::state)
      os << indent << "const double yc" << dag.nodes[id].index << " = " << before << dag.nodes[id].index
         << after << ";\n";
}

const char* const prelude = R"(#include <cmath>
#include <cstddef>

#include "muscle_emg/cell/cell_kernel_abi.h"
#include "muscle_emg/cell/cell_kernel_math.hpp"

namespace NAMESPACE {
using namespace muscle_emg::cell_kernel_math;
}  // namespace NAMESPACE
)";

}  // namespace

std::string cellml_source_hash(const std::string& cellml_path, const CodegenOptions& options) {
  return sha256_hex(read_file(cellml_path) + "\n" + options_text(options));
}

std::string generate_cell_kernel_source(const std::string& cellml_path, const CodegenOptions& options) {
  const Analysis a = analyse(cellml_path, options);
  const Model& m = a.model;
  const std::string name = options.name.empty() ? stem_of(cellml_path) : options.name;
  const std::string ns = "muscle_emg_cell_" + identifier(name);
  const std::size_t n_states = m.states.size(), n_params = m.parameters.size(), n_out = a.outputs.size();
  const Built kernel = build(a, options.merge_exponentials);
  const Built reference = build(a, false);
  const std::string stim_factor = literal(a.stimulus_sign * a.stimulus_scale);
  const std::string time_factor = literal(a.time_scale);

  std::ostringstream os;
  os << "// Generated by " << generator_version << " from " << stem_of(cellml_path) << ".cellml (model '"
     << m.name << "'): do not edit.\n"
     << "// States " << n_states << ", parameters " << n_params << "; Vm = "
     << m.variables[static_cast<std::size_t>(m.states[static_cast<std::size_t>(a.vm)])].full_name()
     << ", stimulus " << m.variables[static_cast<std::size_t>(m.stimulus)].full_name() << " = " << stim_factor
     << " * i_stim [uA/cm^2].\n";
  std::string pre = prelude;
  for (auto at = pre.find("NAMESPACE"); at != std::string::npos; at = pre.find("NAMESPACE"))
    pre.replace(at, 9, ns);
  os << pre << "\n";
  os << "namespace " << ns << " {\n"
     << "void heun_step(const double* p, double t, double dt, std::size_t count, double* const* states,\n"
     << "               const double* i_stim);\n"
     << "void rhs(const double* p, double t, const double* y, double i_stim, double* dydt);\n"
     << "void outputs(const double* p, double t, std::size_t count, const double* const* states, double* "
        "const* "
        "out);\n"
     << "}  // namespace " << ns << "\n\n";

  // ---- the kernel part
  {
    const Dag& dag = kernel.dag;
    std::vector<int> roots = kernel.rates;
    const auto reach = reachable_from(dag, roots);
    std::vector<int> hoisted;  // level 0 and 1 nodes read inside the loop
    for (std::size_t id = 0; id < dag.nodes.size(); ++id) {
      if (!reach[id] || dag.nodes[id].level != 2) continue;
      for (int arg : dag.nodes[id].args)
        if (dag[arg].level < 2 && dag[arg].leaf != Leaf::number) hoisted.push_back(arg);
    }
    for (int r : roots)
      if (dag[r].level < 2 && dag[r].leaf != Leaf::number) hoisted.push_back(r);
    std::sort(hoisted.begin(), hoisted.end());
    hoisted.erase(std::unique(hoisted.begin(), hoisted.end()), hoisted.end());
    Printer pa(dag, 'a', true), pb(dag, 'b', true);
    os << "#if !defined(MUSCLE_EMG_CELL_PART_REFERENCE)\n"
       << "namespace " << ns << " {\nnamespace {\n\n"
       << "// What the loop reads that does not depend on the cell: computed once per call.\n"
       << "struct Hoisted {\n";
    for (int h : hoisted) {
      if (dag[h].level == 0)
        os << "  double " << pa.name(h) << ";\n";
      else
        os << "  double " << pa.name(h) << ", " << pb.name(h) << ";\n";
    }
    os << "  char unused;\n};\n\n"
       << "template <bool with_stimulus>\n"
       << "void heun_loop(const Hoisted& h, double dt, std::size_t count, double* const* states,\n"
       << "               const double* __restrict i_stim) {\n";
    for (std::size_t k = 0; k < n_states; ++k)
      os << "  double* __restrict x" << k << " = states[" << k << "];\n";
    for (int h : hoisted) {
      os << "  const double " << pa.name(h) << " = h." << pa.name(h) << ";\n";
      if (dag[h].level == 1) os << "  const double " << pb.name(h) << " = h." << pb.name(h) << ";\n";
    }
    os << "  const double half_dt = 0.5 * dt;\n"
       << "#pragma omp simd\n"
       << "  for (std::size_t i = 0; i < count; ++i) {\n"
       << "    const double s = with_stimulus ? " << stim_factor << " * i_stim[i] : 0.0;\n";
    for (std::size_t k = 0; k < n_states; ++k) os << "    const double ya" << k << " = x" << k << "[i];\n";
    pa.definitions(os, reach, 2, "    ");
    for (std::size_t k = 0; k < n_states; ++k)
      os << "    const double ra" << k << " = " << pa.number(roots[k]) << ";\n";
    std::vector<char> read(n_states, 0);  // states the rates read
    for (std::size_t id = 0; id < dag.nodes.size(); ++id)
      if (reach[id] && dag.nodes[id].leaf == Leaf::state)
        read[static_cast<std::size_t>(dag.nodes[id].index)] = 1;
    for (std::size_t k = 0; k < n_states; ++k)
      if (read[k]) os << "    const double yb" << k << " = ya" << k << " + dt * ra" << k << ";\n";
    pb.definitions(os, reach, 2, "    ");
    for (std::size_t k = 0; k < n_states; ++k)
      os << "    x" << k << "[i] = ya" << k << " + half_dt * (ra" << k << " + " << pb.number(roots[k])
         << ");\n";
    os << "  }\n}\n\n}  // namespace\n\n"
       << "void heun_step(const double* p, double t, double dt, std::size_t count, double* const* states,\n"
       << "               const double* i_stim) {\n"
       << "  Hoisted h{};\n";
    parameter_locals(os, dag, reach, "  ");
    pa.definitions(os, reach, 0, "  ");
    os << "  {\n    const double tma = t * " << time_factor << ";\n    (void)tma;\n";
    pa.definitions(os, reach, 1, "    ");
    for (int hh : hoisted)
      if (dag[hh].level == 1) os << "    h." << pa.name(hh) << " = " << pa.name(hh) << ";\n";
    os << "  }\n  {\n    const double tmb = (t + dt) * " << time_factor << ";\n    (void)tmb;\n";
    pb.definitions(os, reach, 1, "    ");
    for (int hh : hoisted)
      if (dag[hh].level == 1) os << "    h." << pb.name(hh) << " = " << pb.name(hh) << ";\n";
    os << "  }\n";
    for (int hh : hoisted)
      if (dag[hh].level == 0) os << "  h." << pa.name(hh) << " = " << pa.name(hh) << ";\n";
    os << "  if (i_stim != nullptr) {\n    heun_loop<true>(h, dt, count, states, i_stim);\n  } else {\n"
       << "    heun_loop<false>(h, dt, count, states, nullptr);\n  }\n}\n\n";

    // outputs: one evaluation per cell, no stimulus.
    const auto out_reach = reachable_from(dag, kernel.outputs);
    Printer pc(dag, 'c', true);
    os << "void outputs(const double* p, double t, std::size_t count, const double* const* states, double* "
          "const* "
          "out) {\n";
    if (n_out == 0) {
      os << "  (void)p, (void)t, (void)count, (void)states, (void)out;\n";
    } else {
      parameter_locals(os, dag, out_reach, "  ");
      pc.definitions(os, out_reach, 0, "  ");
      os << "  const double tm = t * " << time_factor << ";\n  (void)tm;\n";
      pc.definitions(os, out_reach, 1, "  ");
      os << "  const double s = 0.0;\n  (void)s;\n#pragma omp simd\n  for (std::size_t i = 0; i < count; "
            "++i) {\n";
      state_locals(os, dag, out_reach, "    ", "states[", "][i]");
      pc.definitions(os, out_reach, 2, "    ");
      for (std::size_t o = 0; o < n_out; ++o)
        os << "    out[" << o << "][i] = " << pc.number(kernel.outputs[o]) << ";\n";
      os << "  }\n";
    }
    os << "}\n\n}  // namespace " << ns << "\n#endif  // kernel part\n\n";
  }

  // ---- the reference part
  {
    const Dag& dag = reference.dag;
    const auto reach = reachable_from(dag, reference.rates);
    Printer pc(dag, 'c');
    os << "#if !defined(MUSCLE_EMG_CELL_PART_KERNEL)\n"
       << "#if defined(__GNUC__) && !defined(__clang__) && defined(__FAST_MATH__)\n"
       << "#pragma GCC push_options\n#pragma GCC optimize(\"no-fast-math\")\n#endif\n"
       << "namespace " << ns << " {\n\n"
       << "// One cell's right-hand side: reference accuracy, one exp per distinct argument, no fast-math.\n"
       << "void rhs(const double* p, double t, const double* y, double i_stim, double* dydt) {\n";
    parameter_locals(os, dag, reach, "  ");
    pc.definitions(os, reach, 0, "  ");
    os << "  const double tm = t * " << time_factor << ";\n  (void)tm;\n";
    pc.definitions(os, reach, 1, "  ");
    os << "  const double s = " << stim_factor << " * i_stim;\n  (void)s;\n";
    state_locals(os, dag, reach, "  ", "y[", "]");
    pc.definitions(os, reach, 2, "  ");
    for (std::size_t k = 0; k < n_states; ++k)
      os << "  dydt[" << k << "] = " << pc.number(reference.rates[k]) << ";\n";
    os << "}\n\n";

    auto strings = [&os](const char* array, const std::vector<std::string>& items) {
      os << "const char* const " << array << "[] = {";
      for (std::size_t k = 0; k < items.size(); ++k) os << (k ? ",\n    " : "\n    ") << quoted(items[k]);
      if (items.empty()) os << "nullptr";
      os << "};\n";
    };
    auto doubles = [&os](const char* array, const std::vector<double>& items) {
      os << "const double " << array << "[] = {";
      for (std::size_t k = 0; k < items.size(); ++k) os << (k ? ", " : "") << literal(items[k]);
      if (items.empty()) os << "0.0";
      os << "};\n";
    };
    std::vector<std::string> state_names, state_units, parameter_names, parameter_units, output_names;
    std::vector<double> initial, defaults;
    for (std::size_t k = 0; k < n_states; ++k) {
      const auto& v = m.variables[static_cast<std::size_t>(m.states[k])];
      state_names.push_back(v.full_name());
      state_units.push_back(a.state_scale[k] == 1.0 ? v.units : std::string("millivolt"));
      initial.push_back(v.initial_value * a.state_scale[k]);
    }
    for (int p : m.parameters) {
      const auto& v = m.variables[static_cast<std::size_t>(p)];
      parameter_names.push_back(v.full_name());
      parameter_units.push_back(v.units);
      defaults.push_back(v.initial_value);
    }
    for (int v : a.outputs) output_names.push_back(m.variables[static_cast<std::size_t>(v)].full_name());
    strings("state_names", state_names);
    strings("state_units", state_units);
    doubles("initial_states", initial);
    strings("parameter_names", parameter_names);
    strings("parameter_units", parameter_units);
    doubles("default_parameters", defaults);
    strings("output_names", output_names);
    os << "\nconst CellKernelTable table = {\n"
       << "    MUSCLE_EMG_CELL_KERNEL_ABI,\n"
       << "    " << quoted(name) << ",\n"
       << "    " << quoted(cellml_source_hash(cellml_path, options)) << ",\n"
       << "    " << n_states << ", state_names, state_units, initial_states,\n"
       << "    " << n_params << ", parameter_names, parameter_units, default_parameters,\n"
       << "    " << a.vm << ", " << a.capacitance << ", " << a.temperature << ",\n"
       << "    " << quoted(m.variables[static_cast<std::size_t>(m.stimulus)].full_name()) << ",\n"
       << "    heun_step, rhs,\n"
       << "    " << n_out << ", output_names, " << (n_out > 0 ? "outputs" : "nullptr") << "};\n\n"
       << "}  // namespace " << ns << "\n\n"
       << "extern \"C\" const CellKernelTable* " << options.entry_point << "(void) { return &" << ns
       << "::table; }\n"
       << "#if defined(__GNUC__) && !defined(__clang__) && defined(__FAST_MATH__)\n#pragma GCC "
          "pop_options\n#endif\n"
       << "#endif  // reference part\n";
  }
  return os.str();
}

}  // namespace muscle_emg
