#include "numeric/claims/model_trees.hpp"

#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace ppfxt::symbolic {

namespace {

using GiNaC::ex;

std::string text(const GiNaC::numeric& q) {
  std::ostringstream os;
  os << q;
  return os.str();
}
std::string text_of(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

// GiNaC's tree as a proof::ExprTree, the symbols numbered by `index`.
class TreeBuilder {
 public:
  explicit TreeBuilder(std::map<std::string, int> index) : index_(std::move(index)) {}
  proof::ExprTree build(const ex& e) {
    tree_ = {};
    tree_.root = node(e);
    return tree_;
  }

 private:
  int push(proof::ExprNode n) {
    tree_.nodes.push_back(std::move(n));
    return static_cast<int>(tree_.nodes.size()) - 1;
  }
  int node(const ex& e) {
    proof::ExprNode n;
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
      const GiNaC::numeric& v = GiNaC::ex_to<GiNaC::numeric>(e);
      if (!v.is_rational())
        throw std::logic_error("model trees: the constant " + text(v) + " is not rational");
      n.num = text(v.numer());
      n.den = text(v.denom());
      return push(n);
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      const std::string name = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
      n.op = proof::ExprOp::var;
      n.var = index_.at(name);
      return push(n);
    }
    if (GiNaC::is_a<GiNaC::add>(e)) {
      n.op = proof::ExprOp::add;
    } else if (GiNaC::is_a<GiNaC::mul>(e)) {
      n.op = proof::ExprOp::mul;
    } else if (GiNaC::is_a<GiNaC::power>(e)) {
      n.op = proof::ExprOp::pow;
    } else if (GiNaC::is_a<GiNaC::function>(e)) {
      const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
      if (f == "exp") {
        n.op = proof::ExprOp::exp;
      } else if (f == kModelExpm1) {
        n.op = proof::ExprOp::expm1;
      } else if (f == "log") {
        n.op = proof::ExprOp::log;
      } else if (f == "tanh") {
        n.op = proof::ExprOp::tanh;
      } else if (f == "cosh") {
        n.op = proof::ExprOp::cosh;
      } else if (f == "sinh") {
        n.op = proof::ExprOp::sinh;
      } else if (f == "abs") {
        n.op = proof::ExprOp::abs;
      } else if (f == "sin") {
        n.op = proof::ExprOp::sin;
      } else if (f == "cos") {
        n.op = proof::ExprOp::cos;
      } else if (f == "tan") {
        n.op = proof::ExprOp::tan;
      } else if (f == "atan") {
        n.op = proof::ExprOp::atan;
      } else if (f == "claim_min_fn") {
        n.op = proof::ExprOp::min;
      } else if (f == "claim_max_fn") {
        n.op = proof::ExprOp::max;
      } else {
        throw std::logic_error("model trees: the function '" + f + "' has no Arb enclosure");
      }
    } else {
      throw std::logic_error("model trees: cannot enclose " + text_of(e));
    }
    for (std::size_t i = 0; i < e.nops(); ++i) n.kids.push_back(node(e.op(i)));
    return push(n);
  }
  std::map<std::string, int> index_;
  proof::ExprTree tree_;
};

Ball ball_of(const GiNaC::numeric& q) {
  return Ball::from_string(text(q.numer())) / Ball::from_string(text(q.denom()));
}

// Whether every term of the expanded `e` is a product of a positive number and factors that
// are positive for every admissible value: s_l, s_u, a parameter whose value is > 0, a power of
// such a factor, exp(.) or cosh(.).
bool positive_factor(const ex& f, const Model& m) {
  if (GiNaC::is_a<GiNaC::numeric>(f)) return GiNaC::ex_to<GiNaC::numeric>(f).is_positive();
  if (GiNaC::is_a<GiNaC::symbol>(f)) {
    if (f.is_equal(m.s_l) || f.is_equal(m.s_u)) return true;
    for (std::size_t i = 0; i < m.param_syms.size(); ++i) {
      if (f.is_equal(m.param_syms[i])) return m.values[i].lo > 0;
    }
    return false;
  }
  if (GiNaC::is_a<GiNaC::power>(f)) return positive_factor(f.op(0), m);
  if (GiNaC::is_a<GiNaC::function>(f)) {
    const std::string n = GiNaC::ex_to<GiNaC::function>(f).get_name();
    return n == "exp" || n == "cosh";
  }
  if (GiNaC::is_a<GiNaC::mul>(f)) {
    for (std::size_t i = 0; i < f.nops(); ++i) {
      if (!positive_factor(f.op(i), m)) return false;
    }
    return true;
  }
  return false;
}

}  // namespace

