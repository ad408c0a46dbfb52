// symbolic/derivation.hpp: the overflow-free PF form used by the generated code equals the
// template of lemmas/performance_function.hpp (and so does its t-derivative), symbolically; the
// two-layer chain rule equals the direct derivative of the full composition.
#include "symbolic/derivation.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ppfxt::symbolic {
namespace {

using GiNaC::ex;
using lemmas::PfSide, lemmas::PfVariant, lemmas::UbfVariant;

TEST(Derivation, StableFormEqualsTemplateForEveryPf) {
  for (PfVariant v : all_pf_variants()) {
    for (PfSide side : {PfSide::lower, PfSide::upper}) {
      for (bool as_printed : {false, true}) {
        EXPECT_TRUE(pf_stable_residual(v, side, as_printed).is_zero())
            << lemmas::pf_name(v) << " residual " << pf_stable_residual(v, side, as_printed);
        EXPECT_TRUE(pf_stable_residual(v, side, as_printed, true).is_zero())
            << lemmas::pf_name(v) << " d/dt residual "
            << pf_stable_residual(v, side, as_printed, true);
      }
    }
  }
}

TEST(Derivation, ResidualCatchesAWrongForm) {
  // The checker must fail on forms that differ: sech against csch, and a derivative off by 1%.
  const ex wrong = pf_identity_residual(pf_stable(PfVariant::sech, PfSide::lower, false),
                                        pf_template(PfVariant::csch, PfSide::lower, false),
                                        PfVariant::sech, PfSide::lower, false);
  EXPECT_FALSE(wrong.is_zero());
  const auto& s = syms();
  const ex off = pf_identity_residual(
      pf_stable_dt(PfVariant::coth, PfSide::upper, false) * GiNaC::numeric(101, 100),
      pf_template(PfVariant::coth, PfSide::upper, false).diff(s.t), PfVariant::coth, PfSide::upper,
      false);
  EXPECT_FALSE(off.is_zero());
}

TEST(Derivation, ChainRuleEqualsDirectDerivative) {
  const auto& s = syms();
  for (UbfVariant u : all_ubf_variants()) {
    for (PfVariant v : all_pf_variants()) {
      const FullEta f = full_eta(u, v, false);
      const UbfLayer l = ubf_layer(u);
      const GiNaC::exmap m{
          {s.sl, s.e1 - f.Kl}, {s.su, f.Ku - s.e1}, {s.dKl, f.dKl}, {s.dKu, f.dKu}};
      EXPECT_TRUE(GiNaC::normal(l.z1.subs(m) - f.z1).is_zero());
      EXPECT_TRUE(GiNaC::normal(l.eta1.subs(m) - f.eta1).is_zero());
      EXPECT_TRUE(GiNaC::normal(l.eta2.subs(m) - f.eta2).is_zero())
          << lemmas::ubf_name(u) << " " << lemmas::pf_name(v);
    }
  }
}

// pf_time_derivative's two paths, each against the known derivative and the plain rule.
TEST(Derivation, TimeDerivativeTakesTheChainRuleThroughOneRatioOnly) {
  const auto& s = syms();
  const ex x = s.a_l * s.t / s.tau;
  // dK/dt minus the expected derivative at t = 3/10, Ts = 6/5 (tau = 9/10), a = 1, 2, b = 1/2,
  // to GiNaC's default 17 digits at least (the exponentials do not combine symbolically).
  auto residual = [&](const ex& K, const ex& expected) {
    const ex dt = pf_time_derivative(K, s.t, s.tau, s.Ts);
    const GiNaC::exmap at{{s.t, GiNaC::numeric(3, 10)},
                          {s.tau, GiNaC::numeric(9, 10)},
                          {s.Ts, GiNaC::numeric(6, 5)},
                          {s.a_l, 1},
                          {s.a_u, 2},
                          {s.b_l, GiNaC::numeric(1, 2)}};
    const ex d = GiNaC::evalf((dt - expected).subs(at));
    return GiNaC::is_a<GiNaC::numeric>(d) && GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(d)) < 1e-14;
  };
  // One ratio (twice, with rational factors): d/dt exp(-x) / (1 + exp(-2x - 2b)) with
  // x' = a Ts / tau^2, printed as a single product with that factor.
  const ex g = GiNaC::exp(-x) / (1 + GiNaC::exp(-2 * x - 2 * s.b_l));
  const ex dg_dx =
      -GiNaC::exp(-x) / (1 + GiNaC::exp(-2 * x - 2 * s.b_l)) +
      2 * GiNaC::exp(-3 * x - 2 * s.b_l) / GiNaC::pow(1 + GiNaC::exp(-2 * x - 2 * s.b_l), 2);
  const ex xdot = s.a_l * s.Ts / GiNaC::pow(s.tau, 2);
  EXPECT_TRUE(residual(g, dg_dx * xdot));
  const ex chain = pf_time_derivative(g, s.t, s.tau, s.Ts);
  EXPECT_TRUE(GiNaC::is_a<GiNaC::mul>(chain)) << chain;
  EXPECT_TRUE(chain.has(s.Ts)) << chain;
  // The same value is what the plain rule gives, and a 1 % error is caught.
  EXPECT_TRUE(residual(g, g.diff(s.t) - g.diff(s.tau)));
  EXPECT_FALSE(residual(g, dg_dx * xdot * GiNaC::numeric(101, 100)));
  // t outside the ratio, two ratios, no t at all: the plain rule, the same expression.
  for (const ex& K : {g + s.t, g * GiNaC::exp(-s.a_u * s.t / s.tau),
                      s.tau / s.Ts * GiNaC::exp(1 - s.Ts / s.tau)}) {
    EXPECT_TRUE(pf_time_derivative(K, s.t, s.tau, s.Ts).is_equal(K.diff(s.t) - K.diff(s.tau))) << K;
  }
}

