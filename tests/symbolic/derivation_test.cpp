// symbolic/derivation.hpp: the overflow-free PF form used by the generated code equals the
// template of lemmas/performance_function.hpp (and so does its t-derivative), symbolically; the
// two-layer chain rule equals the direct derivative of the full composition.
#include "symbolic/derivation.hpp"

#include <gtest/gtest.h>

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

TEST(Derivation, ExactDoubleIsExact) {
  EXPECT_EQ(exact(0.5), GiNaC::numeric(1, 2));
  EXPECT_EQ(exact(-3.0), GiNaC::numeric(-3));
  EXPECT_EQ(exact(0.1).to_double(), 0.1);
  EXPECT_NE(exact(0.1), GiNaC::numeric(1, 10));  // 0.1 is not a double
}

}  // namespace
}  // namespace ppfxt::symbolic
