#include "studies/settle.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>
#include <boost/math/special_functions/log1p.hpp>
#include <boost/multiprecision/cpp_int.hpp>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma2.hpp"
#include "lemmas/lemma3.hpp"
#include "lemmas/lemma4.hpp"
#include "lemmas/preconditions.hpp"
#include "lemmas/remark1.hpp"
#include "lemmas/settling_log.hpp"
#include "numeric/proof/settling_truth.hpp"

namespace ppfxt::studies {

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
  throw InputError(name, fmt::format("{} must satisfy {}; got {}", name, constraint, n.text));
}

/// kSettleMin and kSettleMax as exact rationals (1e-300, 1e300).
cpp_rational settle_min() { return cpp_rational(cpp_int(1), pow(cpp_int(10), 300)); }
cpp_rational settle_max() { return cpp_rational(pow(cpp_int(10), 300)); }
/// The limits as the messages print them.
constexpr const char* kSettleMinText = "1e-300";
constexpr const char* kSettleMaxText = "1e300";

[[noreturn]] void settle_range(const std::string& name, const std::string& range, const Number& n) {
  throw InputError(name,
                   fmt::format("{} is inside the paper's domain, but ppfxt settle computes only {} "
                               "(50-digit evaluation); got {}",
                               name, range, n.text));
}

/// The 50-digit parameters with the complements taken exactly from the rationals.
lemmas::SettlingLogParams log_params(const SettleInput& in) {
  return {in.p.value50,        complement(1, in.p),       excess(in.q, 1),
          log(in.mu1.value50), log(in.mu2.value50),       log(in.mu3.value50),
          log(in.tau.value50), log(complement(1, in.tau))};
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
  if (lemmas::lemma2_holds(*p.rational, *q.rational)) return {true, ""};
  return {false, fmt::format("{}p = {}, q = {} (p + q = {})", head, p.text, q.text,
                             rational_text(*p.rational + *q.rational))};
}

