#include "symbolic/printer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace ppfxt::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

std::string c_double_literal(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  std::string s(buf);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

namespace {
std::string describe(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}
double to_double(const numeric& v, const ex& where) {
  if (!v.is_real() || !v.is_rational()) {
    throw std::invalid_argument("printer: constant is not a real rational: " + describe(where));
  }
  return v.to_double();
}
}  // namespace

CsePrinter::CsePrinter(std::map<std::string, std::string> symbol_text, std::string math_prefix,
                       std::string real_type, std::string math_suffix)
    : symbol_text_(std::move(symbol_text)),
      math_prefix_(std::move(math_prefix)),
      real_type_(std::move(real_type)),
      math_suffix_(std::move(math_suffix)) {}

void CsePrinter::set_outer_factors(const std::vector<std::string>& names) {
  outer_texts_.clear();
  for (const std::string& name : names) {
    auto it = symbol_text_.find(name);
    if (it == symbol_text_.end()) throw std::invalid_argument("printer: unmapped symbol " + name);
    outer_texts_.push_back(it->second);
  }
}

bool CsePrinter::is_outer(int id) const {
  const Node& n = nodes_[id];
  return n.kind == Kind::sym &&
         std::find(outer_texts_.begin(), outer_texts_.end(), n.text) != outer_texts_.end();
}

int CsePrinter::intern(Node n) {
  auto it = by_key_.find(n.key);
  if (it != by_key_.end()) return it->second;
  const int id = static_cast<int>(nodes_.size());
  by_key_.emplace(n.key, id);
  nodes_.push_back(std::move(n));
  return id;
}

int CsePrinter::negate(int id) {
  if (nodes_[id].kind == Kind::neg) return nodes_[id].kids[0];
  return make(Kind::neg, {id});
}

int CsePrinter::make(Kind kind, std::vector<int> kids, std::string text, long k, bool commutative) {
  // Canonical signs, so that equal values built with different term orders (GiNaC's order
  // depends on run-time hashes) print the same: a sum whose first term (by key) is negated is
  // printed as the negation of the opposite sum; signs of factors move out of products.
  if (kind == Kind::neg && nodes_[kids[0]].kind == Kind::neg) return nodes_[kids[0]].kids[0];
  bool negative = false;
  if (kind == Kind::mul || kind == Kind::div) {
    for (int& c : kids) {
      if (nodes_[c].kind == Kind::neg) {
        c = nodes_[c].kids[0];
        negative = !negative;
      }
    }
  }
  if (kind == Kind::pow_int && nodes_[kids[0]].kind == Kind::neg) {
    kids[0] = nodes_[kids[0]].kids[0];
    negative = (k % 2) != 0;
  }
  auto key_of = [&](int c) -> const std::string& {
    return nodes_[nodes_[c].kind == Kind::neg ? nodes_[c].kids[0] : c].key;
  };
  if (commutative) {
    std::sort(kids.begin(), kids.end(), [&](int a, int b) {
      const std::string &ka = key_of(a), &kb = key_of(b);
      if (ka != kb) return ka < kb;
      return nodes_[a].kind != Kind::neg && nodes_[b].kind == Kind::neg;
    });
  }
  if (kind == Kind::mul) {
    // A constant factor multiplies the product of the others as one node, so that c * a * t
    // shares a * t with the plain a * t (e.g. the 2 * a * t / tau next to a * t / tau of (22)).
    std::vector<int> consts, rest;
    for (int c : kids) (nodes_[c].kind == Kind::constant ? consts : rest).push_back(c);
    if (!consts.empty() && rest.size() >= 2) {
      consts.push_back(make(Kind::mul, std::move(rest), {}, 0, true));
      const int id = make(Kind::mul, std::move(consts), {}, 0, true);
      return negative ? make(Kind::neg, {id}) : id;
    }
    // An outer factor multiplies the product of the others (set_outer_factors).
    const auto outer = std::find_if(kids.begin(), kids.end(), [&](int c) { return is_outer(c); });
    if (consts.empty() && kids.size() >= 3 && outer != kids.end()) {
      const int o = *outer;
      kids.erase(outer);
      const int id =
          make(Kind::mul, {o, make(Kind::mul, std::move(kids), {}, 0, true)}, {}, 0, true);
      return negative ? make(Kind::neg, {id}) : id;
    }
  }
  if (kind == Kind::div && nodes_[kids[0]].kind == Kind::mul && nodes_[kids[0]].kids.size() == 2) {
    // (c * x) / d = c * (x / d) for a constant or outer factor c: shares x / d (the 2 a t / tau
    // next to a t / tau of (22); the dK_l c1 m s_l^-m / s_l next to c1 m s_l^-m / s_l).
    std::vector<int> cx = nodes_[kids[0]].kids;
    auto pulled = [&](int c) { return nodes_[c].kind == Kind::constant || is_outer(c); };
    if (pulled(cx[1]) && !pulled(cx[0])) std::swap(cx[0], cx[1]);
    if (pulled(cx[0]) && !pulled(cx[1])) {
      const int id = make(Kind::mul, {cx[0], make(Kind::div, {cx[1], kids[1]})}, {}, 0, true);
      return negative ? make(Kind::neg, {id}) : id;
    }
  }
  if (kind == Kind::add && !kids.empty() && nodes_[kids[0]].kind == Kind::neg) {
    for (int& c : kids) c = negate(c);
    negative = true;
  }
  Node n{kind, {}, std::move(text), k, std::move(kids)};
  std::string key = std::to_string(static_cast<int>(kind)) + n.text + "^" + std::to_string(k) + "(";
  for (int c : n.kids) key += nodes_[c].key + ",";
  key += ")";
  n.key = std::move(key);
  const int id = intern(std::move(n));
  return negative ? make(Kind::neg, {id}) : id;
}

int CsePrinter::constant(double v) {
  const std::string lit = c_double_literal(v);
  std::string key = "c";
  key += lit;
  Node n{Kind::constant, key, lit, 0, {}};
  return intern(std::move(n));
}

int CsePrinter::lower_power(const ex& base, const ex& expo) {
  if (GiNaC::is_a<numeric>(expo)) {
    const numeric k = GiNaC::ex_to<numeric>(expo);
    if (k.is_integer()) {
      const long kk = k.to_long();
      if (kk == 0) return constant(1.0);
      const int b = lower(base);
      const int p = kk == 1 ? b : make(Kind::pow_int, {b}, {}, std::labs(kk));
      if (kk > 0) return p;
      const int pp = kk == -1 ? b : make(Kind::pow_int, {b}, {}, -kk);
      return make(Kind::div, {constant(1.0), pp});
    }
    if (k == numeric(1, 2)) return make(Kind::sqrt, {lower(base)});
    if (k == numeric(-1, 2))
      return make(Kind::div, {constant(1.0), make(Kind::sqrt, {lower(base)})});
    return make(Kind::pow_real, {lower(base), constant(to_double(k, expo))});
  }
  // Symbolic exponent r + k (k integer): pow(base, r) * base^k shares pow(base, r).
  const ex e = expo.expand();
  if (GiNaC::is_a<GiNaC::add>(e)) {
    const ex last = e.op(e.nops() - 1);
    if (GiNaC::is_a<numeric>(last) && GiNaC::ex_to<numeric>(last).is_integer()) {
      const long kk = GiNaC::ex_to<numeric>(last).to_long();
      const int pr = make(Kind::pow_real, {lower(base), lower(e - last)});
      const int b = lower(base);
      const int bk = std::labs(kk) == 1 ? b : make(Kind::pow_int, {b}, {}, std::labs(kk));
      return kk > 0 ? make(Kind::mul, {pr, bk}, {}, 0, true) : make(Kind::div, {pr, bk});
    }
  }
  return make(Kind::pow_real, {lower(base), lower(e)});
}

int CsePrinter::lower(const ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
    auto it = symbol_text_.find(name);
    if (it == symbol_text_.end()) throw std::invalid_argument("printer: unmapped symbol " + name);
    Node n{Kind::sym, "s" + it->second, it->second, 0, {}};
    return intern(std::move(n));
  }
  if (GiNaC::is_a<numeric>(e)) {
    const double v = to_double(GiNaC::ex_to<numeric>(e), e);
    if (v < 0) return negate(constant(-v));
    return constant(v);
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    std::vector<int> kids;
    for (std::size_t i = 0; i < e.nops(); ++i) kids.push_back(lower(e.op(i)));
    return make(Kind::add, std::move(kids), {}, 0, true);
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    const ex last = e.op(e.nops() - 1);
    if (GiNaC::is_a<numeric>(last) && GiNaC::ex_to<numeric>(last).is_negative()) {
      return negate(lower(-e));
    }
    std::vector<int> num, den;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const ex f = e.op(i);
      if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<numeric>(f.op(1)) &&
          GiNaC::ex_to<numeric>(f.op(1)).is_integer() && GiNaC::is_a<GiNaC::power>(f.op(0)) &&
          !GiNaC::is_a<numeric>(f.op(0).op(1))) {
        // (x^r)^k with symbolic r, integer k: x^(r k), one pow(x, -r) instead of a division
        // by pow(x, r) (bases are positive where the kernels are evaluated: s_l, s_u > 0).
        num.push_back(lower_power(f.op(0).op(0), f.op(0).op(1) * f.op(1)));
      } else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<numeric>(f.op(1)) &&
                 GiNaC::ex_to<numeric>(f.op(1)).is_negative()) {
        den.push_back(lower_power(f.op(0), -f.op(1)));
      } else {
        num.push_back(lower(f));
      }
    }
    const int n = num.empty()       ? constant(1.0)
                  : num.size() == 1 ? num[0]
                                    : make(Kind::mul, std::move(num), {}, 0, true);
    if (den.empty()) return n;
    const int d = den.size() == 1 ? den[0] : make(Kind::mul, std::move(den), {}, 0, true);
    return make(Kind::div, {n, d});
  }
  if (GiNaC::is_a<GiNaC::power>(e)) return lower_power(e.op(0), e.op(1));
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    std::string c;
    if (name == "exp" || name == "log" || name == "cosh" || name == "sinh" || name == "tanh") {
      c = name;
    } else if (name == "expm1_fn") {
      c = "expm1";
    } else {
      throw std::invalid_argument("printer: unsupported function " + describe(e));
    }
    return make(Kind::func, {lower(e.op(0))}, c);
  }
  throw std::invalid_argument("printer: unsupported expression " + describe(e));
}

