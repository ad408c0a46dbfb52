#include "numeric/proof/eta_ball.hpp"

#include <flint/fmpq.h>
#include <flint/fmpz.h>

#include <cfloat>
#include <cstddef>
#include <ios>
#include <stdexcept>
#include <string>

#include "numeric/proof/ball.hpp"
#include "numeric/proof/decimal_digits.hpp"
#include "numeric/proof/dual_ball.hpp"

namespace ppfxt::numeric {

namespace {

using boost::multiprecision::cpp_int;
using boost::multiprecision::cpp_rational;
using detail::DualBall;
using lemmas::PfSide;
using lemmas::UbfVariant;

/// Digits of an irrational input's decimal handed to Arb (its error, 1e-60 relative, is far
/// inside kIrrationalInputRadius).
constexpr int kIrrationalInputDigits = 60;

/// Largest exponent whose power of a rational the exact z1 = 0 test takes (c1 s_u^n = c2 s_l^m
/// raised to the common denominator of m and n): beyond it the test is skipped, and the balls
/// decide (or print a bound).
constexpr long kMaxExactPower = 64;

/// The ball of an exact rational at the current precision (rounded outward).
Ball rational_ball(const cpp_rational& q) {
  fmpq_t f;
  fmpq_init(f);
  const std::string num = numerator(q).str(), den = denominator(q).str();
  fmpz_set_str(fmpq_numref(f), num.c_str(), 10);
  fmpz_set_str(fmpq_denref(f), den.c_str(), 10);
  Ball b;
  arb_set_fmpq(b.get(), f, ball_precision());
  fmpq_clear(f);
  return b;
}

Ball input_ball(const ExactInput& x) {
  if (x.rational) return rational_ball(*x.rational);
  // Arb's parser takes "1.5e-3" but not an exponent written with '+'.
  std::string text = x.approx.str(kIrrationalInputDigits, std::ios_base::scientific);
  if (const auto plus = text.find("e+"); plus != std::string::npos) text.erase(plus + 1, 1);
  Ball b = Ball::from_string(text);
  Ball r = abs(b) * Ball(kIrrationalInputRadius);
  arb_add_error(b.get(), r.get());
  return b;
}

template <class T, class P>
P map_pf(const lemmas::PfParams<ExactInput>& in, T (*f)(const ExactInput&)) {
  P out;
  constexpr auto from = lemmas::pf_members<lemmas::PfParams<ExactInput>>();
  constexpr auto to = lemmas::pf_members<P>();
  for (std::size_t i = 0; i < from.size(); ++i) out.*to[i] = f(in.*from[i]);
  return out;
}

DualBall constant_dual(const ExactInput& x) { return DualBall(input_ball(x)); }

/// x^k for a rational and k >= 0.
cpp_rational power(const cpp_rational& x, long k) {
  cpp_rational r = 1;
  for (long i = 0; i < k; ++i) r *= x;
  return r;
}

/// True when z1 = 0 exactly is proved on the rationals s_l, s_u (both > 0); false when z1 != 0
/// is proved or nothing is decided (the balls then decide the sign).
bool z1_is_exactly_zero(UbfVariant u, const cpp_rational& e1, const cpp_rational& sl,
                        const cpp_rational& su, const lemmas::UbfParams<ExactInput>& p) {
  if (u == UbfVariant::ppc) return sl == su;  // ln(s_l/s_u)
  // (30) is e1 + (29)/2: with e1 != 0 its zero is not a rational identity.
  if (u == UbfVariant::ubf30 && e1 != 0) return false;
  if (!p.c1.rational || !p.c2.rational || !p.m.rational || !p.n.rational) return false;
  // (29) = 0  <=>  c1 s_u^n = c2 s_l^m  <=>  (c1^L s_u^(nL) = c2^L s_l^(mL)), L = lcm of the
  // denominators of m, n (both sides positive).
  const cpp_int dm = denominator(*p.m.rational), dn = denominator(*p.n.rational);
  const cpp_int L = lcm(dm, dn);
  const cpp_int mL = numerator(*p.m.rational) * (L / dm), nL = numerator(*p.n.rational) * (L / dn);
  if (L > kMaxExactPower || mL > kMaxExactPower || nL > kMaxExactPower) return false;
  const long l = static_cast<long>(L);
  return power(*p.c1.rational, l) * power(su, static_cast<long>(nL)) ==
         power(*p.c2.rational, l) * power(sl, static_cast<long>(mL));
}

/// The exact funnel edges where the PFs give them as rationals: t = 0 (K(0) = e0 - Delta and
/// e0 + Delta_bar, the normalisation of (21)-(28); the printed (28) does not pass through
/// e0 + Delta_bar) and t >= Ts (K = -e_inf, ebar_inf).
struct ExactEdges {
  std::optional<cpp_rational> lo, hi;
};

ExactEdges exact_edges(const EtaInputs& in, bool after_ts) {
  const auto& p = in.pf_params;
  ExactEdges k;
  if (after_ts) {
    if (p.einf_l.rational) k.lo = -*p.einf_l.rational;
    if (p.einf_u.rational) k.hi = *p.einf_u.rational;
    return k;
  }
  if (!in.t.rational || *in.t.rational != 0 || !p.e0.rational) return k;
  if (p.delta_l.rational) k.lo = *p.e0.rational - *p.delta_l.rational;
  const bool printed = in.as_printed && in.pf == lemmas::PfVariant::coth;
  if (p.delta_u.rational && !printed) k.hi = *p.e0.rational + *p.delta_u.rational;
  return k;
}

/// Whether t < Ts, decided on the rationals or on the balls; empty when the balls overlap.
std::optional<bool> before_ts(const EtaInputs& in) {
  const ExactInput& ts = in.pf_params.Ts;
  if (in.t.rational && ts.rational) return *in.t.rational < *ts.rational;
  const Ball t = input_ball(in.t), T = input_ball(ts);
  if (t < T) return true;
  if (t >= T) return false;
  return std::nullopt;
}

/// The values at one precision, or the status that stops the evaluation.
struct Evaluation {
  EtaBallStatus status = EtaBallStatus::ok;
  bool undecided = false;  ///< membership or branch not decided at this precision
  std::array<Ball, kEtaValueNames.size()> values;
};

Evaluation evaluate(const EtaInputs& in, std::optional<bool> pre, bool z1_zero) {
  Evaluation ev;
  if (!pre) {
    ev.undecided = true;
    ev.status = EtaBallStatus::branch_undecided;
    return ev;
  }
  const Ball e1 = input_ball(in.e1);
  DualBall Kl, Ku;  // in t: value K, derivative dK/dt
  if (*pre) {
    const auto p = map_pf<DualBall, lemmas::PfParams<DualBall>>(in.pf_params, constant_dual);
    const DualBall t(input_ball(in.t), Ball(1));
    Kl = lemmas::pf_pre(in.pf, PfSide::lower, t, p, in.as_printed);
    Ku = lemmas::pf_pre(in.pf, PfSide::upper, t, p, in.as_printed);
  } else {
    // t >= Ts: K = K_inf, constant (dK/dt = 0 exactly).
    Kl = DualBall(-input_ball(in.pf_params.einf_l));
    Ku = DualBall(input_ball(in.pf_params.einf_u));
  }
  const Ball sl = e1 - Kl.v, su = Ku.v - e1;
  if (!(sl.certainly_positive() && su.certainly_positive())) {
    if (const Ball gap = Ku.v - Kl.v; arb_is_nonpositive(gap.get())) {
      ev.status = EtaBallStatus::funnel_crossed;
    } else if (arb_is_nonpositive(sl.get()) || arb_is_nonpositive(su.get())) {
      ev.status = EtaBallStatus::outside_funnel;
    } else {
      ev.status = EtaBallStatus::edge_undecided;
      ev.undecided = true;
    }
    return ev;
  }
  lemmas::UbfParams<DualBall> u;
  constexpr auto from = lemmas::ubf_members<lemmas::UbfParams<ExactInput>>();
  constexpr auto to = lemmas::ubf_members<lemmas::UbfParams<DualBall>>();
  for (std::size_t i = 0; i < from.size(); ++i) u.*to[i] = constant_dual(in.ubf_params.*from[i]);
  // In e1 (K fixed): z1 and eta1; in t (e1 fixed): eta2 through K(t).
  const DualBall in_e1 =
      lemmas::ubf(in.ubf, DualBall(e1, Ball(1)), DualBall(Kl.v), DualBall(Ku.v), u);
  const DualBall in_t = lemmas::ubf(in.ubf, DualBall(e1, Ball(0)), Kl, Ku, u);
  Ball z1 = in_e1.v;
  if (z1_zero) {
    if (!z1.contains_zero())
      throw std::logic_error("eta_ball: z1 = 0 exactly, its ball excludes 0");
    z1 = Ball(0);
  }
  ev.values = {z1, in_e1.d, in_t.d, Kl.v, Ku.v, Kl.d, Ku.d};
  return ev;
}

/// |x| certainly above the largest double.
bool beyond_double(const Ball& x) { return abs(x) > Ball(DBL_MAX); }

}  // namespace

EtaBallResult eta_ball(const EtaInputs& in, long digits) {
  if (digits < 1 || digits > kEtaMaxDigits) {
    throw std::invalid_argument("eta_ball: digits must be in 1.." + std::to_string(kEtaMaxDigits));
  }
  EtaBallResult r;
  // Where K is exact (t = 0, t >= Ts) and e1 rational, the membership and z1 = 0 are decided
  // on the rationals.
  bool z1_zero = false;
  std::optional<bool> pre_exact;
  if (in.t.rational && in.pf_params.Ts.rational)
    pre_exact = *in.t.rational < *in.pf_params.Ts.rational;
  if (pre_exact && in.e1.rational) {
    const ExactEdges k = exact_edges(in, !*pre_exact);
    const cpp_rational& e1 = *in.e1.rational;
    if ((k.lo && e1 <= *k.lo) || (k.hi && e1 >= *k.hi)) {
      r.status = EtaBallStatus::outside_funnel;
      return r;
    }
    if (k.lo && k.hi)
      z1_zero = z1_is_exactly_zero(in.ubf, e1, e1 - *k.lo, *k.hi - e1, in.ubf_params);
  }
  std::array<std::optional<Decimal>, kEtaValueNames.size()> decided;
  Evaluation ev;
  for (long prec = kEtaStartPrecisionBits;; prec *= 2) {
    BallPrecision scope(prec);
    r.precision_bits = prec;
    ev = evaluate(in, pre_exact ? pre_exact : before_ts(in), z1_zero);
    const bool last = prec >= kEtaMaxPrecisionBits;
    if (ev.undecided && !last) continue;
    if (ev.status != EtaBallStatus::ok) {
      r.status = ev.status;
      return r;
    }
    bool all = true;
    for (std::size_t i = 0; i < ev.values.size(); ++i) {
      if (!decided[i] && ev.values[i].is_finite()) {
        decided[i] = decided_decimal(ev.values[i], digits);
      }
      all = all && decided[i].has_value();
    }
    if (all || last) break;
  }
  // At the cap: the most digits each undecided ball decides, or a bound on |x|.
  BallPrecision scope(r.precision_bits);
  for (std::size_t i = 0; i < ev.values.size(); ++i) {
    PrintedValue& out = r.values[i];
    const Ball& x = ev.values[i];
    if (!decided[i] && !x.is_finite()) {
      throw std::logic_error(std::string("eta_ball: the ball of ") + kEtaValueNames[i] +
                             " is not finite at the precision cap");
    }
    out.beyond_double = x.is_finite() && beyond_double(x);
    for (long d = digits; !decided[i] && d >= 1; --d) decided[i] = decided_decimal(x, d);
    if (decided[i]) {
      out.text = decimal_text(*decided[i]);
      out.exact_zero = decided[i]->digits == "0";
      out.digits = out.exact_zero ? digits : static_cast<long>(decided[i]->digits.size());
    } else {
      out.bound = magnitude_bound_text(x);
    }
  }
  return r;
}

}  // namespace ppfxt::numeric
