// A user's funnel and barrier read from a model file (TOML), the input of `ppfxt codegen
// --model` and `ppfxt model check`. Schema (every key required unless marked; any other key is
// an error naming its file and line):
//   name          = "myexp"     C identifier; the generated kernel is ppfxt_eta_model_<name>
//   parameters    = ["e0", ...] the parameter names (C identifiers), the order of params[]
//   settling_time = "Ts"        the parameter that is Ts (> 0: K = K_settled for t >= Ts)
//   initial_error = "e0"        the parameter that is e1(0)
//   lower, upper                K_l(t), K_u(t) on 0 <= t < Ts (must depend on t)
//   lower_settled, upper_settled  K_l, K_u for t >= Ts (must not depend on t)
//   barrier                     z1(s_l, s_u), s_l = e1 - K_l > 0, s_u = K_u - e1 > 0 (it may
//                               also read e1 itself, as (30) does)
//   [values]                    one entry per parameter: a number, an exact ratio string
//                               ("1/7"), or a range [lo, hi] (numbers or ratio strings, lo <= hi)
// Expressions are read in ppfxt's own grammar (symbolic/model_grammar.hpp: + - * / ^,
// parentheses, integers, exp, expm1, log, sqrt, tanh, cosh, sinh; expm1(x) = exp(x) - 1 without
// cancellation, read as symbolic::expm1_fn) with the symbols t, s_l, s_u, e1 and the
// parameters; decimal constants are refused (write 1/20, not 0.05: the expressions are exact),
// so are comments, quotes and any other character. The funnel expressions may use t and the
// parameters, the barrier s_l, s_u, e1 and the parameters. Names (the model's and the
// parameters') are [A-Za-z_][A-Za-z0-9_]*, and none is a C/C++ keyword, a name of <math.h> or of
// the generated code (ppfxt*, the kernel's locals and temporaries v<digits>).
// Bounded work: the file (kMaxModelFileBytes), the parameters (kMaxParameters), each expression
// (model_grammar.hpp: length, nesting, nodes, constants, exponents, expansion) and the
// derivatives the axioms and the kernel take (kMaxDerivedNodes, up to kModelDerivativeOrder).
// Constants: a constant outside the normal double range that multiplies an exp(.) is folded
// into it (c exp(X) = exp(X + k log(10) + log(m)), |c| = m 10^k), so that the kernel computes
// it; any other one, and one in a first derivative, is an error naming the key.
// Throws ModelError ("FILE:LINE[:COLUMN]: key: what") on every malformed input; user text in a
// message is escaped (model_grammar.hpp printable).
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ppfxt::symbolic {

/// GiNaC's name of the function a model file's expm1(x) reads as (derivation.hpp: expm1_fn).
inline constexpr const char* kModelExpm1 = "expm1_fn";

/// The highest t-derivative of the funnel the axioms take (numeric/claims/model_axioms.hpp
/// kMaxSettleOrder; tests/symbolic/model_grammar_test.cpp checks they agree): parse_model
/// bounds each one.
inline constexpr int kModelDerivativeOrder = 3;

/// A malformed model file; what() starts with "FILE:LINE:" (and the column for expressions).
struct ModelError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// The value of one parameter in [values]: exact rationals lo = hi, or a range lo < hi.
struct ModelValue {
  GiNaC::numeric lo, hi;
  bool is_range() const { return lo != hi; }
};

struct Model {
  std::string name;    ///< C identifier
  std::string source;  ///< the file name used in messages
  std::vector<std::string> parameters;
  std::vector<GiNaC::realsymbol> param_syms;  ///< one per parameter, same order
  std::vector<ModelValue> values;             ///< one per parameter, same order
  std::size_t settling = 0;                   ///< index of Ts in parameters
  std::size_t initial = 0;                    ///< index of e1(0) in parameters
  GiNaC::realsymbol t{"t"}, s_l{"s_l"}, s_u{"s_u"}, e1{"e1"};
  GiNaC::ex lower, upper, lower_settled, upper_settled, barrier;
  /// The expressions re-printed from their parsed trees (model_grammar.hpp ParsedExpression:
  /// the generated header's comment; never the file's text, and stable run to run, unlike
  /// GiNaC's printing order).
  std::string lower_text, upper_text, lower_settled_text, upper_settled_text, barrier_text;
  /// The symbol of Ts and of e1(0).
  const GiNaC::realsymbol& Ts() const { return param_syms[settling]; }
  const GiNaC::realsymbol& e0() const { return param_syms[initial]; }
  /// Every parameter symbol mapped to the midpoint (lo + hi)/2 of its value.
  GiNaC::exmap midpoint_values() const;
};

/// Reads a model from TOML text; `source` names it in messages. Throws ModelError.
Model parse_model(const std::string& text, const std::string& source);

/// Reads the model file at `path`. Throws ModelError (also when it cannot be read).
Model read_model_file(const std::string& path);

}  // namespace ppfxt::symbolic