void CsePrinter::set_function_text(const std::string& name, std::string text) {
  function_text_[name] = std::move(text);
}

void CsePrinter::add_output(std::string lhs, const ex& e) {
  outputs_.emplace_back(std::move(lhs), lower(e));
}

std::size_t CsePrinter::inner_nodes() const {
  return static_cast<std::size_t>(std::count_if(nodes_.begin(), nodes_.end(), [](const Node& n) {
    return n.kind != Kind::sym && n.kind != Kind::constant && n.kind != Kind::neg;
  }));
}

std::string CsePrinter::leaf_or_temp(int id, const std::vector<int>& temp) const {
  const Node& n = nodes_[id];
  if (n.kind == Kind::sym) return n.text;
  if (n.kind == Kind::constant) return n.text;
  std::string s;
  if (n.kind == Kind::neg) {
    s = "(-";
    s += leaf_or_temp(n.kids[0], temp);
    s += ")";
    return s;
  }
  s = "v";
  s += std::to_string(temp[id]);
  return s;
}

std::string CsePrinter::node_expr(int id, const std::vector<int>& temp) const {
  const Node& n = nodes_[id];
  auto kid = [&](std::size_t i) { return leaf_or_temp(n.kids[i], temp); };
  std::string s;
  switch (n.kind) {
    case Kind::sym:
    case Kind::constant:
      return n.text;
    case Kind::add:
      for (std::size_t i = 0; i < n.kids.size(); ++i) {
        const Node& c = nodes_[n.kids[i]];
        if (c.kind == Kind::neg) {
          s += (i == 0 ? "-" : " - ");
          s += leaf_or_temp(c.kids[0], temp);
        } else {
          s += (i == 0 ? "" : " + ");
          s += kid(i);
        }
      }
      return s;
    case Kind::mul:
      for (std::size_t i = 0; i < n.kids.size(); ++i) {
        s += (i == 0 ? "" : " * ");
        s += kid(i);
      }
      return s;
    case Kind::div:
      return kid(0) + " / " + kid(1);
    case Kind::neg:
      return "-" + kid(0);
    case Kind::pow_int:
      if (n.k <= kMaxChain) {
        for (long i = 0; i < n.k; ++i) {
          s += (i == 0 ? "" : " * ");
          s += kid(0);
        }
        return s;
      }
      return math_prefix_ + "pow" + math_suffix_ + "(" + kid(0) + ", " + std::to_string(n.k) +
             ".0)";
    case Kind::pow_real:
      return math_prefix_ + "pow" + math_suffix_ + "(" + kid(0) + ", " + kid(1) + ")";
    case Kind::sqrt:
      return math_prefix_ + "sqrt" + math_suffix_ + "(" + kid(0) + ")";
    case Kind::func: {
      const auto it = function_text_.find(n.text);
      if (it != function_text_.end()) return it->second + "(" + kid(0) + ")";
      return math_prefix_ + n.text + math_suffix_ + "(" + kid(0) + ")";
    }
  }
  return s;
}

