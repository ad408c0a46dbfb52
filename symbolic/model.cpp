#include "symbolic/model.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "symbolic/derivation.hpp"
#include "symbolic/model_grammar.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

/// The keys of the top-level table, in the order of the schema (model.hpp).
const char* const kKeys[] = {"name",  "parameters",    "settling_time", "initial_error", "lower",
                             "upper", "lower_settled", "upper_settled", "barrier",       "values"};
/// Names a parameter may not take: the model's own symbols and the names of the generated code
/// (its locals, the derivation's symbols; the parameters themselves are printed as p_<name> and
/// u_<name>, but a parameter named as one of these would read as it in the printer's map).
const char* const kReserved[] = {"t",     "s_l",  "s_u", "e1",  "tau",  "sl",     "su",  "Kl",
                                 "Ku",    "K_l",  "K_u", "dKl", "dKu",  "params", "out", "z1",
                                 "eta1",  "eta2", "cl",  "cu",  "keep", "dk",     "K",   "z1d",
                                 "eta1d", "cld",  "cud", "rc",  "wl",   "wdl",    "wu",  "wdu"};
/// C and C++ keywords (C23, C++20) and the macros of <math.h> a kernel includes: no name of a
/// model file is one of them, so no generated identifier can be.
// clang-format off
const char* const kKeywords[] = {
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break",
    "case", "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept",
    "const", "consteval", "constexpr", "constinit", "const_cast", "continue", "co_await",
    "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast",
    "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto",
    "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
    "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register",
    "reinterpret_cast", "requires", "restrict", "return", "short", "signed", "sizeof", "static",
    "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local",
    "throw", "true", "try", "typedef", "typeid", "typename", "typeof", "union", "unsigned",
    "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq", "_Alignas",
    "_Alignof", "_Atomic", "_Bool", "_Complex", "_Generic", "_Imaginary", "_Noreturn",
    "_Static_assert", "_Thread_local", "NAN", "INFINITY", "HUGE_VAL", "HUGE_VALF", "HUGE_VALL",
    "EOF", "NULL", "errno", "math_errhandling", "main", "std", "fabs", "exp", "expm1", "log",
    "sqrt", "tanh", "cosh", "sinh", "pow", "expl", "logl", "powl", "sqrtl", "size_t"};
// clang-format on
/// The suffixes the generated code appends to ppfxt_eta_model_<name> and ppfxt_pf_model_<name>:
/// a model named <other><suffix> would define the functions of the model <other>.
const char* const kGeneratedSuffixes[] = {"_wide",   "_slow",       "_n", "_invalid", "_parameter",
                                          "_bounds", "_PARAMETERS", "_H", "_HPP"};
/// The longest numerator or denominator of an exact ratio string, in decimal digits (keeps the
/// constants a reader can check by eye; any longer one is an error naming the key).
constexpr std::size_t kMaxRatioDigits = 40;
/// The longest model file [bytes]: far above five expressions of kMaxExpressionLength and their
/// values, and a bound on the TOML reader's work (linear, milliseconds at 1 MiB); past the
/// expression limits it lets the grammar name the fault (10^5 signs are "nested too deep").
constexpr std::size_t kMaxModelFileBytes = 1 << 20;
/// The most parameters of a model: each is a kernel argument and a dimension of the axioms'
/// boxes; the largest shipped model has 14.
constexpr std::size_t kMaxParameters = 64;
/// The most nodes of a derivative the downstream code takes (d^j K/dt^j for j <= 3 in the
/// axioms' trees, dz1/ds_l, dz1/ds_u, dz1/de1): a derivative at most squares its operand's
/// size, so each step is bounded before the next is taken (the largest shipped model's third
/// derivative has about 2500 nodes).
constexpr std::size_t kMaxDerivedNodes = 200000;

long line_of(const toml::node& n) { return static_cast<long>(n.source().begin.line); }
long column_of(const toml::node& n) { return static_cast<long>(n.source().begin.column); }

class Reader {
 public:
  Reader(const toml::table& root, std::string source) : root_(root), src_(std::move(source)) {}

  [[noreturn]] void fail(long line, const std::string& key, const std::string& what) const {
    throw ModelError(src_ + ":" + std::to_string(line) + ": " + key + ": " + what);
  }
  [[noreturn]] void fail_at(long line, long column, const std::string& key,
                            const std::string& what) const {
    throw ModelError(src_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + key +
                     ": " + what);
  }