proof::ExprTree expr_tree(const ex& e, const std::map<std::string, int>& index) {
  return TreeBuilder(index).build(e);
}

bool eta1_terms_positive(const ex& eta1, const Model& m) {
  const ex x = eta1.expand();
  if (x.is_zero()) return false;
  if (!GiNaC::is_a<GiNaC::add>(x)) return positive_factor(x, m);
  for (std::size_t i = 0; i < x.nops(); ++i) {
    if (!positive_factor(x.op(i), m)) return false;
  }
  return true;
}

numeric::AxiomModel axiom_model(const Model& m) {
  std::map<std::string, int> index;
  const int P = static_cast<int>(m.parameters.size());
  for (int i = 0; i < P; ++i) index[m.parameters[static_cast<std::size_t>(i)]] = i;
  index["t"] = P;
  index["s_l"] = P + 1;
  index["s_u"] = P + 2;
  index["e1"] = P + 3;
  TreeBuilder b(index);
  numeric::AxiomModel a;
  a.parameters = m.parameters;
  for (const auto& v : m.values) {
    a.values.push_back(v.is_range() ? Ball::hull(ball_of(v.lo), ball_of(v.hi)) : ball_of(v.lo));
    a.ranged.push_back(v.is_range() ? 1 : 0);
    a.range_lo.push_back(ball_of(v.lo));
    a.range_hi.push_back(ball_of(v.hi));
  }
  a.settling = m.settling;
  a.initial = m.initial;
  a.lower = b.build(m.lower);
  a.upper = b.build(m.upper);
  a.lower_settled = b.build(m.lower_settled);
  a.upper_settled = b.build(m.upper_settled);
  a.barrier = b.build(m.barrier);
  const ex eta1 = m.barrier.diff(m.e1) + m.barrier.diff(m.s_l) - m.barrier.diff(m.s_u);
  a.eta1 = b.build(eta1);
  for (int j = 1; j <= numeric::kMaxSettleOrder; ++j) {
    a.dlower.push_back(b.build(m.lower.diff(m.t, static_cast<unsigned>(j))));
    a.dupper.push_back(b.build(m.upper.diff(m.t, static_cast<unsigned>(j))));
    a.dlower_settled.push_back(b.build(m.lower_settled.diff(m.t, static_cast<unsigned>(j))));
    a.dupper_settled.push_back(b.build(m.upper_settled.diff(m.t, static_cast<unsigned>(j))));
  }
  // t = Ts (1 - w), written with the symbol t for w (GiNaC's subs is simultaneous): Ts - t
  // becomes Ts w exactly (GiNaC collects the sum), so Ts/(Ts - t) is 1/w, whose ball over
  // w in (0, a] is the half-line [1/a, +inf) (proof::eval_extended).
  const GiNaC::ex at_w = m.t == m.Ts() - m.Ts() * m.t;
  a.lower_w = b.build(m.lower.subs(at_w));
  a.upper_w = b.build(m.upper.subs(at_w));
  for (int j = 1; j <= numeric::kMaxSettleOrder; ++j) {
    a.dlower_w.push_back(b.build(m.lower.diff(m.t, static_cast<unsigned>(j)).subs(at_w)));
    a.dupper_w.push_back(b.build(m.upper.diff(m.t, static_cast<unsigned>(j)).subs(at_w)));
  }
  a.eta1_terms_positive = eta1_terms_positive(eta1, m);
  if (a.eta1_terms_positive) {
    std::ostringstream os;
    os << "eta1 = " << eta1.expand() << " with s_l, s_u > 0 and every parameter it reads > 0";
    a.eta1_symbolic = os.str();
  }
  return a;
}

}  // namespace ppfxt::symbolic
