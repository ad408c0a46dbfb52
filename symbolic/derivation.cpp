#include "symbolic/derivation.hpp"

#include <cmath>
#include <stdexcept>

namespace ppfxt::symbolic {

using GiNaC::ex;
using GiNaC::numeric;
using lemmas::PfSide;
using lemmas::PfVariant;
using lemmas::UbfVariant;

static ex expm1_evalf(const ex& x) {
  if (!GiNaC::is_a<numeric>(x)) return expm1_fn(x).hold();
  const numeric v = GiNaC::ex_to<numeric>(x);
  // exp(x) - 1 cancels every digit once |x| < 10^-Digits: below 1/2 sum the series
  // x + x^2/2! + ..., whose terms fall by at least half each (stop under 10^-(Digits + 5) |x|).
  if (!(GiNaC::abs(v) < numeric(1, 2))) return GiNaC::exp(v) - 1;
  const numeric stop =
      GiNaC::abs(v) * GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -(GiNaC::Digits + 5)).evalf());
  numeric term = GiNaC::ex_to<numeric>(v.evalf()), sum = term;
  for (long k = 2; GiNaC::abs(term) > stop; ++k) {
    term = term * v / k;
    sum += term;
  }
  return sum;
}
static ex expm1_eval(const ex& x) {
  if (x.is_zero()) return 0;
  return expm1_fn(x).hold();
}
static ex expm1_deriv(const ex& x, unsigned /*diff_param*/) { return GiNaC::exp(x); }

REGISTER_FUNCTION(expm1_fn, eval_func(expm1_eval)
                                .evalf_func(expm1_evalf)
                                .derivative_func(expm1_deriv)
                                .set_name("expm1_fn", "expm1"))

lemmas::PfParams<ex> Symbols::pf_params() const {
  return lemmas::pf_convert<lemmas::PfParams<ex>>(*this);
}
lemmas::UbfParams<ex> Symbols::ubf_params() const {
  return lemmas::ubf_convert<lemmas::UbfParams<ex>>(*this);
}

const Symbols& syms() {
  static const Symbols s;
  return s;
}

const std::vector<PfVariant>& all_pf_variants() {
  static const std::vector<PfVariant> v{PfVariant::exp, PfVariant::sech, PfVariant::csch,
                                        PfVariant::coth};
  return v;
}
const std::vector<UbfVariant>& all_ubf_variants() {
  static const std::vector<UbfVariant> v{UbfVariant::ubf29, UbfVariant::ubf30, UbfVariant::ppc};
  return v;
}

ex pf_template(PfVariant v, PfSide side, bool as_printed) {
  const auto& s = syms();
  return lemmas::pf_pre<ex>(v, side, s.t, s.pf_params(), as_printed);
}

namespace {
struct SideParams {
  ex A, Kinf, a, b_shape, b_const;
};

SideParams side_params(PfVariant v, PfSide side, bool as_printed) {
  const auto& s = syms();
  if (side == PfSide::lower) return {s.e0 - s.delta_l + s.einf_l, -s.einf_l, s.a_l, s.b_l, s.b_l};
  const bool misprint = as_printed && v == PfVariant::coth;
  return {s.e0 + s.delta_u - s.einf_u, s.einf_u, misprint ? s.a_l : s.a_u, misprint ? s.b_l : s.b_u,
          s.b_u};
}

// The normalised shape g (g(0) = 1 except in the as-printed (28)) with x = a t / tau >= 0 and
// b > 0: only exp of non-positive arguments and expm1 of negative ones appear.
ex stable_shape(PfVariant v, const ex& x, const ex& b_shape, const ex& b_const) {
  const auto& s = syms();
  switch (v) {
    case PfVariant::exp:
      return s.tau / s.Ts * GiNaC::exp(1 - s.Ts / s.tau);
    case PfVariant::sech:  // sech(x+b)/sech(b) = e^-x (1 + e^-2b) / (1 + e^-2(x+b))
      return GiNaC::exp(-x - b_shape + b_const) * (1 + GiNaC::exp(-2 * b_const)) /
             (1 + GiNaC::exp(-2 * x - 2 * b_shape));
    case PfVariant::csch:  // csch(x+b)/csch(b) = e^-x expm1(-2b) / expm1(-2(x+b))
      return GiNaC::exp(-x - b_shape + b_const) * expm1_fn(-2 * b_const) /
             expm1_fn(-2 * x - 2 * b_shape);
    case PfVariant::coth:  // (coth(x+b)-1)/(coth(b)-1) = e^-2x expm1(-2b) / expm1(-2(x+b))
      return GiNaC::exp(-2 * x - 2 * b_shape + 2 * b_const) * expm1_fn(-2 * b_const) /
             expm1_fn(-2 * x - 2 * b_shape);
  }
  throw std::invalid_argument("unknown PF variant");
}
}  // namespace