Precondition lemma3_precondition(const Number& p, const Number& q, long* a) {
  const std::string head = "Lemma 3 needs (a - 1) p + q = a for an integer a >= 2 per (11); got ";
  for (const auto* n : {&p, &q}) {
    const std::string why = inexact_reason(*n);
    if (!why.empty()) {
      return {false, fmt::format("{}{} = {} ({})", head, n == &p ? "p" : "q", n->text, why)};
    }
  }
  if (!(*p.rational < 1)) return {false, fmt::format("{}p = {} (needs p < 1)", head, p.text)};
  const lemmas::Lemma3Order o = lemmas::lemma3_order(*p.rational, *q.rational);
  const std::string a_text = rational_text(o.a);
  switch (o.failure) {
    case lemmas::Lemma3Failure::kNotInteger:
      return {false, fmt::format("{}p = {}, q = {} (a = (q - p)/(1 - p) = {} is not an integer)",
                                 head, p.text, q.text, a_text)};
    case lemmas::Lemma3Failure::kBelowTwo:
      return {false, fmt::format("{}p = {}, q = {} (a = (q - p)/(1 - p) = {} < 2)", head, p.text,
                                 q.text, a_text)};
    case lemmas::Lemma3Failure::kHolds:
      break;
  }
  if (o.a > kMaxLemma3A) {
    return {false, fmt::format("{}p = {}, q = {}: a = {} holds, but I_a (13) is evaluated only for "
                               "a <= {}",
                               head, p.text, q.text, a_text, kMaxLemma3A)};
  }
  if (a) *a = static_cast<long>(o.integer());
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
  lemmas::lemma4_exponents(*p.rational, *q.rational);  // throws unless p, q > 0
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
  const lemmas::SettlingLogParams P = log_params(in);
  PreciseBounds x;
  x.T1 = lemmas::log_settling_time_lemma1(P);
  x.T2 = lemmas::log_settling_time_classical(P);
  x.residual_V = lemmas::log_residual_bound(P);
  x.lemma4_tight = lemmas::log_settling_time_lemma4_tight(P);

  SettleBounds b;
  b.lemma2_pre = lemma2_precondition(in.p, in.q);
  if (b.lemma2_pre.holds) x.lemma2 = lemmas::log_settling_time_lemma2(P);
  long a = 0;
  b.lemma3_pre = lemma3_precondition(in.p, in.q, &a);
  if (b.lemma3_pre.holds) x.lemma3 = lemmas::log_settling_time_lemma3(static_cast<int>(a), P);
  b.lemma4_pre = lemma4_precondition(in.p, in.q);
  if (b.lemma4_pre.holds) x.lemma4 = lemmas::log_settling_time_lemma4(P);

  const numeric::SettlingTimeEstimate te = numeric::settling_time_exact_log(
      P, in.V0 ? std::optional<mp50>(log(in.V0->value50)) : std::nullopt);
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

std::string linear_value_text(const mp50& v) {
  if (v == 0) return "0";
  return log_value_text(log(v));
}

namespace {

/// A bound given by its natural logarithm, as printed.
SettleValue log_value(const mp50& L) {
  return {log_value_text(L), double_of_log(L), L < log_dbl_max() && L > log_dbl_min()};
}

/// A linear 50-digit value (T_exact, its error), as printed.
SettleValue linear_value(const mp50& v) {
  if (v == 0) return {"0", 0.0, true};
  return log_value(log(v));
}

nlohmann::json value_json(const SettleValue& v) {
  return v.in_double_range ? nlohmann::json(v.nearest) : nlohmann::json(v.digits);
}

nlohmann::json optional_json(const std::optional<SettleValue>& v) {
  return v ? value_json(*v) : nlohmann::json(nullptr);
}

constexpr SettleLemma kSettleLemmas[] = {SettleLemma::kLemma2, SettleLemma::kLemma3,
                                         SettleLemma::kLemma4};

Precondition precondition_of(SettleLemma lemma, const SettleInput& in) {
  switch (lemma) {
    case SettleLemma::kLemma2:
      return lemma2_precondition(in.p, in.q);
    case SettleLemma::kLemma3:
      return lemma3_precondition(in.p, in.q, nullptr);
    case SettleLemma::kLemma4:
      return lemma4_precondition(in.p, in.q);
  }
  throw std::logic_error("settle: unknown SettleLemma");
}

}  // namespace

std::string_view settle_lemma_name(SettleLemma lemma) {
  switch (lemma) {
    case SettleLemma::kLemma2:
      return "lemma2";
    case SettleLemma::kLemma3:
      return "lemma3";
    case SettleLemma::kLemma4:
      return "lemma4";
  }
  throw std::logic_error("settle_lemma_name: unknown SettleLemma");
}

std::optional<SettleLemma> settle_lemma(std::string_view name) {
  for (const SettleLemma l : kSettleLemmas) {
    if (settle_lemma_name(l) == name) return l;
  }
  return std::nullopt;
}

SettleResult settle(const SettleOptions& o) {
  validate_settle_input(o.input);
  // Preconditions named in `require` are decided before any computation.
  for (const SettleLemma l : o.require) {
    const Precondition pre = precondition_of(l, o.input);
    const std::string name = "require " + std::string(settle_lemma_name(l));
    if (!pre.holds) throw InputError(name, name + ": " + pre.failure);
  }
  const SettleBounds b = compute_settle_bounds(o.input, SettlePrecision::kPrinted);
  const PreciseBounds& x = b.precise;
  SettleResult r;
  r.input = o.input;
  r.T1 = log_value(x.T1);
  r.T2 = log_value(x.T2);
  if (x.lemma2) r.lemma2 = log_value(*x.lemma2);
  if (b.lemma3 && x.lemma3) r.lemma3 = SettleLemma3Value{b.lemma3->a, log_value(*x.lemma3)};
  if (x.lemma4) r.lemma4 = log_value(*x.lemma4);
  r.lemma4_tight = log_value(x.lemma4_tight);
  r.residual_V = log_value(x.residual_V);
  r.T_exact = linear_value(x.T_exact);
  r.T_exact_error = linear_value(x.T_exact_error);
  r.tightest = b.tightest;
  r.below_T_exact = b.invalid;
  r.lemma2_pre = b.lemma2_pre;
  r.lemma3_pre = b.lemma3_pre;
  r.lemma4_pre = b.lemma4_pre;
  return r;
}

nlohmann::json settle_json(const SettleResult& r) {
  const SettleInput& in = r.input;
  return nlohmann::json{{"T1", value_json(r.T1)},
                        {"T2", value_json(r.T2)},
                        {"lemma2", optional_json(r.lemma2)},
                        {"lemma3", r.lemma3 ? nlohmann::json{{"a", r.lemma3->a},
                                                             {"bound", value_json(r.lemma3->bound)}}
                                            : nlohmann::json(nullptr)},
                        {"lemma4", optional_json(r.lemma4)},
                        {"lemma4_tight", value_json(r.lemma4_tight)},
                        {"residual_V", value_json(r.residual_V)},
                        {"T_exact", value_json(r.T_exact)},
                        {"T_exact_error", value_json(r.T_exact_error)},
                        {"tightest", r.tightest},
                        {"below_T_exact", r.below_T_exact},
                        {"V0", in.V0 ? nlohmann::json(in.V0->value) : nlohmann::json("infinity")},
                        {"parameters",
                         {{"p", in.p.value},
                          {"q", in.q.value},
                          {"mu1", in.mu1.value},
                          {"mu2", in.mu2.value},
                          {"mu3", in.mu3.value},
                          {"tau", in.tau.value}}}};
}

}  // namespace ppfxt::studies
