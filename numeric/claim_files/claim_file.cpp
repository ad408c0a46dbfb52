#include "numeric/claim_files/claim_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include "numeric/claims/model_trees.hpp"
#include "symbolic/model_grammar.hpp"

namespace ppfxt::claim_files {

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using symbolic::printable;
using symbolic::quote_text;

/// The longest numerator, denominator or decimal of an exact number of the file [digits], as
/// the model files' kMaxRatioDigits.
constexpr std::size_t kMaxNumberDigits = 40;

long line_of(const toml::node& n) { return static_cast<long>(n.source().begin.line); }
long column_of(const toml::node& n) { return static_cast<long>(n.source().begin.column); }

class Reader {
 public:
  explicit Reader(std::string source) : src_(std::move(source)) {}
  [[noreturn]] void fail(long line, const std::string& key, const std::string& what) const {
    throw ClaimFileError(src_ + ":" + std::to_string(line) + ": " + key + ": " + what);
  }
  [[noreturn]] void fail_at(long line, long column, const std::string& key,
                            const std::string& what) const {
    throw ClaimFileError(src_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         key + ": " + what);
  }
  std::string string(const toml::table& t, const char* key, const std::string& where,
                     long line) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) fail(line, where + "." + key, "is missing");
    const auto s = n->value_exact<std::string>();
    if (!s) fail(line_of(*n), where + "." + key, "must be a string");
    return *s;
  }

 private:
  std::string src_;
};

std::string text_of(const numeric& q) {
  std::ostringstream os;
  os << q;
  return os.str();
}

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

/// An exact number: [+-]digits, [+-]digits/digits or [+-]digits.digits. `unit` receives one
/// unit of the last printed digit of a decimal (0 for an integer or a ratio).
bool parse_exact(std::string_view s, numeric& out, numeric* unit = nullptr) {
  s = trim(s);
  bool negative = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  if (unit) *unit = 0;
  const std::size_t slash = s.find('/'), dot = s.find('.');
  numeric v;
  if (slash != std::string_view::npos) {
    const std::string_view a = s.substr(0, slash), b = s.substr(slash + 1);
    if (!all_digits(a) || !all_digits(b) || a.size() > kMaxNumberDigits ||
        b.size() > kMaxNumberDigits) {
      return false;
    }
    const numeric d(std::string(b).c_str());
    if (d.is_zero()) return false;
    v = numeric(std::string(a).c_str()) / d;
  } else if (dot != std::string_view::npos) {
    const std::string_view a = s.substr(0, dot), b = s.substr(dot + 1);
    if (!all_digits(a) || !all_digits(b) || a.size() + b.size() > kMaxNumberDigits) return false;
    const numeric scale = GiNaC::pow(numeric(10), numeric(static_cast<long>(b.size())));
    v = numeric(std::string(a).c_str()) + numeric(std::string(b).c_str()) / scale;
    if (unit) *unit = 1 / scale;
  } else {
    if (!all_digits(s) || s.size() > kMaxNumberDigits) return false;
    v = numeric(std::string(s).c_str());
  }
  out = negative ? -v : v;
  return true;
}

constexpr const char* kExactForms =
    "an exact number: an integer, a ratio \"3/7\" or a decimal \"0.25\" (at most 40 digits)";

/// An exact value of the file: a TOML integer or a string in an exact form (a TOML float is not
/// exact and is refused).
numeric exact_value(const Reader& r, const toml::node& n, const std::string& key,
                    numeric* unit = nullptr) {
  if (const auto i = n.value_exact<std::int64_t>()) {
    if (unit) *unit = 0;
    return numeric(static_cast<long>(*i));
  }
  if (n.is_floating_point()) {
    r.fail(line_of(n), key, "a TOML float is not exact: write it as a string, \"1/10\" or \"0.1\"");
  }
  const auto s = n.value_exact<std::string>();
  numeric v;
  if (!s || !parse_exact(*s, v, unit)) {
    r.fail(line_of(n), key,
           (s ? quote_text(*s, 50) + " is not " : std::string("must be ")) + kExactForms);
  }
  return v;
}

/// Depth of nested tables and arrays below `n`.
int depth_of(const toml::node& n, int limit) {
  if (limit < 0) return 0;
  int d = 0;
  if (const toml::table* t = n.as_table()) {
    for (const auto& [k, v] : *t) d = std::max(d, depth_of(v, limit - 1));
    return d + 1;
  }
  if (const toml::array* a = n.as_array()) {
    for (const toml::node& v : *a) d = std::max(d, depth_of(v, limit - 1));
    return d + 1;
  }
  return 0;
}