ex pf_stable(PfVariant v, PfSide side, bool as_printed) {
  const auto& s = syms();
  const SideParams p = side_params(v, side, as_printed);
  const ex x = p.a * s.t / s.tau;
  return p.A * stable_shape(v, x, p.b_shape, p.b_const) + p.Kinf;
}

ex pf_stable_dt(PfVariant v, PfSide side, bool as_printed) {
  const auto& s = syms();
  return pf_time_derivative(pf_stable(v, side, as_printed), s.t, s.tau, s.Ts);
}

namespace {
// Replaces every product q t / tau (q free of t and tau) by (q / c) X, where c is q without its
// rational factor; fails (ok = false) when two products have different c.
struct RatioToSymbol : GiNaC::map_function {
  const GiNaC::symbol &t, &tau;
  const GiNaC::ex X;
  GiNaC::ex c;
  bool found = false, ok = true;
  RatioToSymbol(const GiNaC::symbol& t_, const GiNaC::symbol& tau_, const GiNaC::ex& X_)
      : t(t_), tau(tau_), X(X_) {}
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::mul>(e) && e.has(t)) {
      const ex q = e * tau / t;
      if (!q.has(t) && !q.has(tau)) {
        numeric k = 1;
        ex rest = 1;
        if (GiNaC::is_a<numeric>(q)) {
          k = GiNaC::ex_to<numeric>(q);
        } else if (!GiNaC::is_a<GiNaC::mul>(q)) {
          rest = q;
        } else {
          for (std::size_t i = 0; i < q.nops(); ++i) {
            if (GiNaC::is_a<numeric>(q.op(i))) {
              k *= GiNaC::ex_to<numeric>(q.op(i));
            } else {
              rest *= q.op(i);
            }
          }
        }
        if (found && !rest.is_equal(c)) ok = false;
        found = true;
        c = rest;
        return k * X;
      }
    }
    return e.map(*this);
  }
};

// dK/dx with exp(w) = expm1(w) + 1 wherever K has expm1(w), the common factors of the sum taken
// out and the sum that remains reduced: the terms then cancel exactly, symbolically (coth's
// d/dx e^-2x expm1(-2b)/expm1(w) with w = -2x - 2b is 2 e^-2x expm1(-2b)/expm1(w)^2, csch's has
// expm1(w) + 2), so dK/dt needs no exp(w) beside K's expm1(w) and loses no digits to the
// cancellation of its terms near Ts.
ex reduce_by_expm1(const ex& K, const ex& dk) {
  GiNaC::exset found;
  K.find(expm1_fn(GiNaC::wild()), found);
  GiNaC::exmap to_expm1;
  for (const ex& e : found) to_expm1[GiNaC::exp(e.op(0))] = e + 1;
  if (to_expm1.empty()) return dk;
  const ex with = dk.subs(to_expm1);
  if (with.is_equal(dk)) return dk;
  const ex common = GiNaC::collect_common_factors(with);
  if (!GiNaC::is_a<GiNaC::mul>(common)) return common;
  ex out = 1;
  for (std::size_t i = 0; i < common.nops(); ++i) {
    const ex f = common.op(i);
    out *= GiNaC::is_a<GiNaC::add>(f) && f.has(expm1_fn(GiNaC::wild())) ? GiNaC::normal(f) : f;
  }
  return out;
}
}  // namespace

ex pf_time_derivative(const ex& K, const GiNaC::symbol& t, const GiNaC::symbol& tau, const ex& Ts) {
  const GiNaC::realsymbol X("x");
  RatioToSymbol to_x(t, tau, X);
  const ex k_of_x = to_x(K);
  if (!to_x.found || !to_x.ok || k_of_x.has(t) || k_of_x.has(tau)) return K.diff(t) - K.diff(tau);
  return reduce_by_expm1(k_of_x, k_of_x.diff(X)).subs(X == to_x.c * t / tau) *
         (to_x.c * Ts / GiNaC::pow(tau, 2));
}

