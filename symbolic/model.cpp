#include "symbolic/model.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "symbolic/derivation.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

/// The keys of the top-level table, in the order of the schema (model.hpp).
const char* const kKeys[] = {"name",  "parameters",    "settling_time", "initial_error", "lower",
                             "upper", "lower_settled", "upper_settled", "barrier",       "values"};
/// Names a parameter may not take: the model's own symbols and the generated code's locals.
const char* const kReserved[] = {"t",  "s_l", "s_u", "e1",  "tau",    "sl", "su",
                                 "Kl", "Ku",  "dKl", "dKu", "params", "out"};
/// The functions an expression may call (the code generator prints exactly these): the name in
/// a model file and GiNaC's name of the function it reads as.
struct ModelFunction {
  const char* file;
  const char* ginac;
};
const ModelFunction kFunctions[] = {{"exp", "exp"},   {"expm1", kModelExpm1}, {"log", "log"},
                                    {"tanh", "tanh"}, {"cosh", "cosh"},       {"sinh", "sinh"}};
/// The names of kFunctions for messages.
constexpr const char* kFunctionList = "exp, expm1, log, sqrt, tanh, cosh, sinh";

/// GiNaC's default functions with expm1(x) read as expm1_fn(x) (and expm1_fn unknown).
const GiNaC::prototype_table& model_reader() {
  static const GiNaC::prototype_table table = [] {
    GiNaC::prototype_table p = GiNaC::get_default_reader();
    const auto f = p.find({kModelExpm1, 1});
    if (f == p.end()) throw std::logic_error("model reader: expm1_fn is not registered");
    p[{"expm1", 1}] = f->second;
    p.erase(f);  // a file names it expm1 only
    return p;
  }();
  return table;
}
/// The longest numerator or denominator of an exact ratio string, in decimal digits (keeps the
/// constants a reader can check by eye; any longer one is an error naming the key).
constexpr std::size_t kMaxRatioDigits = 40;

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

 private:
  const toml::table& root_;
  std::string src_;
};

bool is_c_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

// The first function call outside kFunctions, a non-rational constant, or a symbol outside
// `allowed` in e; empty when there is none.
std::string first_disallowed(const ex& e, const std::set<std::string>& allowed) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const std::string n = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
    return allowed.count(n) ? "" : "the symbol '" + n + "' (not allowed here)";
  }
  if (GiNaC::is_a<numeric>(e)) {
    const numeric& v = GiNaC::ex_to<numeric>(e);
    if (!v.is_rational()) {
      std::ostringstream os;
      os << "the constant " << e << " (not exact: write constants as integers or ratios like 1/20)";
      return os.str();
    }
    return "";
  }
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
    bool ok = false;
    for (const ModelFunction& k : kFunctions) ok = ok || f == k.ginac;
    if (!ok) return "the function '" + f + "' (allowed: " + kFunctionList + ")";
  } else if (GiNaC::is_a<GiNaC::constant>(e)) {
    std::ostringstream os;
    os << "the constant '" << e << "' (not allowed)";
    return os.str();
  }
  for (std::size_t i = 0; i < e.nops(); ++i) {
    std::string w = first_disallowed(e.op(i), allowed);
    if (!w.empty()) return w;
  }
  return "";
}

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
             "'" + txt + "' is not an exact ratio like \"1/7\" (integers of at most " +
                 std::to_string(kMaxRatioDigits) + " digits)");
    }
    const numeric d(den.c_str());
    if (d.is_zero()) r.fail(line_of(n), key, "'" + txt + "' has a zero denominator");
    return numeric(num[0] == '+' ? num.substr(1).c_str() : num.c_str()) / d;
  }
  r.fail(line_of(n), key, "must be a number, an exact ratio string or a range [lo, hi]");
}

