#include "symbolic/model_grammar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>
#include <utility>

#include "symbolic/derivation.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

static GiNaC::ex claim_min_eval(const GiNaC::ex& a, const GiNaC::ex& b) {
  if (GiNaC::is_a<numeric>(a) && GiNaC::is_a<numeric>(b)) {
    return GiNaC::ex_to<numeric>(a) < GiNaC::ex_to<numeric>(b) ? a : b;
  }
  return claim_min_fn(a, b).hold();
}
static GiNaC::ex claim_max_eval(const GiNaC::ex& a, const GiNaC::ex& b) {
  if (GiNaC::is_a<numeric>(a) && GiNaC::is_a<numeric>(b)) {
    return GiNaC::ex_to<numeric>(a) < GiNaC::ex_to<numeric>(b) ? b : a;
  }
  return claim_max_fn(a, b).hold();
}
REGISTER_FUNCTION(claim_min_fn, eval_func(claim_min_eval).set_name("claim_min_fn", "min"))
REGISTER_FUNCTION(claim_max_fn, eval_func(claim_max_eval).set_name("claim_max_fn", "max"))

namespace {

/// The saturation value of expansion_terms (any count past kMaxExpandedTerms is refused).
constexpr double kSaturatedTerms = 1e300;

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_name_start(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || is_digit(c); }

/// The bits of an exact rational: the longer of its numerator and denominator.
long bits_of(const numeric& q) {
  return std::max(static_cast<long>(q.numer().int_length()),
                  static_cast<long>(q.denom().int_length()));
}

/// The most bits of any constant in e.
long max_constant_bits(const ex& e) {
  if (GiNaC::is_a<numeric>(e)) return bits_of(GiNaC::ex_to<numeric>(e));
  long b = 0;
  for (std::size_t i = 0; i < e.nops(); ++i) b = std::max(b, max_constant_bits(e.op(i)));
  return b;
}

std::string numeric_text(const numeric& q) {
  std::ostringstream os;
  os << q;
  return os.str();
}

class Parser {
 public:
  Parser(std::string_view text, const GrammarScope& scope) : s_(text), scope_(scope) {}

  ParsedExpression run() {
    // Every character is checked before any is parsed: the first one outside the grammar is
    // named, wherever it is.
    for (std::size_t i = 0; i < s_.size(); ++i) {
      const char c = s_[i];
      if (is_name_char(c) || c == ' ' || c == '+' || c == '-' || c == '*' || c == '/' || c == '^' ||
          c == '(' || c == ')' || c == '.' || (c == ',' && scope_.claim_functions)) {
        continue;
      }
      fail(static_cast<long>(i) + 1, "the character " +
                                         describe_char(static_cast<unsigned char>(c)) +
                                         " is not part of an expression (numbers, names, the "
                                         "functions " +
                                         function_list() + ", + - * / ^ and parentheses)");
    }
    skip();
    if (pos_ == s_.size()) fail(1, "the expression is empty");
    Value v = expr();
    if (pos_ != s_.size()) {
      if (s_[pos_] == ')') fail(col(), "')' without its '('");
      fail(col(), "expected an operator (+ - * / ^), got " + token_text());
    }
    // After the parse, which the nesting and node limits bound: 10^4 parentheses are "nested
    // too deep" whatever their length.
    if (s_.size() > kMaxExpressionLength) {
      fail(static_cast<long>(kMaxExpressionLength) + 1,
           "the expression is " + std::to_string(s_.size()) + " characters long, more than " +
               std::to_string(kMaxExpressionLength) + " (kMaxExpressionLength)");
    }
    const double terms = expansion_terms(v.e);
    if (terms > kMaxExpandedTerms) {
      fail(1, "the expression's expansion has up to " + count_text(terms) + " terms, more than " +
                  count_text(kMaxExpandedTerms) + " (kMaxExpandedTerms)");
    }
    return {v.e, v.text};
  }

 private:
  struct Value {
    ex e;
    std::string text;
  };

