// The expression language of a model file (symbolic/model.hpp), ppfxt's own: a recursive-descent
// parser that builds the GiNaC expression itself (GiNaC's parser is never handed the text).
//   expr    := term (('+' | '-') term)*
//   term    := unary (('*' | '/') unary)*
//   unary   := ('-' | '+') unary | power              -x^2 is -(x^2)
//   power   := primary ('^' ('-' | '+')* primary)?      a^b^c is refused (write a^(b^c))
//   primary := integer | name | function '(' expr ')' | '(' expr ')'
//   integer := [0-9]+ (at most kMaxLiteralDigits digits; a decimal point is refused: write 1/20,
//              not 0.05, the expressions are exact)
//   name    := [A-Za-z_][A-Za-z0-9_]* (a declared name of the scope: t, s_l, s_u, e1 or a
//              parameter, where the key allows it)
//   function among exp, expm1, log, sqrt, tanh, cosh, sinh (expm1 read as expm1_fn,
//              derivation.hpp; sqrt(x) as x^(1/2)); in a scope with claim_functions (claim
//              files, numeric/claim_files/claim_file.hpp) also abs, sin, cos, tan, atan, sech,
//              csch, coth (sech(x) read as 1/cosh(x), csch(x) as 1/sinh(x), coth(x) as
//              cosh(x)/sinh(x)) and the two-argument min(a, b), max(a, b) (claim_min_fn,
//              claim_max_fn below): then ',' separates the two arguments
// Blanks are spaces; any other character (a tab, '#', ';', a quote, '{', ',', a control
// character, a byte >= 0x80) is refused, named, escaped when it is not printable.
// Every limit below is a named constant; an input past one is refused (GrammarError), never
// computed for long. The expression is re-printed from its tree (canonical text: one space
// around + - * /, the user's parentheses kept), so text from the file never reaches generated
// code: only names of the grammar, digits and operators do.
// Throws GrammarError (column 1-based in the expression text) on every input outside the grammar
// or past a limit.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ppfxt::symbolic {

/// Longest expression text [characters]: the six shipped models' longest is 130; 4096 leaves
/// room for any funnel a reader can check by eye and bounds the parse (and every limit below).
inline constexpr std::size_t kMaxExpressionLength = 4096;
/// Deepest nesting of parentheses, signs, powers and calls: the parser and GiNaC's own
/// recursive algorithms (diff, expand, subs, print) recurse once per level, so a depth bound
/// keeps every one of them far from the stack's end (10^4 parentheses crashed GiNaC's parser).
inline constexpr int kMaxNesting = 64;
/// Most nodes (numbers, names, operators, calls) of one expression's tree: 1024 is about 25
/// times the largest shipped model (coth_ubf29.toml's funnel, 41 nodes).
inline constexpr std::size_t kMaxExpressionNodes = 1024;
/// Most digits of an integer in an expression, as kMaxRatioDigits of [values] (model.cpp): a
/// longer constant is written as a power (10^400).
inline constexpr std::size_t kMaxLiteralDigits = 40;
/// Longest name [characters]: C99 guarantees 63 significant initial characters of an
/// identifier, and the longest generated one is ppfxt_eta_model_<name>_bounds_slow (28 + name).
inline constexpr std::size_t kMaxNameLength = 32;
/// Most bits of an exact constant a power may compute (numerator or denominator): 2^16384 is
/// past the long double range (~2^16384), so no kernel can use a larger one, and a power of that
/// size takes microseconds (2^(10^10) would take hours and gigabytes).
inline constexpr long kMaxConstantBits = 16384;
/// Largest root degree q of a constant power c^(p/q): GiNaC looks for an exact root, whose cost
/// grows with q; 64 covers every odd-ratio exponent a barrier uses (m = 1/7).
inline constexpr long kMaxRootDegree = 64;
/// Largest |numerator| and denominator of a constant exponent on a non-constant base: the code
/// printer takes integer exponents as C long and a derivative multiplies by the exponent.
inline constexpr long kMaxExponent = 4096;
/// Most terms of any expansion GiNaC may be asked for (expand() of eta1, eta2 and a power's
/// basis; normal() of a sum): an upper bound computed on the tree (expansion_terms). A product
/// of 13 binomials is 8192 terms; (s_l + s_u)^200 would be 2^200.
inline constexpr double kMaxExpandedTerms = 1e4;

/// An expression outside the grammar or past a limit; `column` is 1-based in the expression.
struct GrammarError : std::invalid_argument {
  GrammarError(long col, const std::string& what) : std::invalid_argument(what), column(col) {}
  long column;
};

/// The names an expression may read, and the names that exist but not in this expression
/// ("the symbol 't' (not allowed here)" rather than an unknown name).
struct GrammarScope {
  std::map<std::string, GiNaC::ex> allowed;
  std::set<std::string> elsewhere;
  /// The claim files' functions too (kClaimFunctionList); model files keep the list above, which
  /// their code generator prints.
  bool claim_functions = false;
  /// What an unknown name is not, for its message.
  std::string known_names = "t, s_l, s_u, e1 or a listed parameter";
};

/// min(a, b) and max(a, b) of a claim file as GiNaC functions (no evaluation but of two exact
/// numbers; derivatives are not taken of them).
DECLARE_FUNCTION_2P(claim_min_fn)
DECLARE_FUNCTION_2P(claim_max_fn)

/// A parsed expression: its value and its canonical text (re-printed from the tree).
struct ParsedExpression {
  GiNaC::ex value;
  std::string text;
};

/// Parses `text` in `scope`. Throws GrammarError.
ParsedExpression parse_expression(std::string_view text, const GrammarScope& scope);

/// The functions of the grammar, in the order of the list above ("exp, expm1, ...").
const std::set<std::string>& grammar_functions();
constexpr const char* kGrammarFunctionList = "exp, expm1, log, sqrt, tanh, cosh, sinh";
/// The functions a scope with claim_functions adds.
const std::set<std::string>& claim_grammar_functions();
constexpr const char* kClaimFunctionList =
    "exp, expm1, log, sqrt, tanh, cosh, sinh, abs, sin, cos, tan, atan, sech, csch, coth, min, max";

/// Whether `s` matches [A-Za-z_][A-Za-z0-9_]* and is at most kMaxNameLength long.
bool is_grammar_name(std::string_view s);

/// `c` as text for a message: 'x' when printable ASCII, else an escape (\t, \n, \x1b, \xc3).
std::string describe_char(unsigned char c);

/// `s` with every byte outside printable ASCII escaped (\xNN), the quote and backslash too,
/// and cut to `max` characters (then "..."): user text fit for a message on a terminal.
std::string printable(std::string_view s, std::size_t max = 80);

/// printable(s, max) in single quotes (not std::quoted): 'x + y'.
std::string quote_text(std::string_view s, std::size_t max = 80);

/// An upper bound on the number of terms of GiNaC's expand() of `e` and of every expansion it
/// asks for on the way (a power's basis, a function's argument), saturating at 1e300.
double expansion_terms(const GiNaC::ex& e);

/// The number of nodes of `e` as a tree (what a recursive walk visits), counted up to `stop`
/// (the count stops there: a result >= stop means "at least stop").
std::size_t tree_nodes(const GiNaC::ex& e, std::size_t stop);

}  // namespace ppfxt::symbolic