// GiNaC's message without its "GiNaC: parse error at line 0, column 0: " prefix and its
// "[function (file:line)]" suffix; an unknown symbol named as such.
std::string parse_message(const std::string& what) {
  std::string w = what;
  const std::size_t bracket = w.find("\n[");
  if (bracket != std::string::npos) w.erase(bracket);
  const std::size_t col = w.find("column ");
  if (w.rfind("GiNaC: parse error", 0) == 0 && col != std::string::npos) {
    const std::size_t colon = w.find(": ", col);
    if (colon != std::string::npos) w.erase(0, colon + 2);
  }
  const std::size_t q1 = w.find("symbol \""), q2 = w.find("\" not found");
  if (q1 != std::string::npos && q2 != std::string::npos && q2 > q1) {
    w = "unknown symbol '" + w.substr(q1 + 8, q2 - q1 - 8) +
        "' (not t, s_l, s_u, e1 or a listed parameter)";
  }
  while (!w.empty() && (w.back() == '\n' || w.back() == ' ')) w.pop_back();
  return w;
}

bool try_parse(const GiNaC::symtab& table, const std::string& txt, ex& e, std::string& why) {
  GiNaC::parser reader(table, true, model_reader());
  try {
    e = reader(txt);
    return true;
  } catch (const std::exception& x) {
    why = parse_message(x.what());
    return false;
  }
}

// The token a parse error is about ("got: \"*\"", "symbol \"y\""), or "" (end of input).
std::string offending_token(const std::string& why) {
  for (const char* tag : {"got: \"", "symbol '"}) {
    const std::size_t a = why.find(tag);
    if (a == std::string::npos) continue;
    const std::size_t from = a + std::string(tag).size();
    const std::size_t b = why.find_first_of("\"'", from);
    if (b != std::string::npos) return why.substr(from, b - from);
  }
  return "";
}

