// The log-space bounds (lemmas/settling_log.hpp): closed forms first (T2 (8), R6/R7 (4), T1 (5)
// for l = 1/2), then agreement with the printed formulas of lemmas/lemma1..4.hpp evaluated at 50
// digits for moderate parameters, then the complements taken exactly: T2 for 1 - p = 1e-300,
// where 1 - p computed from p would be 0. The whole domain is checked against mpmath by
// tests/app/settle_test.cpp (SettleCorners).
#include "lemmas/settling_log.hpp"

#include <gtest/gtest.h>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma2.hpp"
#include "lemmas/lemma3.hpp"
#include "lemmas/lemma4.hpp"
#include "lemmas/preconditions.hpp"
#include "lemmas/remark1.hpp"

namespace ppfxt::lemmas {
namespace {

/// The closed forms and the printed formulas are good to a few 50-digit roundings; the
/// quadratures of lemmas/power_integral.hpp to about 1e-45 (their tests): 1e-40 relative.
constexpr double kLogAgreeTol = 1e-40;

SettlingLogParams log_params(const SettlingParams<mp50>& s) {
  return {s.p,        1 - s.p,    s.q - 1,    log(s.mu1),
          log(s.mu2), log(s.mu3), log(s.tau), log(mp50(1 - s.tau))};
}

SettlingParams<mp50> params(Ratio p, Ratio q, Ratio mu1, Ratio mu2, Ratio mu3, Ratio tau) {
  return {p.value<mp50>(),   q.value<mp50>(),   mu1.value<mp50>(),
          mu2.value<mp50>(), mu3.value<mp50>(), tau.value<mp50>()};
}

void expect_log_near(const mp50& log_value, const mp50& value, const char* what) {
  EXPECT_LE(abs(exp(log_value) / value - 1), kLogAgreeTol)
      << what << ": " << exp(log_value).str(30) << " vs " << value.str(30);
}

TEST(SettlingLog, ClosedForms) {
  // p = 1/2, q = 3/2, mu1 = mu2 = 1, mu3 = 1/10, tau = 1/2.
  const auto s = params({1, 2}, {3, 2}, {1, 1}, {1, 1}, {1, 10}, {1, 2});
  const SettlingLogParams L = log_params(s);
  // T2 (8) = 1/(tau mu1 (1-p)) + 1/(tau mu2 (q-1)) = 4 + 4.
  expect_log_near(log_settling_time_classical(L), mp50(8), "T2");
  // R6 = (mu3/((1-tau) mu1))^(1/p) = 0.2^2, R7 = 0.2^(2/3); V_res = R6.
  expect_log_near(log_R6(L), mp50("0.04"), "R6");
  expect_log_near(log_R7(L), pow(mp50("0.2"), mp50(2) / 3), "R7");
  expect_log_near(log_residual_bound(L), mp50("0.04"), "V_res");
  // T1 (5): l = (1-p)/(q-p) = 1/2, the full integral of 1/(c1 V^p + c2 V^q) is
  // pi / ((q - p) sqrt(c1 c2)) = pi / sqrt(tau) for either split.
  expect_log_near(log_settling_time_lemma1(L), boost::math::constants::pi<mp50>() * sqrt(mp50(2)),
                  "T1");
}

TEST(SettlingLog, AgreesWithThePrintedFormulasAt50Digits) {
  struct Case {
    Ratio p, q, mu1, mu2, mu3, tau;
  };
  const Case cases[] = {
      {{3, 5}, {7, 5}, {1, 1}, {1, 1}, {1, 10}, {1, 2}},   // Lemma 2, a = 2
      {{1, 2}, {2, 1}, {3, 2}, {3, 1}, {1, 20}, {7, 10}},  // Lemma 3, a = 3
      {{1, 2}, {4, 1}, {1, 1}, {1, 1}, {1, 10}, {1, 2}},   // Lemma 3, a = 7
      {{1, 3}, {5, 2}, {2, 1}, {1, 3}, {1, 4}, {2, 5}},    // Lemma 4 only
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.p.str() + " " + c.q.str());
    const auto s = params(c.p, c.q, c.mu1, c.mu2, c.mu3, c.tau);
    const SettlingLogParams L = log_params(s);
    expect_log_near(log_settling_time_lemma1(L), settling_time_lemma1(s), "T1");
    expect_log_near(log_settling_time_classical(L), settling_time_classical(s), "T2");
    expect_log_near(log_residual_bound(L), residual_bound_lemma1(s), "V_res");
    expect_log_near(log_settling_time_lemma4_tight(L), settling_time_lemma4_tight(s), "tight");
    expect_log_near(log_settling_time_lemma4(L), settling_time_lemma4(s, c.p, c.q), "lemma4");
    const Rational P(c.p.num, c.p.den), Q(c.q.num, c.q.den);
    if (lemma2_holds(P, Q)) {
      expect_log_near(log_settling_time_lemma2(L), settling_time_lemma2(s), "lemma2");
    }
    if (P < 1 && lemma3_order(P, Q).holds()) {
      const int a = static_cast<int>(lemma3_order(P, Q).integer());
      expect_log_near(log_settling_time_lemma3(a, L), settling_time_lemma3(a, s), "lemma3");
    }
  }
}

TEST(SettlingLog, ComplementsComeFromTheCaller) {
  // p = 1 - 1e-300 (1 - p is 0 at 50 digits when taken from p), q = 2, mu1 = mu2 = 1, tau = 1/2:
  // T2 = 2/(1 - p) + 2/(q - 1) = 2e300 + 2.
  SettlingLogParams L{mp50(1), mp50("1e-300"),   mp50(1),          mp50(0),
                      mp50(0), log(mp50("0.1")), log(mp50("0.5")), log(mp50("0.5"))};
  expect_log_near(log_settling_time_classical(L), mp50("2e300") + 2, "T2");
}

}  // namespace
}  // namespace ppfxt::lemmas