  const toml::node& get(const char* key) const {
    const toml::node* n = root_.get(key);
    if (n == nullptr) fail(1, key, "is missing");
    return *n;
  }
  std::string string(const char* key) const {
    const toml::node& n = get(key);
    const auto s = n.value<std::string>();
    if (!n.is_string() || !s) fail(line_of(n), key, "must be a string");
    return *s;
  }
  const std::string& source() const { return src_; }
  long line(const std::string& key) const { return line_of(get(key.c_str())); }

 private:
  const toml::table& root_;
  std::string src_;
};

numeric parse_ratio(const Reader& r, const toml::node& n, const std::string& key) {
  if (const auto i = n.value_exact<std::int64_t>(); i && n.is_integer()) return numeric(*i);
  if (n.is_floating_point()) {
    const double d = *n.value<double>();
    if (!std::isfinite(d)) r.fail(line_of(n), key, "must be finite");
    return exact(d);
  }
  if (const auto s = n.value_exact<std::string>()) {
    const std::string& txt = *s;
    const std::size_t slash = txt.find('/');
    auto digits = [](const std::string& d, bool sign) {
      if (d.empty() || d.size() > kMaxRatioDigits + (sign ? 1 : 0)) return false;
      std::size_t k = sign && (d[0] == '-' || d[0] == '+') ? 1 : 0;
      if (k == d.size()) return false;
      for (; k < d.size(); ++k) {
        if (!std::isdigit(static_cast<unsigned char>(d[k]))) return false;
      }
      return true;
    };
    const std::string num = txt.substr(0, slash);
    const std::string den = slash == std::string::npos ? "1" : txt.substr(slash + 1);
    if (!digits(num, true) || !digits(den, false)) {
      r.fail(line_of(n), key,
             quote_text(txt, 50) + " is not an exact ratio like \"1/7\" (integers of at most " +
                 std::to_string(kMaxRatioDigits) + " digits)");
    }
    const numeric d(den.c_str());
    if (d.is_zero()) r.fail(line_of(n), key, quote_text(txt, 50) + " has a zero denominator");
    return numeric(num[0] == '+' ? num.substr(1).c_str() : num.c_str()) / d;
  }
  r.fail(line_of(n), key, "must be a number, an exact ratio string or a range [lo, hi]");
}

// Why `s` cannot be the model's name (parameter = false) or a parameter's, or "".
std::string name_fault(const std::string& s, bool parameter) {
  const std::string what = parameter ? "a parameter's name" : "the model's name";
  if (!is_grammar_name(s)) {
    return quote_text(s, 40) + " is not a name: " + what +
           " is [A-Za-z_][A-Za-z0-9_]* of at most " + std::to_string(kMaxNameLength) +
           " characters (a C identifier)";
  }
  if (s.size() > 1 && s[0] == '_' &&
      (s[1] == '_' || std::isupper(static_cast<unsigned char>(s[1]))))
    return quote_text(s) + " is an identifier C reserves (_ and a capital or a second _)";
  if (s.find("__") != std::string::npos)
    return quote_text(s) + " is an identifier C++ reserves (__)";
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.rfind("ppfxt", 0) == 0)
    return quote_text(s) + " starts as the generated code's names (ppfxt)";
  for (const char* k : kKeywords) {
    if (s == k) {
      return grammar_functions().count(s)
                 ? quote_text(s) + " is the name of a function"
                 : quote_text(s) + " is a C or C++ keyword or a name of <math.h>";
    }
  }
  if (!parameter) {
    for (const char* x : kGeneratedSuffixes) {
      const std::string suffix = x;
      if (s.size() > suffix.size() &&
          s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0)
        return quote_text(s) + " ends in " + suffix +
               ", a suffix of the generated code's names (the model '" +
               s.substr(0, s.size() - suffix.size()) + "' would define the same functions)";
    }
    return "";
  }
  for (const char* w : kReserved) {
    if (s == w)
      return quote_text(s) + " is reserved (t, s_l, s_u, e1 and the generated code's names)";
  }
  if (s.size() > 1 && s[0] == 'v' && std::all_of(s.begin() + 1, s.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      }))
    return quote_text(s) + " is reserved (v<digits> are the generated code's temporaries)";
  return "";
}

