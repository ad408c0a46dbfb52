#include "app/settle_bounds.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>
#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/expm1.hpp>
#include <boost/math/special_functions/log1p.hpp>
#include <boost/multiprecision/cpp_int.hpp>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma2.hpp"
#include "lemmas/lemma3.hpp"
#include "lemmas/lemma4.hpp"
#include "lemmas/power_integral.hpp"
#include "lemmas/remark1.hpp"
#include "numeric/proof/settling_truth.hpp"

namespace ppfxt::app {

namespace {

using boost::multiprecision::cpp_int;
using boost::multiprecision::cpp_rational;

cpp_rational rational(const lemmas::Ratio& r) {
  return cpp_rational(cpp_int(r.num), cpp_int(r.den));
}

std::string rational_text(const cpp_rational& r) {
  const cpp_int n = numerator(r), d = denominator(r);
  return d == 1 ? n.str() : n.str() + "/" + d.str();
}

/// Why a number has no exact rational form (empty when it has one).
std::string inexact_reason(const Number& n) {
  if (n.rational) return "";
  if (n.irrational) return "irrational";
  return "no exact rational form";
}

/// The exact rational of a Number (empty when irrational).
const std::optional<cpp_rational>& exact_of(const Number& n) { return n.rational; }

/// c - n at 50 digits: from the exact rational when there is one (no digit lost to the
/// cancellation of 1 - p for p -> 1), else from the 50-digit value.
mp50 complement(int c, const Number& n) {
  if (n.rational) {
    const cpp_rational d = cpp_rational(c) - *n.rational;
    return mp50(numerator(d)) / mp50(denominator(d));
  }
  return mp50(c) - n.value50;
}

/// n - c at 50 digits (q - 1), likewise.
mp50 excess(const Number& n, int c) { return -complement(c, n); }

/// Compares a Number with a rational bound exactly when it is rational (irrational numbers are
/// compared at 50 digits, which decides every bound the checks below use).
int compare(const Number& n, const cpp_rational& bound) {
  if (n.rational) return *n.rational < bound ? -1 : (*n.rational > bound ? 1 : 0);
  const mp50 b = mp50(numerator(bound)) / mp50(denominator(bound));
  return n.value50 < b ? -1 : (n.value50 > b ? 1 : 0);
}

[[noreturn]] void paper_range(const std::string& name, const std::string& constraint,
                              const Number& n) {
  throw std::invalid_argument(fmt::format("{} must satisfy {}; got {}", name, constraint, n.text));
}

/// kSettleMin and kSettleMax as exact rationals (1e-300, 1e300).
cpp_rational settle_min() { return cpp_rational(cpp_int(1), pow(cpp_int(10), 300)); }
cpp_rational settle_max() { return cpp_rational(pow(cpp_int(10), 300)); }
/// The limits as the messages print them.
constexpr const char* kSettleMinText = "1e-300";
constexpr const char* kSettleMaxText = "1e300";

[[noreturn]] void settle_range(const std::string& name, const std::string& range, const Number& n) {
  throw std::invalid_argument(
      fmt::format("{} is inside the paper's domain, but ppfxt settle computes only {} (50-digit "
                  "evaluation); got {}",
                  name, range, n.text));
}

/// The 50-digit parameters with the complements taken exactly.
struct Params50 {
  mp50 p, q, mu1, mu2, mu3, tau;
  mp50 one_minus_p, q_minus_1, one_minus_tau;
  mp50 lmu1, lmu2, lmu3, ltau, lomt;  ///< ln mu1, ln mu2, ln mu3, ln tau, ln(1 - tau)
  lemmas::PowerExponents<mp50> e;
};

Params50 params50(const SettleInput& in) {
  Params50 P;
  P.p = in.p.value50;
  P.q = in.q.value50;
  P.mu1 = in.mu1.value50;
  P.mu2 = in.mu2.value50;
  P.mu3 = in.mu3.value50;
  P.tau = in.tau.value50;
  P.one_minus_p = complement(1, in.p);
  P.q_minus_1 = excess(in.q, 1);
  P.one_minus_tau = complement(1, in.tau);
  P.lmu1 = log(P.mu1);
  P.lmu2 = log(P.mu2);
  P.lmu3 = log(P.mu3);
  P.ltau = log(P.tau);
  P.lomt = log(P.one_minus_tau);
  P.e = lemmas::power_exponents(P.p, P.one_minus_p, P.q_minus_1);
  return P;
}

/// ln(e^u + e^v).
mp50 log_add_exp(const mp50& u, const mp50& v) {
  const mp50 hi = u < v ? v : u, lo = u < v ? u : v;
  return hi + boost::math::log1p(mp50(exp(lo - hi)));
}

mp50 max50(const mp50& a, const mp50& b) { return a < b ? b : a; }

/// Below this logarithm e^L is beneath mp50's epsilon squared: atan(e^L) = e^L to 100 digits.
constexpr double kTinyLog = -240;

/// ln(pi/2 - atan(e^L)) without cancellation: atan(e^{-L}) for L > 0.
mp50 log_arccot_exp(const mp50& L) {
  if (L > 0) {
    if (-L < kTinyLog) return -L;
    return log(atan(mp50(exp(-L))));
  }
  return log(boost::math::constants::half_pi<mp50>() - atan(mp50(exp(L))));
}

/// ln of a - b from ln a > ln b; throws when more than kSettleMaxDigitsLost digits cancel.
mp50 log_difference(const mp50& la, const mp50& lb, const char* what) {
  const mp50 rest = -boost::math::expm1(mp50(lb - la));  // 1 - b/a
  if (!(rest > 0) || log10(rest) < -kSettleMaxDigitsLost) {
    throw std::domain_error(fmt::format(
        "{}: the difference loses more than {} of its 50 digits here", what, kSettleMaxDigitsLost));
  }
  return la + log(rest);
}

/// ln max{a1 - b1, a2 - b2} from the logarithms. A difference that cancels beyond
/// kSettleMaxDigitsLost digits is known only to lie below a 10^-kSettleMaxDigitsLost; it may be
/// left out when the other is larger than that (e.g. T6 of Lemma 4 for q -> inf, where full and
/// head agree to 1/q). Throws std::domain_error otherwise.
mp50 log_max_of_differences(const mp50& la1, const mp50& lb1, const mp50& la2, const mp50& lb2,
                            const char* what) {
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
  if (!best || !(*best > ceiling)) {
    throw std::domain_error(fmt::format(
        "{}: the difference loses more than {} of its 50 digits here", what, kSettleMaxDigitsLost));
  }
  return *best;
}

/// ln of the bracket of (11)-(12): pi/(a sin(pi/a)) - I_a(x) + I_a(0) = int_x^inf ds/(1+s^a),
/// from ln x. For x <= 1 the printed I_a (13) is evaluated; for x > 1 the same integral in the
/// Beta form, (1/a) J((a-1)/a, -a ln x) (lemmas/power_integral.hpp).
mp50 log_lemma3_bracket(long a, const mp50& log_x) {
  const int ai = static_cast<int>(a);
  if (!(log_x > 0)) {
    const mp50 x = log_x < kTinyLog ? mp50(0) : mp50(exp(log_x));
    const mp50 full = lemmas::lemma3_full_integral<mp50>(ai);
    const mp50 part = lemmas::lemma3_Ia(ai, x) - lemmas::lemma3_Ia(ai, mp50(0));
    return log_difference(log(full), log(part), "Lemma 3 (11)-(13)");
  }
  const mp50 A(a);
  return lemmas::power_integral_log_J(mp50((A - 1) / A), mp50(1 / A), mp50(-A * log_x)) - log(A);
}

}  // namespace

Number exact_number(lemmas::Ratio r) {
  Number n;
  n.text = r.den == 1 ? std::to_string(r.num) : r.str();
  n.exact = r;
  n.rational = rational(r);
  n.value50 = mp50(r.num) / mp50(r.den);
  n.value = r.value<double>();
  return n;
}

Number double_number(double v) {
  Number n;
  n.text = fmt::format("{}", v);
  n.value = v;
  n.value50 = mp50(v);
  n.negative = v < 0;
  return n;
}

Precondition lemma2_precondition(const Number& p, const Number& q) {
  const std::string head = "Lemma 2 needs p + q = 2 exactly per (10); got ";
  for (const auto* n : {&p, &q}) {
    const std::string why = inexact_reason(*n);
    if (!why.empty()) {
      return {false, fmt::format("{}{} = {} ({})", head, n == &p ? "p" : "q", n->text, why)};
    }
  }
  const cpp_rational sum = *exact_of(p) + *exact_of(q);
  if (sum == 2) return {true, ""};
  return {false,
          fmt::format("{}p = {}, q = {} (p + q = {})", head, p.text, q.text, rational_text(sum))};
}

Precondition lemma3_precondition(const Number& p, const Number& q, long* a) {
  const std::string head = "Lemma 3 needs (a - 1) p + q = a for an integer a >= 2 per (11); got ";
  for (const auto* n : {&p, &q}) {
    const std::string why = inexact_reason(*n);
    if (!why.empty()) {
      return {false, fmt::format("{}{} = {} ({})", head, n == &p ? "p" : "q", n->text, why)};
    }
  }
  const cpp_rational P = *exact_of(p), Q = *exact_of(q);
  if (!(P < 1)) return {false, fmt::format("{}p = {} (needs p < 1)", head, p.text)};
  // (a - 1) p + q = a  <=>  a = (q - p) / (1 - p)
  const cpp_rational A = (Q - P) / (1 - P);
  if (denominator(A) != 1) {
    return {false, fmt::format("{}p = {}, q = {} (a = (q - p)/(1 - p) = {} is not an integer)",
                               head, p.text, q.text, rational_text(A))};
  }
  if (A < 2) {
    return {false, fmt::format("{}p = {}, q = {} (a = (q - p)/(1 - p) = {} < 2)", head, p.text,
                               q.text, rational_text(A))};
  }
  if (A > kMaxLemma3A) {
    return {false, fmt::format("{}p = {}, q = {}: a = {} holds, but I_a (13) is evaluated only for "
                               "a <= {}",
                               head, p.text, q.text, rational_text(A), kMaxLemma3A)};
  }
  if (a) *a = static_cast<long>(numerator(A));
  return {true, ""};
}

Precondition lemma4_precondition(const Number& p, const Number& q) {
  if (const std::string why = inexact_reason(p); !why.empty()) {
    return {false, fmt::format("Lemma 4 needs p = p2/p1 with naturals p1, p2 per (14); got p = {} "
                               "({})",
                               p.text, why)};
  }
  if (const std::string why = inexact_reason(q); !why.empty()) {
    return {false, fmt::format("Lemma 4 needs q = q2/q1 with naturals q1, q2 per (14); got q = {} "
                               "({})",
                               q.text, why)};
  }
  return {true, ""};
}

void validate_settle_input(const SettleInput& in) {
  // The paper's constraints (3)-(4), on the exact values. Lemma 1 states 0 < mu3 < inf; T_exact
  // (numeric/proof/settling_truth.hpp) needs mu3 > 0 as well.
  const cpp_rational zero(0), one(1);
  if (!(compare(in.p, zero) > 0 && compare(in.p, one) < 0))
    paper_range("p", "0 < p < 1 per (3)", in.p);
  if (!(compare(in.q, one) > 0)) paper_range("q", "q > 1 per (3)", in.q);
  if (!(compare(in.mu1, zero) > 0)) paper_range("mu1", "mu1 > 0 per (3)", in.mu1);
  if (!(compare(in.mu2, zero) > 0)) paper_range("mu2", "mu2 > 0 per (3)", in.mu2);
  if (!(compare(in.mu3, zero) > 0)) paper_range("mu3", "0 < mu3 < inf per (3)", in.mu3);
  if (!(compare(in.tau, zero) > 0 && compare(in.tau, one) < 0)) {
    paper_range("tau", "0 < tau < 1 per (4)", in.tau);
  }
  if (in.V0 && !(compare(*in.V0, zero) > 0)) {
    paper_range("V0", "V0 > 0 (V is a Lyapunov function, (3))", *in.V0);
  }
  // The range ppfxt computes (kSettleMin, kSettleMax).
  const cpp_rational lo = settle_min(), hi = settle_max();
  const std::string unit = fmt::format("{} <= {{}} <= 1 - {}", kSettleMinText, kSettleMinText);
  if (compare(in.p, lo) < 0 || compare(in.p, one - lo) > 0) {
    settle_range("p", fmt::format(fmt::runtime(unit), "p"), in.p);
  }
  if (compare(in.q, one + lo) < 0 || compare(in.q, hi) > 0) {
    settle_range("q", fmt::format("1 + {} <= q <= {}", kSettleMinText, kSettleMaxText), in.q);
  }
  if (compare(in.tau, lo) < 0 || compare(in.tau, one - lo) > 0) {
    settle_range("tau", fmt::format(fmt::runtime(unit), "tau"), in.tau);
  }
  const std::pair<const char*, const Number*> scales[] = {
      {"mu1", &in.mu1}, {"mu2", &in.mu2}, {"mu3", &in.mu3}};
  for (const auto& [name, n] : scales) {
    if (compare(*n, lo) < 0 || compare(*n, hi) > 0) {
      settle_range(name, fmt::format("{} <= {} <= {}", kSettleMinText, name, kSettleMaxText), *n);
    }
  }
  if (in.V0 && (compare(*in.V0, lo) < 0 || compare(*in.V0, hi) > 0)) {
    settle_range("V0",
                 fmt::format("{} <= V0 <= {} or V0 = infinity", kSettleMinText, kSettleMaxText),
                 *in.V0);
  }
}

namespace {

/// The nearest double of e^L (+inf above the double range, 0 below).
double double_of_log(const mp50& L) {
  if (L > std::log(std::numeric_limits<double>::max()) + 1) {
    return std::numeric_limits<double>::infinity();
  }
  if (L < std::log(std::numeric_limits<double>::denorm_min()) - 1) return 0;
  return static_cast<double>(exp(L));
}

}  // namespace

namespace {

lemmas::SettlingParams<double> double_params(const SettleInput& in) {
  return {in.p.value, in.q.value, in.mu1.value, in.mu2.value, in.mu3.value, in.tau.value};
}

/// SettlePrecision::kPlot: the double templates of lemmas/ and the double T_exact.
SettleBounds compute_plot_bounds(const SettleInput& in) {
  const auto s = double_params(in);
  const double V0 = in.V0 ? in.V0->value : std::numeric_limits<double>::infinity();
  SettleBounds b;
  b.T1 = lemmas::settling_time_lemma1(s);
  b.T2 = lemmas::settling_time_classical(s);
  b.residual_V = lemmas::residual_bound_lemma1(s);
  b.lemma4_tight = lemmas::settling_time_lemma4_tight(s);
  b.T_exact = numeric::settling_time_exact(s, V0);
  b.T_exact_error = b.T_exact * numeric::kSettlingTruthRelTol;

  b.lemma2_pre = lemma2_precondition(in.p, in.q);
  if (b.lemma2_pre.holds) b.lemma2 = lemmas::settling_time_lemma2(s);
  long a = 0;
  b.lemma3_pre = lemma3_precondition(in.p, in.q, &a);
  if (b.lemma3_pre.holds) {
    b.lemma3 = Lemma3Bound{a, lemmas::settling_time_lemma3(static_cast<int>(a), s)};
  }
  b.lemma4_pre = lemma4_precondition(in.p, in.q);
  if (b.lemma4_pre.holds && in.p.exact && in.q.exact) {
    b.lemma4 = lemmas::settling_time_lemma4(s, *in.p.exact, *in.q.exact);
  }
  std::vector<std::pair<std::string, double>> candidates{{"T1", b.T1}, {"T2", b.T2}};
  if (b.lemma2) candidates.emplace_back("lemma2", *b.lemma2);
  if (b.lemma3) candidates.emplace_back("lemma3", b.lemma3->bound);
  if (b.lemma4) candidates.emplace_back("lemma4", *b.lemma4);
  candidates.emplace_back("lemma4_tight", b.lemma4_tight);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [name, value] : candidates) {
    if (!(value >= b.T_exact * (1 - kPlotBelowTruthRelTol))) {
      b.invalid.push_back(name);
      continue;
    }
    if (value < best * (1 - kBoundTieRelTol)) {
      best = value;
      b.tightest = name;
    }
  }
  return b;
}

}  // namespace