DomainEnd parse_end(const Reader& r, std::string_view s, bool lower, long line,
                    const std::string& key) {
  s = trim(s);
  DomainEnd e;
  if (s == "inf" || s == "+inf" || s == "-inf") {
    if ((s == "-inf") != lower) {
      r.fail(
          line, key,
          std::string("the ") + (lower ? "lower" : "upper") + " end cannot be " + std::string(s));
    }
    e.infinite = true;
    e.open = true;
    return e;
  }
  if (!parse_exact(s, e.value)) {
    r.fail(line, key, "the end " + quote_text(s, 50) + " is not inf, -inf or " + kExactForms);
  }
  return e;
}

void parse_domain(const Reader& r, const std::string& text, Variable& v, long line,
                  const std::string& key) {
  const std::string_view s = trim(text);
  const std::string form = "a domain is \"(lo, hi)\", \"[lo, hi]\" or half-open, e.g. \"(0, inf)\"";
  if (s.size() < 5 || (s.front() != '(' && s.front() != '[') ||
      (s.back() != ')' && s.back() != ']')) {
    r.fail(line, key, quote_text(s, 60) + " is malformed: " + form);
  }
  const std::string_view inner = s.substr(1, s.size() - 2);
  const std::size_t comma = inner.find(',');
  if (comma == std::string_view::npos || inner.find(',', comma + 1) != std::string_view::npos) {
    r.fail(line, key, quote_text(s, 60) + " is malformed: " + form);
  }
  v.lo = parse_end(r, inner.substr(0, comma), true, line, key);
  v.hi = parse_end(r, inner.substr(comma + 1), false, line, key);
  if (s.front() == '[' && v.lo.infinite) r.fail(line, key, "an infinite end is open: write (-inf");
  if (s.back() == ']' && v.hi.infinite) r.fail(line, key, "an infinite end is open: write inf)");
  v.lo.open = v.lo.infinite || s.front() == '(';
  v.hi.open = v.hi.infinite || s.back() == ')';
  if (v.bounded()) {
    if (v.lo.value > v.hi.value || (v.lo.value == v.hi.value && (v.lo.open || v.hi.open))) {
      r.fail(line, key, quote_text(s, 60) + " is empty");
    }
  }
}

/// The comparison operators of an inequality chain or an identity, found outside the grammar
/// (which refuses '<', '>' and '=').
struct Piece {
  std::string_view text;
  std::size_t offset = 0;  ///< 0-based in the claim's string
};

void split_chain(const Reader& r, std::string_view s, long line, long column,
                 const std::string& key, std::vector<Piece>& pieces,
                 std::vector<std::string>& ops) {
  std::size_t from = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c != '<' && c != '>' && c != '=') continue;
    std::string op(1, c);
    if (i + 1 < s.size() && s[i + 1] == '=') op += '=';
    if (op == "=") r.fail_at(line, column + static_cast<long>(i) + 1, key, "'=' alone: write ==");
    pieces.push_back({s.substr(from, i - from), from});
    ops.push_back(op);
    i += op.size() - 1;
    from = i + 1;
    if (pieces.size() >= kMaxChainTerms) {
      r.fail(line, key,
             "a chain of more than " + std::to_string(kMaxChainTerms) + " terms (kMaxChainTerms)");
    }
  }
  pieces.push_back({s.substr(from), from});
}

/// Whether e holds a constant GiNaC names (Pi, Euler's gamma: from atan(1) and the like), which
/// the Arb trees do not enclose.
bool has_named_constant(const ex& e) {
  if (GiNaC::is_a<GiNaC::constant>(e)) return true;
  for (std::size_t i = 0; i < e.nops(); ++i) {
    if (has_named_constant(e.op(i))) return true;
  }
  return false;
}

/// The entries of a table in the order of the file (toml++ keeps them sorted by key).
std::vector<std::pair<const toml::key*, const toml::node*>> in_file_order(const toml::table& t) {
  std::vector<std::pair<const toml::key*, const toml::node*>> e;
  for (const auto& [k, v] : t) e.emplace_back(&k, &v);
  std::stable_sort(e.begin(), e.end(), [](const auto& a, const auto& b) {
    const auto& sa = a.first->source().begin;
    const auto& sb = b.first->source().begin;
    return sa.line != sb.line ? sa.line < sb.line : sa.column < sb.column;
  });
  return e;
}

class FileParser {
 public:
  explicit FileParser(const std::string& source) : r_(printable(source, 4096)) {
    f_.source = source;
  }