namespace {
// Writes exp(sum_i c_i X_i) (integer c_i over the atoms X_i) as prod E_i^c_i; fails otherwise.
using namespace GiNaC;
struct ExpToMonomial : GiNaC::map_function {
  std::vector<ex> atoms, bases;
  ex operator()(const ex& e) override {
    if (is_ex_the_function(e, exp)) {
      const ex arg = e.op(0).expand();
      ex rest = arg, mono = 1;
      for (std::size_t i = 0; i < atoms.size(); ++i) {
        const ex c = arg.coeff(atoms[i], 1);
        if (!GiNaC::is_a<numeric>(c) || !GiNaC::ex_to<numeric>(c).is_integer()) return e;
        rest -= c * atoms[i];
        mono *= GiNaC::pow(bases[i], c);
      }
      rest = rest.expand();
      return mono * GiNaC::exp(rest);
    }
    if (is_ex_the_function(e, cosh))
      return ((*this)(GiNaC::exp(e.op(0))) + (*this)(GiNaC::exp(-e.op(0)))) / 2;
    if (is_ex_the_function(e, sinh))
      return ((*this)(GiNaC::exp(e.op(0))) - (*this)(GiNaC::exp(-e.op(0)))) / 2;
    if (is_ex_the_function(e, expm1_fn)) return (*this)(GiNaC::exp(e.op(0))) - 1;
    return e.map(*this);
  }
};
}  // namespace

ex exp_to_monomials(const ex& e, const std::vector<ex>& atoms, const std::vector<ex>& bases) {
  ExpToMonomial f;
  f.atoms = atoms;
  f.bases = bases;
  return f(e);
}

ex pf_stable_residual(PfVariant v, PfSide side, bool as_printed, bool derivative) {
  const auto& s = syms();
  const ex tmpl = pf_template(v, side, as_printed);
  return pf_identity_residual(
      derivative ? pf_stable_dt(v, side, as_printed) : pf_stable(v, side, as_printed),
      derivative ? tmpl.diff(s.t) : tmpl, v, side, as_printed);
}

ex pf_identity_residual(const ex& lhs, const ex& rhs, PfVariant v, PfSide side, bool as_printed) {
  const auto& s = syms();
  const SideParams p = side_params(v, side, as_printed);
  ex diff = (lhs - rhs).subs(s.tau == s.Ts - s.t);
  if (v == PfVariant::exp) return GiNaC::normal(diff);
  // Replace a by X (Ts - t)/t, so that a t/(Ts - t) = X exactly; then exponentials become
  // monomials in exp(X), exp(b_shape), exp(b_const).
  GiNaC::realsymbol X("X"), EX("EX"), EB("EB"), EC("EC");
  diff = diff.subs(p.a == X * (s.Ts - s.t) / s.t);
  ExpToMonomial f;
  f.atoms = {X, p.b_shape};
  f.bases = {EX, EB};
  if (!p.b_const.is_equal(p.b_shape)) {
    f.atoms.push_back(p.b_const);
    f.bases.push_back(EC);
  }
  return GiNaC::normal(f(diff));
}

UbfLayer ubf_layer(UbfVariant v) {
  const auto& s = syms();
  const ex z1 = lemmas::ubf_z1<ex>(v, s.e1, s.sl, s.su, s.ubf_params());
  const ex dsl = z1.diff(s.sl), dsu = z1.diff(s.su);
  return {z1, z1.diff(s.e1) + dsl - dsu, -dsl * s.dKl + dsu * s.dKu};
}

DkCoefficients dk_coefficients(const ex& eta2) {
  const auto& s = syms();
  const ex e = eta2.expand();
  DkCoefficients c{e.coeff(s.dKl), e.coeff(s.dKu)};
  if (c.l.has(s.dKl) || c.l.has(s.dKu) || c.u.has(s.dKl) || c.u.has(s.dKu) ||
      !(e - c.l * s.dKl - c.u * s.dKu).expand().is_zero()) {
    throw std::logic_error("dk_coefficients: eta2 is not linear in dK_l/dt, dK_u/dt");
  }
  return c;
}

FullEta full_eta(UbfVariant u, PfVariant v, bool as_printed) {
  const auto& s = syms();
  const ex Kl = pf_template(v, PfSide::lower, as_printed);
  const ex Ku = pf_template(v, PfSide::upper, as_printed);
  const ex z1 = lemmas::ubf_z1<ex>(u, s.e1, s.e1 - Kl, Ku - s.e1, s.ubf_params());
  return {z1, z1.diff(s.e1), z1.diff(s.t), Kl, Ku, Kl.diff(s.t), Ku.diff(s.t)};
}

numeric exact(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("exact: non-finite double");
  if (x == 0) return 0;
  int e = 0;
  const double f = std::frexp(x, &e);  // x = f 2^e, 0.5 <= |f| < 1
  const long mant = static_cast<long>(std::ldexp(f, 53));
  return numeric(mant) * GiNaC::ex_to<numeric>(GiNaC::pow(numeric(2), e - 53));
}

}  // namespace ppfxt::symbolic
