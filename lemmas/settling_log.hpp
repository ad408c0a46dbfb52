// The settling bounds of Section II.B as natural logarithms, at 50 digits (mp50), for the whole
// domain 0 < p < 1 < q, mu1, mu2, mu3 > 0, 0 < tau < 1 of (3)-(4), the scales each from 1e-300
// to 1e300 and beyond (a bound, and the residual level R6 = (.)^(1/p), may lie far outside the
// double range):
// clang-format off
//   T1 (5)              max of the split integrals (6)/(7) from 0 to infinity (Beta form);
//   T2 (8)              1/(tau mu1 (1-p)) + 1/(tau mu2 (q-1));
//   R6, R7 (4)          ln R6 = ln(mu3/((1-tau) mu1))/p, ln R7 = ln(mu3/((1-tau) mu2))/q,
//                       V_res = min{R6, R7};
//   lemma4_tight        each split integrated from infinity down to its residual level;
//   Lemma 2 (10)        for p + q = 2 (pi/2 - atan(e^L) without cancellation);
//   Lemma 3 (11)-(13)   for (a - 1) p + q = a (the printed I_a for x <= 1, the Beta form above);
//   Lemma 4 (14)-(15)   as printed: the full split integral minus the head up to R6 / R7.
// clang-format on
// The complements 1 - p, q - 1, 1 - tau come from the caller, taken exactly (from the rationals),
// so nothing cancels as p -> 1, q -> 1, tau -> 1; the scales enter as logarithms. The integrals
// are those of lemmas/power_integral.hpp (log-space Beta form).
// Preconditions: the caller's parameters satisfy (3)-(4) (the preconditions of Lemmas 2-4:
// lemmas/preconditions.hpp). Throws std::domain_error when a difference (Lemma 4 as printed:
// full minus head; Lemma 3's I_a difference) cancels more than kSettleMaxDigitsLost of the 50
// digits, or when a quadrature of lemmas/power_integral.hpp does not reach its tolerance.
#pragma once

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/expm1.hpp>
#include <boost/math/special_functions/log1p.hpp>

#include "lemmas/lemma3.hpp"
#include "lemmas/power_integral.hpp"
#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {

/// A difference evaluated at 50 digits may lose at most this many decimal digits to
/// cancellation (Lemma 4 as printed: full integral minus head; Lemma 3's I_a difference) and
/// still carry the 17 printed ones with a margin: 50 - 17 - 3.
inline constexpr double kSettleMaxDigitsLost = 30;

/// The parameters at 50 digits, the complements computed exactly by the caller, the scales as
/// logarithms.
struct SettlingLogParams {
  mp50 p, one_minus_p, q_minus_1;  ///< 0 < p < 1, 1 - p, q - 1 > 0
  mp50 log_mu1, log_mu2, log_mu3;
  mp50 log_tau, log_one_minus_tau;  ///< ln tau, ln(1 - tau)
  mp50 q() const { return 1 + q_minus_1; }
  PowerExponents<mp50> exponents() const { return power_exponents(p, one_minus_p, q_minus_1); }
};