  ClaimFile run(const std::string& text) {
    const std::string src = printable(f_.source, 4096);
    if (text.size() > kMaxClaimFileBytes) {
      throw ClaimFileError(src + ":1: the claim file is " + std::to_string(text.size()) +
                           " bytes long, more than " + std::to_string(kMaxClaimFileBytes) +
                           " (kMaxClaimFileBytes)");
    }
    toml::table root;
    try {
      root = toml::parse(text, f_.source);
    } catch (const toml::parse_error& e) {
      throw ClaimFileError(src + ":" + std::to_string(e.source().begin.line) + ":" +
                           std::to_string(e.source().begin.column) + ": " +
                           printable(e.description(), 200));
    }
    for (const auto& [k, v] : root) {
      if (depth_of(v, kMaxTomlDepth) >= kMaxTomlDepth) {
        r_.fail(static_cast<long>(k.source().begin.line), printable(k.str(), 40),
                "nested deeper than the format (" + std::to_string(kMaxTomlDepth) +
                    " levels, kMaxTomlDepth)");
      }
      const std::string key(k.str());
      if (key != "variables" && key != "parameters" && key != "claim") {
        r_.fail(static_cast<long>(k.source().begin.line), printable(key, 40),
                "unknown key (variables, parameters, claim)");
      }
    }
    if (const toml::node* p = root.get("parameters")) parameters(*p);
    const toml::node* vn = root.get("variables");
    if (vn == nullptr) r_.fail(1, "variables", "is missing");
    variables(*vn);
    const toml::node* cn = root.get("claim");
    if (cn == nullptr) r_.fail(1, "claim", "is missing (at least one [[claim]])");
    const toml::array* ca = cn->as_array();
    if (ca == nullptr || !ca->is_array_of_tables()) {
      r_.fail(line_of(*cn), "claim", "must be an array of tables ([[claim]])");
    }
    if (ca->size() > kMaxClaims) {
      r_.fail(line_of(*cn), "claim",
              "more than " + std::to_string(kMaxClaims) + " claims (kMaxClaims)");
    }
    for (const toml::node& c : *ca) claim(*c.as_table());
    return std::move(f_);
  }

 private:
  void check_name(const std::string& n, long line, const std::string& key) {
    if (!symbolic::is_grammar_name(n)) {
      r_.fail(line, key,
              "is not a name ([A-Za-z_][A-Za-z0-9_]*, at most " +
                  std::to_string(symbolic::kMaxNameLength) + " characters)");
    }
    if (symbolic::grammar_functions().count(n) || symbolic::claim_grammar_functions().count(n) ||
        n == "inf") {
      r_.fail(line, key, "is the name of a function of the grammar");
    }
    if (!names_.insert(n).second) r_.fail(line, key, "is declared twice");
  }

  void parameters(const toml::node& pn) {
    const toml::table* t = pn.as_table();
    if (t == nullptr) r_.fail(line_of(pn), "parameters", "must be a table");
    if (t->size() > kMaxClaimParameters) {
      r_.fail(line_of(pn), "parameters",
              "more than " + std::to_string(kMaxClaimParameters) + " (kMaxClaimParameters)");
    }
    for (const auto& [k, vp] : in_file_order(*t)) {
      const toml::node& v = *vp;
      const std::string name(k->str());
      const std::string key = "parameters." + printable(name, 40);
      check_name(name, static_cast<long>(k->source().begin.line), key);
      const numeric val = exact_value(r_, v, key);
      f_.parameters.push_back({name, val});
      scope_.allowed[name] = val;
    }
  }