  [[noreturn]] void fail(long column, const std::string& what) const {
    throw GrammarError(column, what);
  }
  const char* function_list() const {
    return scope_.claim_functions ? kClaimFunctionList : kGrammarFunctionList;
  }
  bool is_function(const std::string& n) const {
    return grammar_functions().count(n) ||
           (scope_.claim_functions && claim_grammar_functions().count(n));
  }
  [[noreturn]] void too_deep(long column) const {
    fail(column, "nested too deep: more than " + std::to_string(kMaxNesting) +
                     " levels of parentheses, signs, powers or calls (kMaxNesting)");
  }
  long col() const { return static_cast<long>(pos_) + 1; }
  void skip() {
    while (pos_ < s_.size() && s_[pos_] == ' ') ++pos_;
  }
  bool peek(char c) const { return pos_ < s_.size() && s_[pos_] == c; }
  std::string token_text() const {
    if (pos_ >= s_.size()) return "the end of the expression";
    std::size_t end = pos_ + 1;
    if (is_name_char(s_[pos_])) {
      while (end < s_.size() && is_name_char(s_[end])) ++end;
    }
    return quote_text(s_.substr(pos_, end - pos_), 40);
  }
  static std::string count_text(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return buf;
  }

  /// One more level of nesting (parentheses, a sign, a power, a call) for the scope's life.
  struct Level {
    explicit Level(Parser& p, long column) : p_(p) {
      if (++p_.depth_ > kMaxNesting) p_.too_deep(column);
    }
    ~Level() { --p_.depth_; }
    Level(const Level&) = delete;
    Level& operator=(const Level&) = delete;
    Parser& p_;
  };
  void node(long column) {
    if (++nodes_ > kMaxExpressionNodes) {
      fail(column, "the expression has more than " + std::to_string(kMaxExpressionNodes) +
                       " numbers, names and operators (kMaxExpressionNodes)");
    }
  }

  /// GiNaC's evaluation of an operation; its refusals (division by zero, log(0), 0^0) are the
  /// expression's fault, at `column`.
  template <class F>
  ex apply(long column, F&& f) {
    try {
      return f();
    } catch (const std::exception& x) {
      std::string w = x.what();
      if (w.find("division by zero") != std::string::npos) w = "division by zero";
      fail(column, "cannot be evaluated: " + printable(w));
    }
  }

  Value expr() {
    Value v = term();
    while (peek('+') || peek('-')) {
      const char op = s_[pos_];
      const long at = col();
      node(at);
      ++pos_;
      skip();
      Value r = term();
      v.e = apply(at, [&] { return op == '+' ? v.e + r.e : v.e - r.e; });
      v.text += (op == '+' ? " + " : " - ") + r.text;
    }
    return v;
  }

  Value term() {
    Value v = unary();
    while (peek('*') || peek('/')) {
      const char op = s_[pos_];
      const long at = col();
      node(at);
      ++pos_;
      skip();
      if (peek('*') || peek('/'))
        fail(col(), "expected a number, a name or '(', got " + token_text());
      Value r = unary();
      v.e = apply(at, [&] { return op == '*' ? v.e * r.e : v.e / r.e; });
      v.text += (op == '*' ? " * " : " / ") + r.text;
    }
    return v;
  }

  Value unary() {
    if (peek('-') || peek('+')) {
      const char op = s_[pos_];
      const Level level(*this, col());
      node(col());
      ++pos_;
      skip();
      Value v = unary();
      if (op == '-') {
        v.e = -v.e;
        v.text = "-" + v.text;
      }
      return v;
    }
    return power();
  }