namespace settling_log_detail {

/// ln(e^u + e^v).
inline mp50 log_add_exp(const mp50& u, const mp50& v) {
  const mp50 hi = u < v ? v : u, lo = u < v ? u : v;
  return hi + boost::math::log1p(mp50(exp(lo - hi)));
}

inline mp50 max50(const mp50& a, const mp50& b) { return a < b ? b : a; }

/// Below this logarithm e^L is beneath mp50's epsilon squared: atan(e^L) = e^L to 100 digits.
inline constexpr double kTinyLog = -240;

/// ln(pi/2 - atan(e^L)) without cancellation: atan(e^{-L}) for L > 0.
inline mp50 log_arccot_exp(const mp50& L) {
  if (L > 0) {
    if (-L < kTinyLog) return -L;
    return log(atan(mp50(exp(-L))));
  }
  return log(boost::math::constants::half_pi<mp50>() - atan(mp50(exp(L))));
}

[[noreturn]] inline void digits_lost(const char* what) {
  throw std::domain_error(std::string(what) + ": the difference loses more than " +
                          std::to_string(static_cast<int>(kSettleMaxDigitsLost)) +
                          " of its 50 digits here");
}

/// ln of a - b from ln a > ln b; throws when more than kSettleMaxDigitsLost digits cancel.
inline mp50 log_difference(const mp50& la, const mp50& lb, const char* what) {
  const mp50 rest = -boost::math::expm1(mp50(lb - la));  // 1 - b/a
  if (!(rest > 0) || log10(rest) < -kSettleMaxDigitsLost) digits_lost(what);
  return la + log(rest);
}

/// ln max{a1 - b1, a2 - b2} from the logarithms. A difference that cancels beyond
/// kSettleMaxDigitsLost digits is known only to lie below a 10^-kSettleMaxDigitsLost; it may be
/// left out when the other is larger than that (e.g. T6 of Lemma 4 for q -> inf, where full and
/// head agree to 1/q). Throws std::domain_error otherwise.
inline mp50 log_max_of_differences(const mp50& la1, const mp50& lb1, const mp50& la2,
                                   const mp50& lb2, const char* what) {
  const mp50 lost = -kSettleMaxDigitsLost * log(mp50(10));
  std::optional<mp50> best;
  mp50 ceiling = -std::numeric_limits<mp50>::infinity();
  for (const auto& [la, lb] : {std::pair{la1, lb1}, std::pair{la2, lb2}}) {
    const mp50 rest = -boost::math::expm1(mp50(lb - la));  // 1 - b/a
    if (rest > 0 && log(rest) >= lost) {
      const mp50 v = la + log(rest);
      if (!best || *best < v) best = v;
    } else if (ceiling < la + lost) {
      ceiling = la + lost;
    }
  }
  if (!best || !(*best > ceiling)) digits_lost(what);
  return *best;
}

/// ln of the bracket of (11)-(12): pi/(a sin(pi/a)) - I_a(x) + I_a(0) = int_x^inf ds/(1+s^a),
/// from ln x. For x <= 1 the printed I_a (13) is evaluated; for x > 1 the same integral in the
/// Beta form, (1/a) J((a-1)/a, -a ln x) (lemmas/power_integral.hpp).
inline mp50 log_lemma3_bracket(int a, const mp50& log_x) {
  if (!(log_x > 0)) {
    const mp50 x = log_x < kTinyLog ? mp50(0) : mp50(exp(log_x));
    const mp50 full = lemma3_full_integral<mp50>(a);
    const mp50 part = lemma3_Ia(a, x) - lemma3_Ia(a, mp50(0));
    return log_difference(log(full), log(part), "Lemma 3 (11)-(13)");
  }
  const mp50 A(a);
  return power_integral_log_J(mp50((A - 1) / A), mp50(1 / A), mp50(-A * log_x)) - log(A);
}

}  // namespace settling_log_detail

/// ln R6 of (4): ln(mu3/((1-tau) mu1))/p.
inline mp50 log_R6(const SettlingLogParams& s) {
  return (s.log_mu3 - s.log_one_minus_tau - s.log_mu1) / s.p;
}
/// ln R7 of (4): ln(mu3/((1-tau) mu2))/q.
inline mp50 log_R7(const SettlingLogParams& s) {
  return (s.log_mu3 - s.log_one_minus_tau - s.log_mu2) / s.q();
}
/// ln V_res, V_res = min{R6, R7} (4).
inline mp50 log_residual_bound(const SettlingLogParams& s) {
  const mp50 r6 = log_R6(s), r7 = log_R7(s);
  return r6 < r7 ? r6 : r7;
}

/// ln of the full integral of the split (6) (coefficients tau mu1, mu2).
inline mp50 log_full_split6(const SettlingLogParams& s) {
  return power_integral_log_full(mp50(s.log_tau + s.log_mu1), s.log_mu2, s.exponents());
}
/// ln of the full integral of the split (7) (coefficients mu1, tau mu2).
inline mp50 log_full_split7(const SettlingLogParams& s) {
  return power_integral_log_full(s.log_mu1, mp50(s.log_tau + s.log_mu2), s.exponents());
}

/// ln T1 (5): the larger of the two splits integrated from 0 to infinity.
inline mp50 log_settling_time_lemma1(const SettlingLogParams& s) {
  return settling_log_detail::max50(log_full_split6(s), log_full_split7(s));
}