  void variables(const toml::node& vn) {
    const toml::table* t = vn.as_table();
    if (t == nullptr) r_.fail(line_of(vn), "variables", "must be a table");
    if (t->empty()) r_.fail(line_of(vn), "variables", "declares no variable");
    if (t->size() > kMaxClaimVariables) {
      r_.fail(line_of(vn), "variables",
              "more than " + std::to_string(kMaxClaimVariables) + " (kMaxClaimVariables)");
    }
    for (const auto& [k, vp] : in_file_order(*t)) {
      const toml::node& v = *vp;
      const std::string name(k->str());
      const std::string key = "variables." + printable(name, 40);
      const long line = static_cast<long>(k->source().begin.line);
      check_name(name, line, key);
      const toml::table* vt = v.as_table();
      if (vt == nullptr) r_.fail(line, key, "must be a table { domain = \"(lo, hi)\" }");
      for (const auto& [vk, vv] : *vt) {
        if (vk.str() != "domain" && vk.str() != "kind") {
          r_.fail(static_cast<long>(vk.source().begin.line), key + "." + printable(vk.str(), 40),
                  "unknown key (domain, kind)");
        }
      }
      Variable var;
      var.name = name;
      var.line = line;
      parse_domain(r_, r_.string(*vt, "domain", key, line), var, line_of(*vt->get("domain")),
                   key + ".domain");
      if (const toml::node* kn = vt->get("kind")) {
        const auto kind = kn->value_exact<std::string>();
        if (kind && *kind == "real") {
          var.kind = VarKind::real;
        } else if (kind && *kind == "integer") {
          var.kind = VarKind::integer;
        } else if (kind && *kind == "rational") {
          var.kind = VarKind::rational;
        } else {
          r_.fail(line_of(*kn), key + ".kind", "must be \"real\", \"integer\" or \"rational\"");
        }
      }
      if (var.kind == VarKind::integer) integer_domain(var, key + ".domain");
      f_.symbols.emplace_back(name);
      scope_.allowed[name] = f_.symbols.back();
      index_[name] = static_cast<int>(f_.variables.size());
      f_.variables.push_back(std::move(var));
    }
  }

  void integer_domain(const Variable& v, const std::string& key) {
    if (!v.bounded()) return;
    numeric lo = v.lo.value, hi = v.hi.value;
    // The integers of the domain: ceil(lo) .. floor(hi), ends excluded where open.
    numeric first = -GiNaC::iquo(-lo.numer(), lo.denom());
    if (first < lo) first += 1;
    if (v.lo.open && first == lo) first += 1;
    numeric last = GiNaC::iquo(hi.numer(), hi.denom());
    if (last > hi) last -= 1;
    if (v.hi.open && last == hi) last -= 1;
    if (first > last) r_.fail(v.line, key, "holds no integer");
  }

  Expression expression(std::string_view text, long line, long column, const std::string& key) {
    Expression e;
    symbolic::GrammarScope scope = scope_;
    scope.claim_functions = true;
    scope.known_names = "a variable or a parameter of the file";
    try {
      symbolic::ParsedExpression p = symbolic::parse_expression(trim(text), scope);
      e.value = p.value;
      e.text = std::move(p.text);
    } catch (const symbolic::GrammarError& g) {
      std::size_t lead = 0;
      while (lead < text.size() && text[lead] == ' ') ++lead;
      const long col = column + static_cast<long>(lead) + g.column;
      r_.fail_at(line, col, key, std::string(g.what()));
    }
    if (has_named_constant(e.value)) {
      r_.fail(line, key,
              "evaluates to a constant such as Pi (atan(1) = Pi/4), which ppfxt does not enclose: "
              "state the claim without it");
    }
    e.tree = symbolic::expr_tree(e.value, index_);
    return e;
  }