  Value power() {
    const long base_at = col();
    Value b = primary();
    if (!peek('^')) return b;
    const long at = col();
    const Level level(*this, at);
    node(at);
    ++pos_;
    skip();
    std::string signs;
    bool negative = false;
    for (int k = 1; peek('-') || peek('+'); ++k) {
      if (depth_ + k > kMaxNesting) too_deep(col());
      node(col());
      if (s_[pos_] == '-') {
        signs += "-";
        negative = !negative;
      }
      ++pos_;
      skip();
    }
    Value x = primary();
    if (negative) x.e = -x.e;
    if (peek('^')) fail(col(), "a^b^c is ambiguous: write a^(b^c) or (a^b)^c");
    check_power(b.e, x.e, at, base_at);
    b.e = apply(at, [&] { return GiNaC::pow(b.e, x.e); });
    check_exponents(b.e, at);
    b.text += "^" + signs + x.text;
    return b;
  }

  // The work of base^expo before GiNaC evaluates it: an exact constant power is computed at
  // once, so its size is bounded first; an exponent on a non-constant base is bounded by
  // kMaxExponent (and the constants a power of a product distributes to, by their bits).
  void check_power(const ex& base, const ex& expo, long at, long base_at) {
    if (!GiNaC::is_a<numeric>(expo)) return;
    const numeric& k = GiNaC::ex_to<numeric>(expo);
    if (!k.is_rational()) fail(at, "the exponent is not an exact constant");
    if (GiNaC::is_a<numeric>(base)) {
      const numeric& c = GiNaC::ex_to<numeric>(base);
      if (!k.is_integer() && k.denom() > kMaxRootDegree) {
        fail(at, "the constant power's root degree " + numeric_text(k.denom()) + " is more than " +
                     std::to_string(kMaxRootDegree) + " (kMaxRootDegree)");
      }
      // About log2 of the result (exact for powers of 2; within 2x otherwise).
      const numeric bits = numeric(std::max(bits_of(c) - 1, 0L)) * GiNaC::abs(k);
      if (bits > kMaxConstantBits) {
        fail(base_at, "the constant power " + numeric_text(c) + "^" + numeric_text(k) +
                          " has about " + numeric_text(bits) + " bits, more than " +
                          std::to_string(kMaxConstantBits) +
                          " (kMaxConstantBits: beyond the long double range)");
      }
      return;
    }
    if (GiNaC::abs(k.numer()) > kMaxExponent || k.denom() > kMaxExponent) {
      fail(at, "the exponent " + numeric_text(k) + " has a numerator or denominator beyond " +
                   std::to_string(kMaxExponent) + " (kMaxExponent)");
    }
    if (k.is_integer() &&
        numeric(max_constant_bits(base)) * GiNaC::abs(k) > numeric(kMaxConstantBits)) {
      fail(base_at, "the power distributes a constant of more than " +
                        std::to_string(kMaxConstantBits) + " bits (kMaxConstantBits)");
    }
  }

  // GiNaC combines (x^a)^b into x^(a b): the combined exponent obeys kMaxExponent too.
  void check_exponents(const ex& e, long at) {
    if (GiNaC::is_a<GiNaC::power>(e) && !GiNaC::is_a<numeric>(e.op(0)) &&
        GiNaC::is_a<numeric>(e.op(1))) {
      const numeric& k = GiNaC::ex_to<numeric>(e.op(1));
      if (GiNaC::abs(k.numer()) > kMaxExponent || k.denom() > kMaxExponent) {
        fail(at, "the exponent " + numeric_text(k) + " has a numerator or denominator beyond " +
                     std::to_string(kMaxExponent) + " (kMaxExponent)");
      }
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      for (std::size_t i = 0; i < e.nops(); ++i) check_exponents(e.op(i), at);
    }
  }

  Value primary() {
    skip();
    const long at = col();
    if (pos_ >= s_.size())
      fail(at, "expected a number, a name or '(', got the end of the expression");
    const char c = s_[pos_];
    if (c == '(') {
      const Level level(*this, at);
      ++pos_;
      skip();
      Value v = expr();
      if (!peek(')')) {
        fail(col(),
             "expected ')' for the '(' at column " + std::to_string(at) + ", got " + token_text());
      }
      ++pos_;
      skip();
      return {v.e, "(" + v.text + ")"};
    }
    if (is_digit(c)) return number(at);
    if (is_name_start(c)) return name(at);
    if (c == '.') fail(at, "a number starts with a digit");
    fail(at, "expected a number, a name or '(', got " + token_text());
  }

