// C/C++ printer of GiNaC expressions with common-subexpression elimination, used by the code
// generator (ppfxt-codegen) for the kernels of (31).
//
// Expressions are hash-consed into one DAG per generated function (z1, eta1, eta2 share their
// subexpressions; so do K and dK/dt). Each node has a canonical structural key (its kind and the
// keys of its children, commutative children sorted by key), so the output depends only on the
// expressions, never on GiNaC's run-dependent term order: regenerating gives identical bytes.
// Printing rules: integer powers as multiplication chains (k <= kMaxChain), negative powers as
// one division, x^(1/2) as sqrt, x^(k + r) with symbolic r as pow(x, r) times x^k (so pow(s, -m)
// is shared by z1, eta1, eta2), (x^r)^k with symbolic r as pow(x, r k) (no division by pow),
// constants with 17 significant digits. A divisor used by two or more divisions is inverted once
// (r = 1.0 / d, then x * r); a single division stays x / d. A constant factor multiplies the
// product of the other factors as one node, and (c x) / d is c (x / d), so 2 a t / tau reuses
// a t / tau; outer factors (set_outer_factors) do the same for eta2 = dK * (eta1 term).
// Preconditions: real rational constants; functions among exp, log, cosh, sinh, tanh, expm1;
// throws std::invalid_argument otherwise (naming the offending expression).
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ppfxt::symbolic {

/// Largest integer power printed as a multiplication chain (beyond: pow(x, k)).
inline constexpr int kMaxChain = 8;

/// Formats a double with 17 significant digits as a C floating literal ("2.0", "-0.5",
/// "1.0000000000000001e-20").
std::string c_double_literal(double x);

class CsePrinter {
 public:
  /// `symbol_text` maps each GiNaC symbol name to its C expression ("pf->Ts", "e1");
  /// `math_prefix` is prepended to math functions ("std::" for C++, "" for C), `math_suffix`
  /// appended ("l" for the C long double functions expl, powl); `real_type` is the type of the
  /// temporaries ("double", "long double").
  CsePrinter(std::map<std::string, std::string> symbol_text, std::string math_prefix,
             std::string real_type = "double", std::string math_suffix = "");

  /// Symbols (GiNaC names) that multiply the rest of any product they appear in, e.g. dK_l in
  /// eta2 = -dK_l dz1/ds_l: dK_l * (c1 m s_l^-m / s_l) reuses the eta1 term. Call before
  /// add_output.
  void set_outer_factors(const std::vector<std::string>& names);

  /// Prints calls of the function `name` ("expm1") as `text(...)`, without the math prefix and
  /// suffix (a helper of the generated header in place of the library's function).
  void set_function_text(const std::string& name, std::string text);

  /// Adds an output `lhs = e;` (outputs are printed in the order added).
  void add_output(std::string lhs, const GiNaC::ex& e);

  /// The body: one `const <real_type> vN = ...;` per shared inner node, then the outputs.
  std::string str(const std::string& indent) const;

  /// Number of inner (non-leaf) nodes of the DAG.
  std::size_t inner_nodes() const;

 private:
  enum class Kind { sym, constant, add, mul, div, neg, pow_int, pow_real, sqrt, func };
  struct Node {
    Kind kind;
    std::string key;   // canonical structural key
    std::string text;  // leaf text (sym, constant) or function name (func)
    long k = 0;        // exponent (pow_int)
    std::vector<int> kids;
  };
  int intern(Node n);
  int lower(const GiNaC::ex& e);
  int lower_power(const GiNaC::ex& base, const GiNaC::ex& expo);
  int make(Kind kind, std::vector<int> kids, std::string text = {}, long k = 0,
           bool commutative = false);
  int constant(double v);
  bool is_outer(int id) const;
  int negate(int id);
  std::string leaf_or_temp(int id, const std::vector<int>& temp) const;
  std::string node_expr(int id, const std::vector<int>& temp) const;

  std::map<std::string, std::string> symbol_text_;
  std::string math_prefix_;
  std::string real_type_;
  std::string math_suffix_;
  std::vector<std::string> outer_texts_;              // symbol texts of the outer factors
  std::map<std::string, std::string> function_text_;  // set_function_text
  std::vector<Node> nodes_;
  std::map<std::string, int> by_key_;
  std::vector<std::pair<std::string, int>> outputs_;
};

}  // namespace ppfxt::symbolic