  void claim(const toml::table& t) {
    const long line = line_of(t);
    Claim c;
    c.line = line;
    for (const auto& [k, v] : t) {
      static const std::set<std::string> kKeys{"id",       "source", "statement", "inequality",
                                               "identity", "sup",    "inf",       "constant"};
      if (!kKeys.count(std::string(k.str()))) {
        r_.fail(static_cast<long>(k.source().begin.line), "claim." + printable(k.str(), 40),
                "unknown key (id, source, statement, inequality, identity, sup, inf, constant)");
      }
    }
    c.id = r_.string(t, "id", "claim", line);
    const bool id_ok = !c.id.empty() && c.id.size() <= kMaxLabelLength &&
                       std::all_of(c.id.begin(), c.id.end(), [](char ch) {
                         return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' ||
                                ch == '.' || ch == '-';
                       });
    if (!id_ok) {
      r_.fail(line_of(*t.get("id")), "claim.id",
              quote_text(c.id, 60) + " is not an id (letters, digits, '_', '.', '-'; at most " +
                  std::to_string(kMaxLabelLength) + " characters)");
    }
    if (!ids_.insert(c.id).second) {
      r_.fail(line_of(*t.get("id")), "claim.id", quote_text(c.id, 60) + " is used twice");
    }
    const std::string key = "claim " + c.id;
    c.source = r_.string(t, "source", key, line);
    auto label = [&](std::string& s, const char* what) {
      for (const char ch : s) {
        if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) {
          r_.fail(line_of(*t.get(what)), key + "." + what, "holds a control character");
        }
      }
      if (s.size() > kMaxLabelLength) {
        r_.fail(line_of(*t.get(what)), key + "." + what,
                "longer than " + std::to_string(kMaxLabelLength) + " characters");
      }
    };
    label(c.source, "source");
    if (t.get("statement")) {
      c.statement = r_.string(t, "statement", key, line);
      label(c.statement, "statement");
    }
    int kinds = 0;
    for (const char* k : {"inequality", "identity", "sup", "inf"}) kinds += t.get(k) ? 1 : 0;
    if (kinds != 1) {
      r_.fail(line, key, "needs exactly one of inequality, identity, sup, inf");
    }
    const bool question = t.get("sup") || t.get("inf");
    if (question != (t.get("constant") != nullptr)) {
      r_.fail(line, key,
              question ? "a sup or inf claim needs its printed constant"
                       : "constant belongs to a sup or inf claim");
    }
    if (t.get("inequality") || t.get("identity")) {
      const bool ineq = t.get("inequality") != nullptr;
      const char* k = ineq ? "inequality" : "identity";
      const toml::node& n = *t.get(k);
      const std::string s = r_.string(t, k, key, line);
      const std::string ek = key + "." + k;
      std::vector<Piece> pieces;
      std::vector<std::string> ops;
      split_chain(r_, s, line_of(n), column_of(n), ek, pieces, ops);
      c.kind = ineq ? ClaimKind::inequality : ClaimKind::identity;
      if (ineq) {
        if (ops.empty()) r_.fail(line_of(n), ek, "has no comparison (<=, <, >=, >)");
        if (std::count(ops.begin(), ops.end(), "==") > 0) {
          r_.fail(line_of(n), ek, "== belongs to an identity, not an inequality");
        }
        const bool up = ops[0][0] == '<';
        for (const auto& op : ops) {
          if ((op[0] == '<') != up) r_.fail(line_of(n), ek, "a chain mixes < and >");
        }
        if (!up) std::reverse(pieces.begin(), pieces.end()), std::reverse(ops.begin(), ops.end());
        for (const auto& op : ops)
          c.relations.push_back(op.size() == 2 ? Relation::le : Relation::lt);
      } else if (ops.size() != 1 || ops[0] != "==") {
        r_.fail(line_of(n), ek, "an identity is one equation lhs == rhs");
      }
      for (const Piece& p : pieces) {
        c.terms.push_back(
            expression(p.text, line_of(n), column_of(n) + static_cast<long>(p.offset), ek));
      }
    } else {
      const bool sup = t.get("sup") != nullptr;
      const char* k = sup ? "sup" : "inf";
      c.kind = sup ? ClaimKind::sup : ClaimKind::inf;
      const toml::node& n = *t.get(k);
      const std::string s = r_.string(t, k, key, line);
      c.terms.push_back(expression(s, line_of(n), column_of(n), key + "." + k));
      const toml::node& cn = *t.get("constant");
      c.constant = exact_value(r_, cn, key + ".constant", &c.constant_unit);
      c.constant_text =
          cn.value_exact<std::string>() ? *cn.value_exact<std::string>() : text_of(c.constant);
    }
    if (c.statement.empty()) c.statement = statement_of(c);
    f_.claims.push_back(std::move(c));
  }

  static std::string statement_of(const Claim& c) {
    switch (c.kind) {
      case ClaimKind::inequality: {
        std::string s = c.terms[0].text;
        for (std::size_t i = 0; i < c.relations.size(); ++i) {
          s += (c.relations[i] == Relation::le ? " <= " : " < ") + c.terms[i + 1].text;
        }
        return s;
      }
      case ClaimKind::identity:
        return c.terms[0].text + " == " + c.terms[1].text;
      case ClaimKind::sup:
        return "sup " + c.terms[0].text + " = " + c.constant_text;
      case ClaimKind::inf:
        return "inf " + c.terms[0].text + " = " + c.constant_text;
    }
    return {};
  }

  Reader r_;
  ClaimFile f_;
  symbolic::GrammarScope scope_;
  std::map<std::string, int> index_;
  std::set<std::string> names_, ids_;
};

}  // namespace

std::string domain_text(const Variable& v) {
  std::string s = v.lo.open ? "(" : "[";
  s += v.lo.infinite ? "-inf" : text_of(v.lo.value);
  s += ", ";
  s += v.hi.infinite ? "inf" : text_of(v.hi.value);
  s += v.hi.open ? ")" : "]";
  return s;
}

ClaimFile parse_claim_file(const std::string& text, const std::string& source) {
  return FileParser(source).run(text);
}

ClaimFile read_claim_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ClaimFileError(printable(path, 4096) + ": cannot read the claim file");
  std::string text(kMaxClaimFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ClaimFileError(printable(path, 4096) + ": cannot read the claim file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return parse_claim_file(text, path);
}

}  // namespace ppfxt::claim_files