// 1-based column of the token where parsing `txt` fails: the end of the shortest prefix whose
// error is about a token it contains (not its end), minus that token's length; one past the
// end when only the end of the input is unexpected.
long error_column(const GiNaC::symtab& table, const std::string& txt) {
  for (std::size_t len = 1; len <= txt.size(); ++len) {
    ex e;
    std::string why;
    if (try_parse(table, txt.substr(0, len), e, why)) continue;
    const std::string tok = offending_token(why);
    if (tok.empty() || tok == "EOF") continue;
    // A symbol cut by the prefix ("c" of "c3") is not the offending one.
    if (len < txt.size() && (std::isalnum(static_cast<unsigned char>(txt[len])) || txt[len] == '_'))
      continue;
    return static_cast<long>(len + 1 > tok.size() ? len + 1 - tok.size() : 1);
  }
  return static_cast<long>(txt.size()) + 1;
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
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ModelError(source + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
  }
  const Reader r(root, source);
  for (const auto& [k, v] : root) {
    bool known = false;
    for (const char* key : kKeys) known = known || k.str() == key;
    if (!known)
      r.fail(static_cast<long>(k.source().begin.line), std::string(k.str()), "unknown key");
  }
  Model m;
  m.source = source;
  m.name = r.string("name");
  if (!is_c_identifier(m.name)) {
    r.fail(line_of(r.get("name")), "name",
           "'" + m.name + "' must be a C identifier (letters, digits, _; not first a digit)");
  }

  // Parameters and their symbols.
  const toml::node& pn = r.get("parameters");
  const toml::array* pa = pn.as_array();
  if (pa == nullptr) r.fail(line_of(pn), "parameters", "must be an array of names");
  GiNaC::symtab table;
  for (const toml::node& e : *pa) {
    const auto s = e.value_exact<std::string>();
    if (!s) r.fail(line_of(e), "parameters", "every entry must be a string (a name)");
    if (!is_c_identifier(*s))
      r.fail(line_of(e), "parameters", "'" + *s + "' is not a C identifier");
    for (const char* w : kReserved) {
      if (*s == w)
        r.fail(line_of(e), "parameters",
               "'" + *s +
                   "' is reserved (t, s_l, s_u and the "
                   "generated code's names)");
    }
    for (const ModelFunction& f : kFunctions) {
      if (*s == f.file || *s == f.ginac || *s == std::string("sqrt")) {
        r.fail(line_of(e), "parameters", "'" + *s + "' is the name of a function");
      }
    }
    if (table.count(*s)) r.fail(line_of(e), "parameters", "'" + *s + "' is listed twice");
    m.parameters.push_back(*s);
    m.param_syms.emplace_back(*s);
    table[*s] = m.param_syms.back();
  }
  if (m.parameters.empty()) r.fail(line_of(pn), "parameters", "must list at least Ts and e1(0)");
  auto index_of = [&](const char* key) {
    const std::string v = r.string(key);
    for (std::size_t i = 0; i < m.parameters.size(); ++i) {
      if (m.parameters[i] == v) return i;
    }
    r.fail(line_of(r.get(key)), key, "'" + v + "' is not one of the parameters");
  };
  m.settling = index_of("settling_time");
  m.initial = index_of("initial_error");

  // Expressions.
  table["t"] = m.t;
  table["s_l"] = m.s_l;
  table["s_u"] = m.s_u;
  table["e1"] = m.e1;
  std::set<std::string> funnel_syms(m.parameters.begin(), m.parameters.end());
  std::set<std::string> settled_syms = funnel_syms;
  std::set<std::string> barrier_syms = funnel_syms;
  funnel_syms.insert("t");
  barrier_syms.insert({"s_l", "s_u", "e1"});
  auto expression = [&](const char* key, const std::set<std::string>& allowed) {
    const std::string txt = r.string(key);
    const toml::node& n = r.get(key);
    ex e;
    std::string why;
    if (!try_parse(table, txt, e, why)) {
      // GiNaC reports no position: the column is where the shortest failing prefix ends.
      const long col = error_column(table, txt);
      r.fail_at(line_of(n), column_of(n) + col, key,
                "cannot parse '" + txt + "' (column " + std::to_string(col) +
                    " of the expression): " + why);
    }
    const std::string bad = first_disallowed(e, allowed);
    if (!bad.empty()) r.fail(line_of(n), key, "'" + txt + "' uses " + bad);
    return e;
  };
  m.lower = expression("lower", funnel_syms);
  m.upper = expression("upper", funnel_syms);
  m.lower_settled = expression("lower_settled", settled_syms);
  m.upper_settled = expression("upper_settled", settled_syms);
  m.barrier = expression("barrier", barrier_syms);
  m.lower_text = r.string("lower");
  m.upper_text = r.string("upper");
  m.lower_settled_text = r.string("lower_settled");
  m.upper_settled_text = r.string("upper_settled");
  m.barrier_text = r.string("barrier");
  for (const char* key : {"lower", "upper"}) {
    const ex& e = std::string(key) == "lower" ? m.lower : m.upper;
    if (!e.has(m.t)) r.fail(line_of(r.get(key)), key, "does not depend on t (a funnel must move)");
  }
  if (!m.barrier.has(m.s_l) || !m.barrier.has(m.s_u)) {
    r.fail(line_of(r.get("barrier")), "barrier", "must depend on both s_l and s_u");
  }

  // Values: exactly one per parameter.
  const toml::node& vn = r.get("values");
  const toml::table* vt = vn.as_table();
  if (vt == nullptr) r.fail(line_of(vn), "values", "must be a table");
  for (const auto& [k, v] : *vt) {
    if (!table.count(std::string(k.str())) || k.str() == "t" || k.str() == "s_l" ||
        k.str() == "s_u") {
      r.fail(static_cast<long>(k.source().begin.line), "values." + std::string(k.str()),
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
  if (!in) throw ModelError(path + ": cannot read the model file");
  std::ostringstream os;
  os << in.rdbuf();
  return parse_model(os.str(), path);
}

}  // namespace ppfxt::symbolic