/// The exact bounds of the normal double range: a constant outside it is printed into a kernel
/// as 0, a subnormal or inf (C's double literals), whatever the path (the long double one too).
const numeric& double_min() {
  static const numeric v = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(2), -1022));
  return v;
}
const numeric& double_max() {
  static const numeric v =
      GiNaC::ex_to<numeric>((2 - GiNaC::pow(numeric(2), -52)) * GiNaC::pow(numeric(2), 1023));
  return v;
}
bool in_double_range(const numeric& c) {
  const numeric a = GiNaC::abs(c);
  return c.is_zero() || (a >= double_min() && a <= double_max());
}

/// |c| = m 10^k with 1 <= m < 10 (c != 0, rational).
std::pair<numeric, long> decimal_split(const numeric& c) {
  const numeric a = GiNaC::abs(c);
  const long bits =
      static_cast<long>(a.numer().int_length()) - static_cast<long>(a.denom().int_length());
  long k = static_cast<long>(std::floor(static_cast<double>(bits) * std::log10(2.0)));
  numeric m = a / GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), k));
  while (m >= 10) {
    m /= 10;
    ++k;
  }
  while (m < 1) {
    m *= 10;
    --k;
  }
  return {m, k};
}

std::string about(const numeric& c) {
  const auto [m, k] = decimal_split(c);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%.3ge%ld", c.is_negative() ? "-" : "", m.to_double(), k);
  return buf;
}

bool is_exp(const ex& e) {
  return GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == "exp";
}

// c exp(X) with a constant c outside the double range is exp(X + k log(10) + log(m)) (the sign
// of c kept outside), |c| = m 10^k: the kernel computes the same value without the constant.
struct FoldIntoExp : GiNaC::map_function {
  ex operator()(const ex& e) override {
    const ex r = e.map(*this);
    if (!GiNaC::is_a<GiNaC::mul>(r)) return r;
    const ex last = r.op(r.nops() - 1);
    if (!GiNaC::is_a<numeric>(last) || in_double_range(GiNaC::ex_to<numeric>(last))) return r;
    const numeric& c = GiNaC::ex_to<numeric>(last);
    std::size_t pick = r.nops();
    for (std::size_t i = 0; i + 1 < r.nops(); ++i) {
      if (!is_exp(r.op(i))) continue;
      if (pick == r.nops() || tree_nodes(r.op(i), 1u << 20) < tree_nodes(r.op(pick), 1u << 20))
        pick = i;
    }
    if (pick == r.nops()) return r;
    const auto [m, k] = decimal_split(c);
    ex rest = c.is_negative() ? -1 : 1;
    for (std::size_t i = 0; i + 1 < r.nops(); ++i) {
      if (i != pick) rest *= r.op(i);
    }
    return rest * GiNaC::exp(r.op(pick).op(0) + k * GiNaC::log(ex(10)) + GiNaC::log(ex(m)));
  }
};

// The first constant of e outside the double range, or 0.
numeric out_of_range(const ex& e) {
  if (GiNaC::is_a<numeric>(e)) {
    const numeric& c = GiNaC::ex_to<numeric>(e);
    return in_double_range(c) ? numeric(0) : c;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) {
    const numeric c = out_of_range(e.op(i));
    if (!c.is_zero()) return c;
  }
  return 0;
}

// e with its constants outside the double range folded into an exp(.) they multiply; any other
// such constant is an error naming the key.
ex fold_constants(const Reader& r, long line, const std::string& key, const ex& e) {
  FoldIntoExp fold;
  const ex f = fold(e);
  const numeric c = out_of_range(f);
  if (!c.is_zero()) {
    const auto [m, k] = decimal_split(c);
    (void)m;
    r.fail(line, key,
           "the constant " + about(c) + " is " +
               (k < 0 ? std::string("below") : std::string("beyond")) +
               " the double range (a kernel would compute with " + (k < 0 ? "0" : "inf") +
               ") and multiplies no exp(.) it could be folded into: write it into an exponent, "
               "e.g. exp(... " +
               (k < 0 ? "- " : "+ ") + std::to_string(k < 0 ? -k : k) + "*log(10))");
  }
  return f;
}

