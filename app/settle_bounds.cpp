#include "app/settle_bounds.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>
#include <boost/multiprecision/cpp_int.hpp>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma2.hpp"
#include "lemmas/lemma3.hpp"
#include "lemmas/lemma4.hpp"
#include "lemmas/remark1.hpp"
#include "numeric/settling_truth.hpp"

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
  if (n.exact) return "";
  if (n.irrational) return "irrational";
  return "not a ratio of 63-bit naturals";
}

lemmas::SettlingParams<double> params(const SettleInput& in) {
  return {in.p.value, in.q.value, in.mu1.value, in.mu2.value, in.mu3.value, in.tau.value};
}

}  // namespace

Number exact_number(lemmas::Ratio r) {
  Number n;
  n.text = r.den == 1 ? std::to_string(r.num) : r.str();
  n.exact = r;
  n.value = r.value<double>();
  return n;
}

Number double_number(double v) {
  Number n;
  n.text = fmt::format("{}", v);
  n.value = v;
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
  const cpp_rational sum = rational(*p.exact) + rational(*q.exact);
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
  const cpp_rational P = rational(*p.exact), Q = rational(*q.exact);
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
  // Lemma 1 states 0 < mu3 < inf; T_exact (numeric/settling_truth.hpp) needs mu3 > 0 as well.
  // lemmas::validate accepts mu3 = 0 (the unperturbed case), so this comes first.
  if (!(in.mu3.value > 0)) {
    throw std::invalid_argument(
        fmt::format("mu3 must satisfy 0 < mu3 < inf per (3); got {}", in.mu3.text));
  }
  lemmas::validate(params(in));
  if (!(in.V0 > 0)) {
    throw std::invalid_argument(
        fmt::format("V0 must satisfy V0 > 0 (V is a Lyapunov function, "
                    "(3)); got {}",
                    in.V0));
  }
}

SettleBounds compute_settle_bounds(const SettleInput& in) {
  validate_settle_input(in);
  const auto s = params(in);
  SettleBounds b;
  b.T1 = lemmas::settling_time_lemma1(s);
  b.T2 = lemmas::settling_time_classical(s);
  b.residual_V = lemmas::residual_bound_lemma1(s);
  b.lemma4_tight = lemmas::settling_time_lemma4_tight(s);
  b.T_exact = numeric::settling_time_exact(s, in.V0);

  b.lemma2_pre = lemma2_precondition(in.p, in.q);
  if (b.lemma2_pre.holds) b.lemma2 = lemmas::settling_time_lemma2(s);
  long a = 0;
  b.lemma3_pre = lemma3_precondition(in.p, in.q, &a);
  if (b.lemma3_pre.holds) {
    b.lemma3 = Lemma3Bound{a, lemmas::settling_time_lemma3(static_cast<int>(a), s)};
  }
  b.lemma4_pre = lemma4_precondition(in.p, in.q);
  if (b.lemma4_pre.holds) b.lemma4 = lemmas::settling_time_lemma4(s, *in.p.exact, *in.q.exact);

  // tightest: the smallest bound among those computed whose precondition holds, after dropping
  // any that lies below T_exact (see kBoundBelowTruthRelTol).
  std::vector<std::pair<std::string, double>> candidates{{"T1", b.T1}, {"T2", b.T2}};
  if (b.lemma2) candidates.emplace_back("lemma2", *b.lemma2);
  if (b.lemma3) candidates.emplace_back("lemma3", b.lemma3->bound);
  if (b.lemma4) candidates.emplace_back("lemma4", *b.lemma4);
  candidates.emplace_back("lemma4_tight", b.lemma4_tight);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [name, value] : candidates) {
    if (!(value >= b.T_exact * (1 - kBoundBelowTruthRelTol))) {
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

}  // namespace ppfxt::app