SettleBounds compute_settle_bounds(const SettleInput& in, SettlePrecision precision) {
  validate_settle_input(in);
  if (precision == SettlePrecision::kPlot) return compute_plot_bounds(in);
  const Params50 P = params50(in);
  const auto& e = P.e;
  PreciseBounds x;

  // T1 (5): the larger of the split (7) (coefficients mu1, tau mu2) and (6) (tau mu1, mu2).
  const mp50 full7 = lemmas::power_integral_log_full(P.lmu1, mp50(P.ltau + P.lmu2), e);
  const mp50 full6 = lemmas::power_integral_log_full(mp50(P.ltau + P.lmu1), P.lmu2, e);
  x.T1 = max50(full7, full6);
  // T2 (8) = 1/(tau mu1 (1-p)) + 1/(tau mu2 (q-1)).
  x.T2 = log_add_exp(mp50(-(P.ltau + P.lmu1 + log(P.one_minus_p))),
                     mp50(-(P.ltau + P.lmu2 + log(P.q_minus_1))));
  // Residual levels (4): ln R6 = ln(mu3/((1-tau) mu1))/p, ln R7 = ln(mu3/((1-tau) mu2))/q.
  const mp50 log_r6 = (P.lmu3 - P.lomt - P.lmu1) / P.p;
  const mp50 log_r7 = (P.lmu3 - P.lomt - P.lmu2) / P.q;
  x.residual_V = log_r6 < log_r7 ? log_r6 : log_r7;
  // Tight: each split integrated from infinity down to its residual level.
  x.lemma4_tight = max50(lemmas::power_integral_log_tail(mp50(P.ltau + P.lmu1), P.lmu2, e, log_r6),
                         lemmas::power_integral_log_tail(P.lmu1, mp50(P.ltau + P.lmu2), e, log_r7));

  SettleBounds b;
  b.lemma2_pre = lemma2_precondition(in.p, in.q);
  if (b.lemma2_pre.holds) {
    // (10): Tbar = 1/((1-p) sqrt(tau mu1 mu2)); pi/2 - atan(arg) taken as atan(1/arg) for
    // arg > 1 (the same number, no cancellation). With p + q = 2: 2 - p = 1 + (1 - p).
    const mp50 log_tbar = -log(P.one_minus_p) - (P.ltau + P.lmu1 + P.lmu2) / 2;
    const mp50 arg6 =
        (P.lmu2 - P.ltau - P.lmu1) / 2 + P.one_minus_p / P.p * (P.lmu3 - P.lomt - P.lmu1);
    const mp50 arg7 = (P.ltau + P.lmu2 - P.lmu1) / 2 +
                      P.one_minus_p / (1 + P.one_minus_p) * (P.lmu3 - P.lomt - P.lmu2);
    x.lemma2 = log_tbar + max50(log_arccot_exp(arg6), log_arccot_exp(arg7));
  }
  long a = 0;
  b.lemma3_pre = lemma3_precondition(in.p, in.q, &a);
  if (b.lemma3_pre.holds) {
    const mp50 A(a);
    const mp50 log_tbar3 = (P.ltau + P.lmu1 - P.lmu2) / A - log(P.one_minus_p) - P.ltau - P.lmu1;
    const mp50 log_x3 =
        (P.lmu2 - P.ltau - P.lmu1) / A + P.one_minus_p / P.p * (P.lmu3 - P.lomt - P.lmu1);
    const mp50 log_tbar4 = (P.lmu1 - P.ltau - P.lmu2) / A - log(P.one_minus_p) - P.lmu1;
    const mp50 log_x4 =
        (P.ltau + P.lmu2 - P.lmu1) / A + P.one_minus_p / P.q * (P.lmu3 - P.lomt - P.lmu2);
    x.lemma3 =
        max50(log_tbar3 + log_lemma3_bracket(a, log_x3), log_tbar4 + log_lemma3_bracket(a, log_x4));
  }
  b.lemma4_pre = lemma4_precondition(in.p, in.q);
  if (b.lemma4_pre.holds) {
    // (14) as printed: T5 = full(tau mu1, mu2) - [I_ef(x5) - I_ef(0)], T6 = full(mu1, tau mu2) -
    // [I_ef(x6) - I_ef(0)], I_ef with mu1, mu2; the heads run up to R6 and R7 (lemmas/lemma4.hpp).
    const mp50 head6 = lemmas::power_integral_log_head(P.lmu1, P.lmu2, e, log_r6);
    const mp50 head7 = lemmas::power_integral_log_head(P.lmu1, P.lmu2, e, log_r7);
    x.lemma4 = log_max_of_differences(full6, head6, full7, head7, "Lemma 4 (14)");
  }

  const numeric::SettlingLogParams lp{P.p,    P.one_minus_p, P.q_minus_1, P.lmu1,
                                      P.lmu2, P.lmu3,        P.ltau,      P.lomt};
  const numeric::SettlingTimeEstimate te = numeric::settling_time_exact_log(
      lp, in.V0 ? std::optional<mp50>(log(in.V0->value50)) : std::nullopt);
  x.T_exact = te.value;
  x.T_exact_error = te.error;

  b.precise = x;
  b.T1 = double_of_log(x.T1);
  b.T2 = double_of_log(x.T2);
  b.lemma4_tight = double_of_log(x.lemma4_tight);
  b.residual_V = double_of_log(x.residual_V);
  if (x.lemma2) b.lemma2 = double_of_log(*x.lemma2);
  if (x.lemma3) b.lemma3 = Lemma3Bound{a, double_of_log(*x.lemma3)};
  if (x.lemma4) b.lemma4 = double_of_log(*x.lemma4);
  b.T_exact = static_cast<double>(x.T_exact);
  b.T_exact_error = static_cast<double>(x.T_exact_error);

  // tightest: the smallest bound among those computed whose precondition holds, after dropping
  // any that lies below T_exact by more than the error of the evaluations.
  std::vector<std::pair<std::string, mp50>> candidates{{"T1", x.T1}, {"T2", x.T2}};
  if (x.lemma2) candidates.emplace_back("lemma2", *x.lemma2);
  if (x.lemma3) candidates.emplace_back("lemma3", *x.lemma3);
  if (x.lemma4) candidates.emplace_back("lemma4", *x.lemma4);
  candidates.emplace_back("lemma4_tight", x.lemma4_tight);
  const mp50 floor_linear = x.T_exact * (1 - mp50(kBoundBelowTruthRelTol)) - x.T_exact_error;
  const mp50 floor_log = floor_linear > 0 ? mp50(log(floor_linear)) : mp50(-1e300);
  mp50 best_log = std::numeric_limits<mp50>::infinity();
  const mp50 tie = boost::math::log1p(mp50(-kBoundTieRelTol));
  for (const auto& [name, value] : candidates) {
    if (value < floor_log) {
      b.invalid.push_back(name);
      continue;
    }
    if (value < best_log + tie) {
      best_log = value;
      b.tightest = name;
    }
  }
  return b;
}

