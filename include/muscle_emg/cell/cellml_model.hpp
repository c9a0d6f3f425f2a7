#pragma once
/// @file
/// A CellML 1.0/1.1 model as read by the code generator: the variables resolved through the
/// connections to their sources, classified (time, states, parameters, algebraic variables), the
/// equations as expression trees with the units conversions of the connections applied, and the
/// algebraic equations sorted so that each is computed after what it reads. The supported subset
/// is listed in docs/cell.md; anything else is an InputError `FILE:LINE: element: what
/// (supported: ...)` thrown by read_cellml_model() before it returns.
///
/// Not collective; a model is immutable after reading (thread-safe).

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace muscle_emg::cellml {

/// The physical dimension of a units definition: exponents of the SI base units (and of any
/// user-defined base units) and its size in them: 1 [units] = factor [SI] (millivolt: 1e-3).
struct UnitsValue {
  double factor = 1.0;
  std::map<std::string, double> exponents;  // base unit name -> exponent, zero entries removed
  bool same_dimension(const UnitsValue& other) const { return exponents == other.exponents; }
};

/// Operators of the expression trees (MathML content markup).
enum class Op {
  number,    // value
  variable,  // variable (index of a source variable, see Model::variables)
  time,      // the model's time in its own time units
  stimulus,  // the replaced stimulus variable, in its own units
  plus,      // n-ary; one argument: identity
  minus,     // one argument: negation; two: difference
  times,     // n-ary
  divide,    //
  power,     // base, exponent
  root,      // radicand, degree (2 unless given)
  exp,       //
  ln,        //
  log,       // argument, base (10 unless given)
  abs,       //
  floor,     //
  ceiling,   //
  sin,
  cos,
  tan,
  sinh,
  cosh,
  tanh,
  arcsin,
  arccos,
  arctan,
  min,
  max,  // n-ary
  lt,
  leq,
  gt,
  geq,
  eq,
  neq,  // relations, two arguments: 1 (true) or 0
  and_,
  or_,
  xor_,
  not_,       // logic on relations
  piecewise,  // args: value_1, condition_1, ..., value_n, condition_n[, otherwise]
};

struct Expression;
using ExpressionPtr = std::shared_ptr<const Expression>;

struct Expression {
  Op op = Op::number;
  double value = 0.0;          // number
  int variable = -1;           // variable: source variable index
  bool has_otherwise = false;  // piecewise
  std::vector<ExpressionPtr> args;
  int line = 0;  // where it was read
};

/// unused: neither computed nor given nor read by any equation (ignored).
enum class Kind { time, state, parameter, algebraic, stimulus, unused };

/// A variable after the connections are resolved: only source variables (the ones that are not
/// a connection's "in" end) are kinds; every other variable refers to its source.
struct Variable {
  std::string component, name, units;
  UnitsValue units_value;
  int line = 0;
  int source = -1;  // the source variable's index (itself for a source)
  Kind kind = Kind::algebraic;
  bool has_initial_value = false;
  double initial_value = 0.0;
  std::string full_name() const { return component + "/" + name; }
};

/// An algebraic equation `variable = expression` or a rate `d state / d time = expression` (in
/// the state's units per the model's time units).
struct Equation {
  int variable = -1;
  ExpressionPtr expression;
  int line = 0;
};

struct Model {
  std::string file;  // the path as given
  std::string name;  // the model element's name attribute
  std::vector<Variable> variables;
  int time = -1;                    // source variable of the bound variable of every diff
  std::vector<int> states;          // in the file's order of their rate equations
  std::vector<Equation> rates;      // rates[k] is d states[k] / d time
  std::vector<int> parameters;      // constants: an initial value and no equation, file order
  std::vector<Equation> algebraic;  // sorted: each after the variables it reads
  int stimulus = -1;                // the replaced stimulus variable, -1 when none was named

  /// The index of the source variable named "component/variable" (any variable of the
  /// connected set may be named), or -1.
  int find(const std::string& full_name) const;
};

struct ReadOptions {
  /// "component/variable" of the stimulus variable to replace by an input (Op::stimulus); empty:
  /// none. Its equation (if any) is dropped, and it is neither a parameter nor algebraic.
  std::string stimulus;
};

/// Reads and analyses the file; throws InputError on anything unsupported (see the file comment).
Model read_cellml_model(const std::string& path, const ReadOptions& options = {});

/// The units value of a units name as the model defines it (model-level definitions and the
/// CellML standard units); for tests and the generator's conversions.
UnitsValue standard_units(const std::string& name);

/// Evaluates an expression (the generator's reference and its sign and role checks): `values`
/// holds every variable's value by source index, `time` the model time, `stimulus` the replaced
/// stimulus variable's value.
double evaluate(const Expression& e, const std::vector<double>& values, double time, double stimulus);

}  // namespace muscle_emg::cellml