// Where K has expm1(w) (csch, coth: w = -2x - 2b), dK/dt is one product without exp(w): coth's
// is 2 A e^-2x expm1(-2b) / expm1(w)^2 x', csch's has the factor expm1(w) + 2. sech's K has
// exp(w) itself, and its dK/dt is the sum of the product rule.
TEST(Derivation, TimeDerivativeNeedsNoExpBesideExpm1) {
  const auto& s = syms();
  const ex w = -2 * s.a_l * s.t / s.tau - 2 * s.b_l;
  for (PfVariant v : {PfVariant::csch, PfVariant::coth}) {
    const ex dk = pf_stable_dt(v, PfSide::lower, false);
    EXPECT_FALSE(dk.has(GiNaC::exp(w))) << dk;
    EXPECT_TRUE(dk.has(expm1_fn(w))) << dk;
    EXPECT_TRUE(GiNaC::is_a<GiNaC::mul>(dk)) << dk;
  }
  const ex coth = pf_stable_dt(PfVariant::coth, PfSide::lower, false);
  EXPECT_TRUE(coth.has(GiNaC::pow(expm1_fn(w), -2))) << coth;
  const ex sech = pf_stable_dt(PfVariant::sech, PfSide::lower, false);
  EXPECT_TRUE(sech.has(GiNaC::exp(w))) << sech;
}

TEST(Derivation, ExactDoubleIsExact) {
  EXPECT_EQ(exact(0.5), GiNaC::numeric(1, 2));
  EXPECT_EQ(exact(-3.0), GiNaC::numeric(-3));
  EXPECT_EQ(exact(0.1).to_double(), 0.1);
  EXPECT_NE(exact(0.1), GiNaC::numeric(1, 10));  // 0.1 is not a double
}

TEST(Derivation, DkCoefficientsAreMinusDzDslAndDzDsu) {
  const auto& s = syms();
  for (lemmas::UbfVariant u :
       {lemmas::UbfVariant::ubf29, lemmas::UbfVariant::ubf30, lemmas::UbfVariant::ppc}) {
    const ex z1 = ubf_layer(u).z1;
    const DkCoefficients c = dk_coefficients(ubf_layer(u).eta2);
    EXPECT_TRUE((c.l + z1.diff(s.sl)).expand().is_zero()) << c.l;
    EXPECT_TRUE((c.u - z1.diff(s.su)).expand().is_zero()) << c.u;
  }
  // Not linear in dK/dt: refused.
  EXPECT_THROW(dk_coefficients(s.dKl * s.dKl + s.dKu), std::logic_error);
  EXPECT_THROW(dk_coefficients(s.dKl * s.dKu), std::logic_error);
  EXPECT_THROW(dk_coefficients(s.dKl + 1), std::logic_error);
}

}  // namespace
}  // namespace ppfxt::symbolic