/// ln T2 (8) = ln(1/(tau mu1 (1-p)) + 1/(tau mu2 (q-1))).
inline mp50 log_settling_time_classical(const SettlingLogParams& s) {
  return settling_log_detail::log_add_exp(mp50(-(s.log_tau + s.log_mu1 + log(s.one_minus_p))),
                                          mp50(-(s.log_tau + s.log_mu2 + log(s.q_minus_1))));
}

/// ln of the tight bound: each split of (6)/(7) integrated from infinity down to its residual
/// level, R6 for (6) and R7 for (7).
inline mp50 log_settling_time_lemma4_tight(const SettlingLogParams& s) {
  const auto e = s.exponents();
  return settling_log_detail::max50(
      power_integral_log_tail(mp50(s.log_tau + s.log_mu1), s.log_mu2, e, log_R6(s)),
      power_integral_log_tail(s.log_mu1, mp50(s.log_tau + s.log_mu2), e, log_R7(s)));
}

/// ln of Lemma 2's bound (10), for p + q = 2: Tbar = 1/((1-p) sqrt(tau mu1 mu2)) times the
/// larger pi/2 - atan(arg), taken as atan(1/arg) for arg > 1 (the same number, no cancellation).
/// With p + q = 2: 2 - p = 1 + (1 - p).
inline mp50 log_settling_time_lemma2(const SettlingLogParams& s) {
  const mp50 lsat = s.log_mu3 - s.log_one_minus_tau;
  const mp50 log_tbar = -log(s.one_minus_p) - (s.log_tau + s.log_mu1 + s.log_mu2) / 2;
  const mp50 arg6 =
      (s.log_mu2 - s.log_tau - s.log_mu1) / 2 + s.one_minus_p / s.p * (lsat - s.log_mu1);
  const mp50 arg7 = (s.log_tau + s.log_mu2 - s.log_mu1) / 2 +
                    s.one_minus_p / (1 + s.one_minus_p) * (lsat - s.log_mu2);
  return log_tbar + settling_log_detail::max50(settling_log_detail::log_arccot_exp(arg6),
                                               settling_log_detail::log_arccot_exp(arg7));
}

/// ln of Lemma 3's bound (11)-(13) for (a - 1) p + q = a: max{T3, T4}, each Tbar times the
/// bracket pi/(a sin(pi/a)) - I_a(x) + I_a(0) at x3 (split (6)) and x4 (split (7)).
inline mp50 log_settling_time_lemma3(int a, const SettlingLogParams& s) {
  const mp50 A(a);
  const mp50 lsat = s.log_mu3 - s.log_one_minus_tau;
  const mp50 log_tbar3 =
      (s.log_tau + s.log_mu1 - s.log_mu2) / A - log(s.one_minus_p) - s.log_tau - s.log_mu1;
  const mp50 log_x3 =
      (s.log_mu2 - s.log_tau - s.log_mu1) / A + s.one_minus_p / s.p * (lsat - s.log_mu1);
  const mp50 log_tbar4 = (s.log_mu1 - s.log_tau - s.log_mu2) / A - log(s.one_minus_p) - s.log_mu1;
  const mp50 log_x4 =
      (s.log_tau + s.log_mu2 - s.log_mu1) / A + s.one_minus_p / s.q() * (lsat - s.log_mu2);
  return settling_log_detail::max50(log_tbar3 + settling_log_detail::log_lemma3_bracket(a, log_x3),
                                    log_tbar4 + settling_log_detail::log_lemma3_bracket(a, log_x4));
}

/// ln of Lemma 4's bound (14) as printed: T5 = full(tau mu1, mu2) - [I_ef(x5) - I_ef(0)],
/// T6 = full(mu1, tau mu2) - [I_ef(x6) - I_ef(0)], I_ef with mu1, mu2; the heads run up to R6 and
/// R7 (lemmas/lemma4.hpp).
inline mp50 log_settling_time_lemma4(const SettlingLogParams& s) {
  const auto e = s.exponents();
  const mp50 head6 = power_integral_log_head(s.log_mu1, s.log_mu2, e, log_R6(s));
  const mp50 head7 = power_integral_log_head(s.log_mu1, s.log_mu2, e, log_R7(s));
  return settling_log_detail::log_max_of_differences(log_full_split6(s), head6, log_full_split7(s),
                                                     head7, "Lemma 4 (14)");
}

}  // namespace ppfxt::lemmas