// d^j e/dx^j for j <= order, each bounded (kMaxDerivedNodes; its expansion, kMaxExpandedTerms,
// for j <= 1: the orders the kernel expands) before the next is taken, and its constants within
// the double range for j <= 1 (the orders a kernel prints).
void bounded_derivatives(const Reader& r, const std::string& key, const ex& e,
                         const GiNaC::realsymbol& x, int order) {
  ex d = e;
  for (int j = 0;; ++j) {
    const std::string what =
        j == 0 ? "the expression"
               : "its derivative of order " + std::to_string(j) + " in " + x.get_name();
    if (tree_nodes(d, kMaxDerivedNodes + 1) > kMaxDerivedNodes) {
      r.fail(r.line(key), key,
             what + " has more than " + std::to_string(kMaxDerivedNodes) +
                 " nodes (kMaxDerivedNodes)");
    }
    if (j <= 1) {
      if (expansion_terms(d) > kMaxExpandedTerms) {
        r.fail(r.line(key), key,
               what + "'s expansion has more than " +
                   std::to_string(static_cast<long>(kMaxExpandedTerms)) +
                   " terms (kMaxExpandedTerms)");
      }
      const numeric c = out_of_range(d);
      if (!c.is_zero()) {
        r.fail(r.line(key), key,
               what + " has the constant " + about(c) +
                   ", outside the double range (a kernel would compute with 0 "
                   "or inf)");
      }
    }
    if (j == order) return;
    d = d.diff(x);
  }
}

}  // namespace

GiNaC::exmap Model::midpoint_values() const {
  GiNaC::exmap m;
  for (std::size_t i = 0; i < param_syms.size(); ++i) {
    m[param_syms[i]] = (values[i].lo + values[i].hi) / 2;
  }
  return m;
}

