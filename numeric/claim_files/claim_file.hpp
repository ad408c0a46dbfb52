// A claim file (TOML), the input of `ppfxt check`: a paper's own inequalities, identities and
// constants, checked with the machinery of the built-in claims (numeric/claim_files/
// claim_check.hpp). Schema (any other key is an error naming its file and line):
//   [variables]                name = { domain = "(0, inf)" [, kind = "real"|"integer"|"rational"]
//   }
//                              domain: '(' or '[', lo, ',', hi, ')' or ']'; lo and hi exact
//                              (integers, ratios "3/7", decimals "0.25"), or -inf / inf (always
//                              open). lo < hi, or lo = hi with both ends closed (one point).
//   [parameters]               name = "1/10" (an exact value: integer, ratio or decimal)
//   [[claim]]                  id (letters, digits, '_', '.', '-'), source, optional statement,
//                              and exactly one of
//       inequality = "a <= b"  a chain of two or more terms joined by <=, <, >=, > ("0 <= a < b")
//       identity   = "a == b"
//       sup = "f", constant = "0.2785"   the claim sup f = constant (f <= constant, tight at the
//       inf = "f", constant = "..."      printed digits); inf: f >= constant
// Expressions are the model files' grammar (symbolic/model_grammar.hpp) with the claim
// functions (abs, sin, cos, tan, atan, sech, csch, coth, min, max) and the names of the file;
// a parameter is replaced by its exact value. Names are [A-Za-z_][A-Za-z0-9_]*, at most
// kMaxNameLength long, and distinct. Bounded work: the file (kMaxClaimFileBytes), the variables
// (kMaxClaimVariables), the claims (kMaxClaims), each expression (model_grammar.hpp) and the
// TOML nesting (kMaxTomlDepth).
// Throws ClaimFileError ("FILE:LINE[:COLUMN]: key: what") on every malformed input; user text in
// a message is escaped (model_grammar.hpp printable).
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "numeric/proof/expr_ball.hpp"

namespace ppfxt::claim_files {

/// The longest claim file [bytes]: 256 claims of kMaxExpressionLength expressions stay under it.
inline constexpr std::size_t kMaxClaimFileBytes = 1 << 20;
/// The most variables of a file: each is a dimension of the sampled and bisected boxes.
inline constexpr std::size_t kMaxClaimVariables = 16;
/// The most parameters of a file.
inline constexpr std::size_t kMaxClaimParameters = 64;
/// The most claims of a file: each runs a sample campaign and a certificate.
inline constexpr std::size_t kMaxClaims = 256;
/// The most terms of an inequality chain.
inline constexpr std::size_t kMaxChainTerms = 8;
/// The deepest TOML nesting of tables and arrays the format has is 3 ([[claim]] in the root, a
/// variable's inline table); a deeper file is refused before it is read further.
inline constexpr int kMaxTomlDepth = 4;
/// Longest claim id, source or statement [characters].
inline constexpr std::size_t kMaxLabelLength = 200;

/// A malformed claim file; what() starts with "FILE:LINE:".
struct ClaimFileError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum class VarKind { real, integer, rational };

/// One end of a variable's domain: an exact value or an infinite end (always open).
struct DomainEnd {
  GiNaC::numeric value;
  bool infinite = false;
  bool open = false;
};

struct Variable {
  std::string name;
  VarKind kind = VarKind::real;
  DomainEnd lo, hi;
  long line = 0;
  bool bounded() const { return !lo.infinite && !hi.infinite; }
};

/// `v`'s domain as printed: "(0, inf)", "[1/2, 3]".
std::string domain_text(const Variable& v);

struct Parameter {
  std::string name;
  GiNaC::numeric value;
};

/// `lhs <= rhs` (le) or `lhs < rhs` (lt); >= and > are read with their sides swapped.
enum class Relation { le, lt };

/// An expression of the file: its exact GiNaC value (parameters substituted), its canonical
/// text, and its Arb tree over the variables (index = position in ClaimFile::variables).
struct Expression {
  GiNaC::ex value;
  std::string text;
  proof::ExprTree tree;
};

enum class ClaimKind { inequality, identity, sup, inf };

struct Claim {
  std::string id, source, statement;
  long line = 0;
  ClaimKind kind = ClaimKind::inequality;
  /// inequality: the chain's terms, terms[i] relations[i] terms[i+1]; identity: lhs, rhs;
  /// sup / inf: the expression.
  std::vector<Expression> terms;
  std::vector<Relation> relations;
  /// sup / inf: the printed constant, exactly, and one unit of its last printed digit (0 for a
  /// ratio or an integer: exact as printed).
  GiNaC::numeric constant, constant_unit;
  std::string constant_text;
};

struct ClaimFile {
  std::string source;  ///< the file name used in messages
  std::vector<Variable> variables;
  std::vector<Parameter> parameters;
  std::vector<Claim> claims;
  std::vector<GiNaC::realsymbol> symbols;  ///< one per variable, same order
};

/// Parses the text of a claim file; `source` names it in messages. Throws ClaimFileError.
ClaimFile parse_claim_file(const std::string& text, const std::string& source);

/// Reads and parses the file at `path` (at most kMaxClaimFileBytes + 1 bytes are read). Throws
/// ClaimFileError, also when the file cannot be read.
ClaimFile read_claim_file(const std::string& path);

}  // namespace ppfxt::claim_files