  Value number(long at) {
    node(at);
    const std::size_t from = pos_;
    while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
    std::string digits(s_.substr(from, pos_ - from));
    if (pos_ < s_.size() && s_[pos_] == '.') {
      std::size_t end = pos_ + 1;
      while (end < s_.size() && is_digit(s_[end])) ++end;
      fail(at, "the constant " + printable(s_.substr(from, end - from), 50) +
                   " is not exact: write constants as integers or ratios like 1/20");
    }
    if (pos_ < s_.size() && is_name_char(s_[pos_])) {
      fail(col(), "a number is followed by " + token_text() +
                      " (write a product with '*', a power of ten as 10^k)");
    }
    if (digits.size() > kMaxLiteralDigits) {
      fail(at, "an integer of " + std::to_string(digits.size()) + " digits, more than " +
                   std::to_string(kMaxLiteralDigits) + " (kMaxLiteralDigits: write it as a power)");
    }
    skip();
    const numeric v(digits.c_str());
    return {v, numeric_text(v)};
  }

  Value name(long at) {
    node(at);
    const std::size_t from = pos_;
    while (pos_ < s_.size() && is_name_char(s_[pos_])) ++pos_;
    const std::string n(s_.substr(from, pos_ - from));
    if (n.size() > kMaxNameLength) {
      fail(at, "the name '" + printable(n, 40) + "' is longer than " +
                   std::to_string(kMaxNameLength) + " characters (kMaxNameLength)");
    }
    skip();
    if (peek('(')) return call(n, at);
    if (is_function(n)) fail(at, "'" + n + "' is a function: write " + n + "(...)");
    const auto it = scope_.allowed.find(n);
    if (it != scope_.allowed.end()) return {it->second, n};
    if (scope_.elsewhere.count(n)) fail(at, "the symbol '" + n + "' is not allowed here");
    fail(at, "unknown symbol '" + n + "' (not " + scope_.known_names + ")");
  }

  Value call(const std::string& f, long at) {
    if (!is_function(f)) {
      fail(at,
           "the function '" + f + "' is not one of the grammar (allowed: " + function_list() + ")");
    }
    const Level level(*this, at);
    ++pos_;  // '('
    skip();
    Value a = expr();
    const bool two = f == "min" || f == "max";
    Value b;
    if (two) {
      if (!peek(',')) {
        fail(col(),
             "expected ',' between the two arguments of " + f + "(a, b), got " + token_text());
      }
      node(col());
      ++pos_;
      skip();
      b = expr();
    }
    if (!peek(')')) {
      fail(col(), "expected ')' closing " + f + "( (" +
                      (two ? std::string("two arguments") : std::string("one argument")) +
                      "), got " + (peek(',') ? std::string("','") : token_text()));
    }
    ++pos_;
    skip();
    const ex& x = a.e;
    ex v = apply(at, [&]() -> ex {
      if (f == "min") return claim_min_fn(x, b.e);
      if (f == "max") return claim_max_fn(x, b.e);
      if (f == "abs") return GiNaC::abs(x);
      if (f == "sin") return GiNaC::sin(x);
      if (f == "cos") return GiNaC::cos(x);
      if (f == "tan") return GiNaC::tan(x);
      if (f == "atan") return GiNaC::atan(x);
      if (f == "sech") return 1 / GiNaC::cosh(x);
      if (f == "csch") return 1 / GiNaC::sinh(x);
      if (f == "coth") return GiNaC::cosh(x) / GiNaC::sinh(x);
      if (f == "exp") return GiNaC::exp(x);
      if (f == "expm1") return expm1_fn(x);
      if (f == "log") return GiNaC::log(x);
      if (f == "sqrt") return GiNaC::sqrt(x);
      if (f == "tanh") return GiNaC::tanh(x);
      if (f == "cosh") return GiNaC::cosh(x);
      return GiNaC::sinh(x);
    });
    return {v, f + "(" + a.text + (two ? ", " + b.text : std::string()) + ")"};
  }