Model parse_model(const std::string& text, const std::string& source) {
  const std::string src = printable(source, 4096);
  if (text.size() > kMaxModelFileBytes) {
    throw ModelError(src + ":1: the model file is " + std::to_string(text.size()) +
                     " bytes long, more than " + std::to_string(kMaxModelFileBytes) +
                     " (kMaxModelFileBytes)");
  }
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ModelError(src + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": " +
                     printable(e.description(), 200));
  }
  const Reader r(root, src);
  for (const auto& [k, v] : root) {
    bool known = false;
    for (const char* key : kKeys) known = known || k.str() == key;
    if (!known) {
      r.fail(static_cast<long>(k.source().begin.line), printable(k.str(), 40), "unknown key");
    }
  }
  Model m;
  m.source = source;
  m.name = r.string("name");
  if (const std::string why = name_fault(m.name, false); !why.empty()) {
    r.fail(line_of(r.get("name")), "name", why);
  }

  // Parameters and their symbols.
  const toml::node& pn = r.get("parameters");
  const toml::array* pa = pn.as_array();
  if (pa == nullptr) r.fail(line_of(pn), "parameters", "must be an array of names");
  if (pa->size() > kMaxParameters) {
    r.fail(line_of(pn), "parameters",
           "lists " + std::to_string(pa->size()) + " names, more than " +
               std::to_string(kMaxParameters) + " (kMaxParameters)");
  }
  GrammarScope funnel, settled, barrier;
  for (const toml::node& e : *pa) {
    const auto s = e.value_exact<std::string>();
    if (!s) r.fail(line_of(e), "parameters", "every entry must be a string (a name)");
    if (const std::string why = name_fault(*s, true); !why.empty()) {
      r.fail(line_of(e), "parameters", why);
    }
    if (std::find(m.parameters.begin(), m.parameters.end(), *s) != m.parameters.end()) {
      r.fail(line_of(e), "parameters", quote_text(*s) + " is listed twice");
    }
    m.parameters.push_back(*s);
    m.param_syms.emplace_back(*s);
  }
  for (std::size_t i = 0; i < m.parameters.size(); ++i) {
    for (GrammarScope* g : {&funnel, &settled, &barrier}) {
      g->allowed[m.parameters[i]] = m.param_syms[i];
    }
  }
  if (m.parameters.empty()) r.fail(line_of(pn), "parameters", "must list at least Ts and e1(0)");
  auto index_of = [&](const char* key) {
    const std::string v = r.string(key);
    for (std::size_t i = 0; i < m.parameters.size(); ++i) {
      if (m.parameters[i] == v) return i;
    }
    r.fail(line_of(r.get(key)), key, quote_text(v, 40) + " is not one of the parameters");
  };
  m.settling = index_of("settling_time");
  m.initial = index_of("initial_error");

  // Expressions, in the grammar of model_grammar.hpp.
  funnel.allowed["t"] = m.t;
  funnel.elsewhere = {"s_l", "s_u", "e1"};
  settled.elsewhere = {"t", "s_l", "s_u", "e1"};
  barrier.allowed["s_l"] = m.s_l;
  barrier.allowed["s_u"] = m.s_u;
  barrier.allowed["e1"] = m.e1;
  barrier.elsewhere = {"t"};
  auto expression = [&](const char* key, const GrammarScope& scope, std::string& canonical) {
    const std::string txt = r.string(key);
    const toml::node& n = r.get(key);
    try {
      ParsedExpression p = parse_expression(txt, scope);
      canonical = std::move(p.text);
      return fold_constants(r, line_of(n), key, p.value);
    } catch (const GrammarError& e) {
      r.fail_at(
          line_of(n), column_of(n) + e.column, key,
          std::string(e.what()) + " (column " + std::to_string(e.column) + " of the expression)");
    }
  };
  m.lower = expression("lower", funnel, m.lower_text);
  m.upper = expression("upper", funnel, m.upper_text);
  m.lower_settled = expression("lower_settled", settled, m.lower_settled_text);
  m.upper_settled = expression("upper_settled", settled, m.upper_settled_text);
  m.barrier = expression("barrier", barrier, m.barrier_text);
  for (const char* key : {"lower", "upper"}) {
    const ex& e = std::string(key) == "lower" ? m.lower : m.upper;
    if (!e.has(m.t)) r.fail(line_of(r.get(key)), key, "does not depend on t (a funnel must move)");
  }
  if (!m.barrier.has(m.s_l) || !m.barrier.has(m.s_u)) {
    r.fail(line_of(r.get("barrier")), "barrier", "must depend on both s_l and s_u");
  }
  // The derivatives the axioms and the kernel take, each bounded before the next.
  bounded_derivatives(r, "lower", m.lower, m.t, kModelDerivativeOrder);
  bounded_derivatives(r, "upper", m.upper, m.t, kModelDerivativeOrder);
  for (const GiNaC::realsymbol* x : {&m.s_l, &m.s_u, &m.e1}) {
    bounded_derivatives(r, "barrier", m.barrier, *x, 1);
  }

  // Values: exactly one per parameter.
  const toml::node& vn = r.get("values");
  const toml::table* vt = vn.as_table();
  if (vt == nullptr) r.fail(line_of(vn), "values", "must be a table");
  for (const auto& [k, v] : *vt) {
    if (!funnel.allowed.count(std::string(k.str())) || k.str() == "t") {
      r.fail(static_cast<long>(k.source().begin.line), "values." + printable(k.str(), 40),
             "is not one of the parameters");
    }
  }
  for (const std::string& p : m.parameters) {
    const toml::node* n = vt->get(p);
    const std::string key = "values." + p;
    if (n == nullptr) r.fail(line_of(vn), key, "is missing (every parameter needs a value)");
    ModelValue val;
    if (const toml::array* a = n->as_array()) {
      if (a->size() != 2) r.fail(line_of(*n), key, "a range must be [lo, hi]");
      val.lo = parse_ratio(r, *a->get(0), key);
      val.hi = parse_ratio(r, *a->get(1), key);
      if (val.lo > val.hi) r.fail(line_of(*n), key, "a range [lo, hi] needs lo <= hi");
    } else {
      val.lo = val.hi = parse_ratio(r, *n, key);
    }
    m.values.push_back(val);
  }
  const ModelValue& ts = m.values[m.settling];
  if (!(ts.lo > 0)) {
    r.fail(line_of(*vt->get(m.parameters[m.settling])), "values." + m.parameters[m.settling],
           "the settling time must be > 0");
  }
  return m;
}

Model read_model_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(printable(path, 4096) + ": cannot read the model file");
  // At most one byte past the limit is read: parse_model refuses the file by its size.
  std::string text(kMaxModelFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ModelError(printable(path, 4096) + ": cannot read the model file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return parse_model(text, path);
}

}  // namespace ppfxt::symbolic