std::string CsePrinter::str(const std::string& indent) const {
  // Deterministic post-order from the outputs, children in their canonical order.
  std::vector<int> temp(nodes_.size(), -1), order;
  std::vector<char> state(nodes_.size(), 0);
  std::vector<std::pair<int, std::size_t>> stack;
  for (const auto& out : outputs_) {
    stack.emplace_back(out.second, 0);
    while (!stack.empty()) {
      auto& [id, next] = stack.back();
      if (state[id] == 2) {
        stack.pop_back();
        continue;
      }
      state[id] = 1;
      if (next < nodes_[id].kids.size()) {
        const int c = nodes_[id].kids[next++];
        if (state[c] == 0) stack.emplace_back(c, 0);
        continue;
      }
      state[id] = 2;
      const Kind k = nodes_[id].kind;
      if (k != Kind::sym && k != Kind::constant && k != Kind::neg) order.push_back(id);
      stack.pop_back();
    }
  }
  // A divisor used by more than one division is inverted once: x / d prints as x * r with
  // r = 1.0 / d (emitted just before its first use; an existing 1.0 / d is that r).
  std::vector<int> divisor_uses(nodes_.size(), 0), reciprocal(nodes_.size(), -1);
  for (int id : order) {
    if (nodes_[id].kind == Kind::div) ++divisor_uses[nodes_[id].kids[1]];
  }
  std::string s;
  int next_temp = 0;
  auto emit = [&](const std::string& rhs) {
    s += indent + "const " + real_type_ + " v" + std::to_string(next_temp) + " = " + rhs + ";\n";
    return next_temp++;
  };
  for (int id : order) {
    const Node& n = nodes_[id];
    if (n.kind != Kind::div || divisor_uses[n.kids[1]] < 2) {
      const std::string rhs = node_expr(id, temp);
      temp[id] = emit(rhs);
      continue;
    }
    const int d = n.kids[1];
    if (reciprocal[d] < 0) reciprocal[d] = emit("1.0 / " + leaf_or_temp(d, temp));
    const Node& num = nodes_[n.kids[0]];
    if (num.kind == Kind::constant && num.text == "1.0") {
      temp[id] = reciprocal[d];
    } else {
      temp[id] = emit(leaf_or_temp(n.kids[0], temp) + " * v" + std::to_string(reciprocal[d]));
    }
  }
  for (const auto& [lhs, id] : outputs_) s += indent + lhs + " = " + leaf_or_temp(id, temp) + ";\n";
  return s;
}

}  // namespace ppfxt::symbolic