namespace {

/// The normal double range, as natural logarithms (values outside print as strings).
double log_dbl_max() { return std::log(std::numeric_limits<double>::max()); }
double log_dbl_min() { return std::log(std::numeric_limits<double>::min()); }
/// Beyond this |log10| the decimal exponent itself leaves the 50-digit range (mp50 holds
/// exponents up to about 6.4e8): such values print as exp(L).
constexpr double kMaxDecimalExponentText = 6e8;
/// Significant digits of every printed value (17: a double reads back exactly).
constexpr int kPrintedDigits = 17;

/// 17 significant digits of the 50-digit value, correctly rounded ("%g" style).
std::string mp_text(const mp50& v) { return v.str(kPrintedDigits); }

}  // namespace

std::string log_value_text(const mp50& L) {
  const mp50 log10_value = L / log(mp50(10));
  if (abs(log10_value) < kMaxDecimalExponentText) return mp_text(exp(L));
  return "exp(" + mp_text(L) + ")";
}

nlohmann::json log_value_json(const mp50& L) {
  if (L < log_dbl_max() && L > log_dbl_min()) return double_of_log(L);
  return log_value_text(L);
}

std::string linear_value_text(const mp50& v) {
  if (v == 0) return "0";
  return log_value_text(log(v));
}

nlohmann::json linear_value_json(const mp50& v) {
  if (v == 0) return 0.0;
  return log_value_json(log(v));
}

}  // namespace ppfxt::app