  std::string_view s_;
  const GrammarScope& scope_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::size_t nodes_ = 0;
};

struct Terms {
  double terms, work;
};

double sat_mul(double a, double b) { return std::min(a * b, kSaturatedTerms); }

Terms terms_of(const ex& e) {
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const bool sum = GiNaC::is_a<GiNaC::add>(e);
    Terms t{sum ? 0.0 : 1.0, 0.0};
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const Terms k = terms_of(e.op(i));
      t.terms = sum ? std::min(t.terms + k.terms, kSaturatedTerms) : sat_mul(t.terms, k.terms);
      t.work = std::max(t.work, k.work);
    }
    t.work = std::max(t.work, t.terms);
    return t;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const Terms b = terms_of(e.op(0)), x = terms_of(e.op(1));
    Terms t{1.0, std::max({b.work, x.work, b.terms, x.terms})};
    if (GiNaC::is_a<numeric>(e.op(1)) && GiNaC::ex_to<numeric>(e.op(1)).is_pos_integer()) {
      const numeric& k = GiNaC::ex_to<numeric>(e.op(1));
      const double kk = k > 1000 ? 1000.0 : k.to_double();
      t.terms = b.terms <= 1 ? 1.0 : std::min(std::pow(b.terms, kk), kSaturatedTerms);
    }
    t.work = std::max(t.work, t.terms);
    return t;
  }
  Terms t{1.0, 1.0};
  for (std::size_t i = 0; i < e.nops(); ++i) {
    const Terms k = terms_of(e.op(i));
    t.work = std::max({t.work, k.work, k.terms});
  }
  return t;
}

std::size_t count_nodes(const ex& e, std::size_t stop, std::size_t n) {
  ++n;
  for (std::size_t i = 0; i < e.nops() && n < stop; ++i) n = count_nodes(e.op(i), stop, n);
  return n;
}

}  // namespace

ParsedExpression parse_expression(std::string_view text, const GrammarScope& scope) {
  return Parser(text, scope).run();
}

const std::set<std::string>& grammar_functions() {
  static const std::set<std::string> f{"exp", "expm1", "log", "sqrt", "tanh", "cosh", "sinh"};
  return f;
}

const std::set<std::string>& claim_grammar_functions() {
  static const std::set<std::string> f{"abs",  "sin",  "cos",  "tan", "atan",
                                       "sech", "csch", "coth", "min", "max"};
  return f;
}

bool is_grammar_name(std::string_view s) {
  if (s.empty() || s.size() > kMaxNameLength || !is_name_start(s[0])) return false;
  return std::all_of(s.begin(), s.end(), is_name_char);
}

std::string describe_char(unsigned char c) {
  if (c == '\'') return "\"'\"";
  if (c == '\\') return "'\\'";
  if (c >= 0x20 && c < 0x7f) return quote_text(std::string(1, static_cast<char>(c)));
  switch (c) {
    case '\t':
      return "\\t (tab)";
    case '\n':
      return "\\n (line feed)";
    case '\r':
      return "\\r (carriage return)";
    default:
      break;
  }
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02x", c);
  return std::string(buf) + (c >= 0x80 ? " (not ASCII)" : " (a control character)");
}

std::string printable(std::string_view s, std::size_t max) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (out.size() >= max) return out + "...";
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  return out;
}

std::string quote_text(std::string_view s, std::size_t max) {
  std::string q(1, '\'');
  q += printable(s, max);
  q += '\'';
  return q;
}

double expansion_terms(const ex& e) { return terms_of(e).work; }

std::size_t tree_nodes(const ex& e, std::size_t stop) { return count_nodes(e, stop, 0); }

}  // namespace ppfxt::symbolic
