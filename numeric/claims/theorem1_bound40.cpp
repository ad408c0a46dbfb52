#include "numeric/claims/theorem1_bound40.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include <fmt/core.h>

#include "numeric/engine/campaign.hpp"
#include "numeric/engine/recheck.hpp"

namespace ppfxt::numeric::theorem1 {

using lemmas::Bound39Form;
using ppfxt::mp50;

namespace {

/// The two sides of (40) from (39): B_p = B1 + the Omega |.|^(1+p) term against mu1 V^h, B_q
/// likewise against mu2 V^h'.
template <class T>
std::array<T, 4> sides_40(const LawCase& c, const StatePoint& pt, const T& constant) {
  const T p = c.p.value<T>(), q = c.q.value<T>(), l1(c.gains.lambda1);
  const auto co =
      lemmas::bound39_coefficients(lemmas::gains_as<T>(c.gains), p, q, Bound39Form::corrected);
  const auto st = error_state<T>(c, pt);
  const auto br = lemmas::bound39_brackets(co, st, T(c.dbar1), p, q);
  const T om = abs(st.omega_hat - T(c.dbar1));
  const T om_p = om == 0 ? T(0) : T(pow(om, 1 + p)), om_q = om == 0 ? T(0) : T(pow(om, 1 + q));
  const auto s = lemmas::bound40_rates(co, l1, p, q, T(0.5), T(0), constant);
  const T V = lemmas::lyapunov_function(st, T(c.dbar1), l1);
  return {br.b1 + co.cp[lemmas::kOmega] * om_p, s.mu1 * pow(V, s.p),
          br.b2 + co.cq[lemmas::kOmega] * om_q, s.mu2 * pow(V, s.q)};
}

}  // namespace

ClaimResult check_40_from_39(const RunContext& ctx, std::uint64_t samples,
                             double (*power_mean_constant)(double)) {
  struct Acc {
    Acc() = default;
    MarginTally p, q;
    /// Gain sets for which the printed (39) gives mu1 <= 0 or mu2 <= 0, and the gain sets where
    /// that does not coincide with k11 <= (1+p)/2 or k12 <= (1+q)/2.
    std::uint64_t printed_nonpositive = 0, condition_mismatch = 0;
    void merge(const Acc& o) {
      p.merge(o.p);
      q.merge(o.q);
      printed_nonpositive += o.printed_nonpositive;
      condition_mismatch += o.condition_mismatch;
    }
    nlohmann::json state() const {
      return {{"p", p.state()},
              {"q", q.state()},
              {"printed_nonpositive", printed_nonpositive},
              {"condition_mismatch", condition_mismatch}};
    }
    void load_state(const nlohmann::json& j) {
      p.load_state(j.at("p"));
      q.load_state(j.at("q"));
      printed_nonpositive = j.at("printed_nonpositive").get<std::uint64_t>();
      condition_mismatch = j.at("condition_mismatch").get<std::uint64_t>();
    }
  };
  const auto constant_of = [&](double h) {
    return power_mean_constant ? power_mean_constant(h) : lemmas::power_mean_constant(h);
  };
  Acc acc = run_campaign(
      ctx, samples, [] { return Acc{}; },
      [&](std::uint64_t i, SampleStream& rng, Acc& a) {
        LawCase c = draw_law_case(rng);
        const double p = c.p.value<double>(), q = c.q.value<double>();
        if (rng.chance(0.25)) {  // balanced gains: the coefficients of (39) close to each other
          auto& g = c.gains;
          g.k21 = g.k11;
          g.k22 = g.k12;
          g.lambda2 = 2 * g.k11 / ((1 + p) * std::pow(g.lambda1, (1 + p) / 2));
          g.lambda3 = std::pow(2.0, q) * g.k12 / std::pow(g.lambda1, (1 + q) / 2);
        }
        StatePoint pt = draw_state(rng, c.dbar1);
        if (rng.chance(0.3)) {  // equal chi_j: where the power-mean step is tight
          const double chi = rng.log_uniform(1e-4, 1e4);
          for (std::size_t j = 0; j < lemmas::kOmega; ++j) {
            pt.x[j] = std::copysign(std::sqrt(2 * chi), pt.x[j]);
          }
          pt.x[lemmas::kOmega] =
              std::copysign(std::sqrt(2 * c.gains.lambda1 * chi), pt.x[lemmas::kOmega]);
        }
        const double k = constant_of((1 + q) / 2);
        // The printed (39)'s mu1, mu2 against the condition k11 > (1+p)/2, k12 > (1+q)/2.
        const auto pc = lemmas::bound39_coefficients(c.gains, p, q, Bound39Form::printed);
        const auto ps = lemmas::bound40_rates(pc, c.gains.lambda1, p, q, 0.5, 0.0, k);
        const bool printed_positive = ps.mu1 > 0 && ps.mu2 > 0;
        if (!printed_positive) ++a.printed_nonpositive;
        if (printed_positive != (c.gains.k11 > (1 + p) / 2 && c.gains.k12 > (1 + q) / 2)) {
          ++a.condition_mismatch;
        }
        const auto d = sides_40<double>(c, pt, k);
        const auto json = [&] {
          return nlohmann::json{{"case", case_json(c)}, {"state", point_json(pt)}};
        };
        a.p.add(
            d[0] - d[1], d[0] + d[1],
            [&] {
              const auto m = sides_40<mp50>(c, pt, mp50(k));
              return mp50(m[0] - m[1]);
            },
            json, i);
        a.q.add(
            d[2] - d[3], d[2] + d[3],
            [&] {
              const auto m = sides_40<mp50>(c, pt, mp50(k));
              return mp50(m[2] - m[3]);
            },
            json, i);
      });
  ClaimResult r;
  r.samples = acc.p.samples();
  r.rechecks = acc.p.rechecks() + acc.q.rechecks();
  r.worst = {{"p_side", acc.p.worst()}, {"q_side", acc.q.worst()}};
  if (acc.p.violations() + acc.q.violations() > 0) {
    r.verdict = Verdict::fails;
    r.witness = acc.p.violations() ? acc.p.witness() : acc.q.witness();
    r.evidence = fmt::format(
        "(40) does not follow from (39) with these mu1, mu2: {} of {} samples violate the "
        "|x|^(1+p) side, {} the |x|^(1+q) side",
        acc.p.violations(), r.samples, acc.q.violations());
    return r;
  }
  if (acc.p.unresolved() + acc.q.unresolved() > 0) {
    r.verdict = Verdict::undecided;
    r.evidence = fmt::format(
        "(40) from (39): no counterexample, but {} near misses of {} samples whose sign 200 digits "
        "could not decide",
        acc.p.unresolved() + acc.q.unresolved(), r.samples);
    return r;
  }
  r.verdict = Verdict::holds;
  r.worst["printed_39_mu_nonpositive"] = acc.printed_nonpositive;
  r.worst["printed_39_mu_nonpositive_not_the_gain_condition"] = acc.condition_mismatch;
  r.evidence = fmt::format(
      "(40) follows from the corrected (39) at {} sampled gains and states (worst relative "
      "margins {:.3g}, {:.3g}) with mu1 = 2^h min c'_j ((17) with h = (1+p)/2 <= 1) and mu2 = 2^h' "
      "5^(1-h') min d'_j ((17) with h = 2/(1+q) <= 1 applied to chi_k^((1+q)/2), h' = (1+q)/2: "
      "theorem1.bound40.lemma6_substitution); the printed (39) gives mu1 or mu2 <= 0 for {} of "
      "the {} sampled gain sets, and that differs from k11 <= (1+p)/2 or k12 <= (1+q)/2 "
      "(theorem1.gain_condition) for {} of them",
      r.samples, acc.p.worst_relative_margin(), acc.q.worst_relative_margin(),
      acc.printed_nonpositive, r.samples, acc.condition_mismatch);
  return r;
}

}  // namespace ppfxt::numeric::theorem1
