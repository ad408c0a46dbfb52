// Lemma 4 (14)-(15) as printed and the tight version against the table (the table's integrals
// are mpmath.quad of the printed I_ef integrand in x and of 1/(c1 V^p + c2 V^q) in V); then the
// printed bound is never below the tight one, and at mu3 = 0 both are the entries of T1.
#include "lemmas/lemma4.hpp"

#include <gtest/gtest.h>

#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// double tolerance of the quadrature-based values (I_ef, T5, T6 and the tight bound): 2^-40
/// (~9e-13), relative to the size of the terms. tanh-sinh stops at sqrt(eps) on its error
/// estimate, which leaves a few eps; pow(x, p1 q1) with p1 q1 up to 1e4 (p = 1/100, q = 101/100)
/// multiplies the rounding of x by p1 q1, so the I_ef argument carries up to 1e4 eps: that is
/// kIefArgRel below.
inline constexpr double kLemma4Rel = 0x1.0p-40;
/// Where the printed argument x of I_ef is raised to p1 q1 = 10^4 (third table row), the
/// relative error of x (1 ulp) grows 10^4-fold in V = x^(p1 q1): 2^-40 * 10^4.
inline constexpr double kIefArgRel = 0x1.0p-40 * 1e4;

Ratio ratio_of(const std::string& s) {
  const auto slash = s.find('/');
  return Ratio::make(std::stoll(s.substr(0, slash)), std::stoll(s.substr(slash + 1)));
}

double tolerance_for(Ratio p, Ratio q) { return p.den * q.den >= 1000 ? kIefArgRel : kLemma4Rel; }

TEST(Lemma4Table, AsPrintedMatchesTable) {
  for (const auto& r : table().at("lemma4")) {
    SCOPED_TRACE(r.at("params").dump());
    const Ratio p = ratio_of(r["params"]["p"]), q = ratio_of(r["params"]["q"]);
    const auto sd = settling_row<double>(r);
    const auto sm = settling_row<mp50>(r);
    const double tol = tolerance_for(p, q);
    // T5 = full - I_ef: the terms are |T5 + Ief5| + |Ief5|.
    const mp50 s5 = abs(ref(r["T5"]) + ref(r["Ief5"])) + abs(ref(r["Ief5"]));
    const mp50 s6 = abs(ref(r["T6"]) + ref(r["Ief6"])) + abs(ref(r["Ief6"]));
    EXPECT_TRUE(near_rel(settling_time_lemma4_T5(sd, p, q), r["T5"], tol, &s5));
    EXPECT_TRUE(near_rel(settling_time_lemma4_T6(sd, p, q), r["T6"], tol, &s6));
    EXPECT_TRUE(near_rel(settling_time_lemma4(sd, p, q), r["bound"], tol, &s5));
    EXPECT_TRUE(near_rel(
        lemma4_Ief_definite(param<double>(r["x5"].get<std::string>()), p, q, sd.mu1, sd.mu2),
        r["Ief5"], tol));
    EXPECT_TRUE(
        agrees_digits(settling_time_lemma4_T5(sm, p, q), r["T5"], test::kMp50AgreeDigits, &s5));
    EXPECT_TRUE(
        agrees_digits(settling_time_lemma4_T6(sm, p, q), r["T6"], test::kMp50AgreeDigits, &s6));
  }
}

TEST(Lemma4Table, TightMatchesTable) {
  for (const auto& r : table().at("lemma4")) {
    SCOPED_TRACE(r.at("params").dump());
    const auto sd = settling_row<double>(r);
    const auto sm = settling_row<mp50>(r);
    EXPECT_TRUE(near_rel(settling_time_lemma4_tight_split6(sd), r["tight_split6"], kLemma4Rel));
    EXPECT_TRUE(near_rel(settling_time_lemma4_tight_split7(sd), r["tight_split7"], kLemma4Rel));
    EXPECT_TRUE(near_rel(settling_time_lemma4_tight(sd), r["tight"], kLemma4Rel));
    EXPECT_TRUE(agrees_digits(settling_time_lemma4_tight_split6(sm), r["tight_split6"]));
    EXPECT_TRUE(agrees_digits(settling_time_lemma4_tight_split7(sm), r["tight_split7"]));
  }
}

TEST(Lemma4Properties, PrintedIsNeverBelowTight) {
  // T5 subtracts int_0^R6 dV/(mu1 V^p + mu2 V^q), whose integrand is below that of the split
  // (6) (tau mu1 < mu1): so T5 >= tight split (6), and likewise T6 >= tight split (7).
  for (const auto& r : table().at("lemma4")) {
    EXPECT_GE(ref(r["T5"]), ref(r["tight_split6"])) << r.at("params").dump();
    EXPECT_GE(ref(r["T6"]), ref(r["tight_split7"])) << r.at("params").dump();
    EXPECT_GT(ref(r["bound"]), ref(r["tight"])) << r.at("params").dump();
  }
}

TEST(Lemma4Properties, AtMu3ZeroBothAreTheEntriesOfT1) {
  for (const auto& r : table().at("lemma4")) {
    auto s = settling_row<double>(r);
    s.mu3 = 0;
    const Ratio p = ratio_of(r["params"]["p"]), q = ratio_of(r["params"]["q"]);
    EXPECT_NEAR(settling_time_lemma4_tight(s) / settling_time_lemma1(s), 1.0, 1e-12);
    EXPECT_NEAR(settling_time_lemma4(s, p, q) / settling_time_lemma1(s), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
