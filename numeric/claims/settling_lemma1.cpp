// The claims of Lemma 1 ((4), (5)), Remark 1 ((8)) and Remark 2 ((9)): see
// numeric/claims/settling_lemma1.hpp, and numeric/proof/remark1_margin.hpp for where T1 and T2
// come close.
#include "numeric/claims/settling_lemma1.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "numeric/engine/campaign.hpp"
#include "numeric/engine/statistics.hpp"

#include "lemmas/lemma1.hpp"
#include "lemmas/remark1.hpp"
#include "numeric/proof/ball.hpp"
#include "numeric/proof/settling_truth.hpp"

namespace ppfxt::numeric::settling {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();
const char* const kTestFile = "tests/numeric/claims/settling_lemma1_test.cpp";

std::string test_name(const char* name) { return std::string(kTestFile) + ":" + name; }

/// ln T2 - ln T1 and 1 - T1/(k T2) of the printed (5), (8) at a double point, in Arb balls at
/// `bits` (exact inputs: the double parameters and the decimal k).
struct Remark1Balls {
  Ball margin, log_ratio;
};
Remark1Balls remark1_balls(const Params& s, const std::string& t2_factor, long bits) {
  BallPrecision precision(bits);
  const lemmas::SettlingParams<Ball> b{Ball(s.p),   Ball(s.q), Ball(s.mu1),
                                       Ball(s.mu2), Ball(0.0), Ball(s.tau)};
  const Ball t1 = lemmas::settling_time_lemma1(b);
  const Ball t2 = lemmas::settling_time_classical(b) * Ball::from_string(t2_factor);
  return {Ball(1) - t1 / t2, log(t2) - log(t1)};
}

/// A ball's midpoint as mp50 (for the tally and the report).
mp50 to_mp50(const Ball& b) { return mp50(b.midpoint_str(55)); }

Bound lemma1_bound() {
  return {[](const Params& s) { return lemmas::settling_time_lemma1(s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma1(m); },
          [](const Params& s) { return lemmas::settling_time_lemma1(s); }};
}

ClaimResult claim_lemma1_valid(const RunContext& ctx) {
  const auto t = check_bound_vs_truth(ctx, ctx.samples_or(20'000), sample_truth_params,
                                      lemma1_bound(), lift_plain);
  return result_from_tally(
      t, fmt::format("T1 >= T_exact on {} samples; smallest (T1-T_exact)/T1 = {:.3g}; {} rechecked "
                     "at 50 digits",
                     t.samples(), t.worst_relative_margin(), t.rechecks()));
}

/// Points above V_res where the drift is checked: V_res (1 + f) for these f.
constexpr double kDriftOffsets[] = {0.0, 1e-12, 1e-6, 1e-2, 1.0, 1e3, 1e9};

struct ResidualAcc {
  MarginTally drift{Strictness::strict};
  std::uint64_t reached = 0, not_reached = 0;
  nlohmann::json unreached = nullptr;  ///< the lowest-index sample whose T_exact is not finite
  std::uint64_t unreached_index = 0;
  /// Keeps `point` (sample i) as `unreached` when it is the lowest-index one so far.
  void keep_unreached(std::uint64_t i, const nlohmann::json& point) {
    if (unreached.is_null() || i < unreached_index) {
      unreached = point;
      unreached_index = i;
    }
  }
  void merge(const ResidualAcc& o) {
    drift.merge(o.drift);
    reached += o.reached;
    not_reached += o.not_reached;
    if (!o.unreached.is_null()) keep_unreached(o.unreached_index, o.unreached);
  }
  nlohmann::json state() const {
    return {{"drift", drift.state()},
            {"reached", reached},
            {"not_reached", not_reached},
            {"unreached", unreached},
            {"unreached_index", unreached_index}};
  }
  void load_state(const nlohmann::json& j) {
    drift.load_state(j.at("drift"));
    reached = j.at("reached").get<std::uint64_t>();
    not_reached = j.at("not_reached").get<std::uint64_t>();
    unreached = j.at("unreached");
    unreached_index = j.at("unreached_index").get<std::uint64_t>();
  }
};

/// Identity tolerance at 50 digits for (9) == (5): sin(l pi) near l -> 1 loses up to
/// log10(1/(1-l)) <= 16 digits of the 50 (1 - l >= 1e-16 for double inputs), so agreement to
/// 1e-30 shows the identity with head-room.
const mp50 kReflectionMp50Tol("1e-30");
/// Samples of Remark 2 evaluated at 50 digits (Gamma at 50 digits is the cost).
constexpr std::uint64_t kReflectionMp50Samples = 2'000;

struct ReflectionAcc {
  DeviationStats ulps_double, rel_mp50;
  void merge(const ReflectionAcc& o) {
    ulps_double.merge(o.ulps_double);
    rel_mp50.merge(o.rel_mp50);
  }
  nlohmann::json state() const {
    return {{"ulps_double", ulps_double.state()}, {"rel_mp50", rel_mp50.state()}};
  }
  void load_state(const nlohmann::json& j) {
    ulps_double.load_state(j.at("ulps_double"));
    rel_mp50.load_state(j.at("rel_mp50"));
  }
};

}  // namespace

void Remark1Acc::merge(const Remark1Acc& o) {
  tally.merge(o.tally);
  tight_samples += o.tight_samples;
}
nlohmann::json Remark1Acc::state() const {
  return {{"tally", tally.state()}, {"tight_samples", tight_samples}};
}
void Remark1Acc::load_state(const nlohmann::json& j) {
  tally.load_state(j.at("tally"));
  tight_samples = j.at("tight_samples").get<std::uint64_t>();
}

Remark1Acc check_t1_lt_t2(const RunContext& ctx, std::uint64_t n, const std::string& t2_factor) {
  const double k = std::stod(t2_factor);
  if (!(k > 0) || !std::isfinite(k)) {
    throw std::invalid_argument("check_t1_lt_t2: t2_factor must be a positive decimal");
  }
  return run_campaign(
      ctx, n, [] { return Remark1Acc{}; },
      [&](std::uint64_t i, SampleStream& rng, Remark1Acc& a) {
        bool tight = false;
        const Params s = sample_remark1(rng, &tight);
        if (tight) ++a.tight_samples;
        // 1 - T1/(k T2) > 0 <=> T1 < k T2, from the printed (5) and (8).
        const double margin =
            1 - lemmas::settling_time_lemma1(s) / (k * lemmas::settling_time_classical(s));
        auto point = [&] {
          auto j = params_json(s);
          j.erase("mu3");
          j["index"] = i;
          j["l"] = lemmas::reflection_l(s.p, s.q);
          j["tight_stratum"] = tight;
          return j;
        };
        // The recheck: the same printed formulas in Arb, 192 bits, then 704 bits where the ball
        // still contains 0; a ball that contains 0 even then is unresolved (counted; reported).
        const auto recheck = [&] {
          Ball m = remark1_balls(s, t2_factor, kRemark1RecheckBits).margin;
          if (m.contains_zero()) m = remark1_balls(s, t2_factor, kRemark1RecheckBitsHigh).margin;
          if (m.contains_zero()) return Rechecked::unresolved();
          return Rechecked(to_mp50(m));
        };
        a.tally.add(margin, 1.0, recheck, point, i);
      });
}

void Remark1DecompositionAcc::merge(const Remark1DecompositionAcc& o) {
  term1.merge(o.term1);
  term2.merge(o.term2);
  tau_part.merge(o.tau_part);
  identity.merge(o.identity);
}
nlohmann::json Remark1DecompositionAcc::state() const {
  return {{"term1", term1.state()},
          {"term2", term2.state()},
          {"tau_part", tau_part.state()},
          {"identity", identity.state()}};
}
void Remark1DecompositionAcc::load_state(const nlohmann::json& j) {
  term1.load_state(j.at("term1"));
  term2.load_state(j.at("term2"));
  tau_part.load_state(j.at("tau_part"));
  identity.load_state(j.at("identity"));
}

Remark1Decomposition remark1_decomposition() {
  return {[](const Params& s) { return remark1_log_ratio(s); },
          [](const ParamsMp& m) { return remark1_log_ratio(m); }};
}

Remark1DecompositionAcc check_remark1_decomposition(const RunContext& ctx, std::uint64_t n,
                                                    const Remark1Decomposition& d) {
  return run_campaign(
      ctx, n, [] { return Remark1DecompositionAcc{}; },
      [&](std::uint64_t i, SampleStream& rng, Remark1DecompositionAcc& a) {
        const Params s = sample_remark1(rng);
        const Remark1LogRatio<double> r = d.value(s);
        auto point = [&] {
          auto j = params_json(s);
          j.erase("mu3");
          j["index"] = i;
          j["l"] = lemmas::reflection_l(s.p, s.q);
          j["term1"] = r.term1;
          j["term2"] = r.term2;
          j["tau_part"] = r.tau_part;
          return j;
        };
        const auto mp = [&] { return d.value_mp(lemmas::convert<mp50>(s)); };
        // term1 is a difference: its relative margin is taken against the size of its terms, so
        // its rounding (a few ulps of them: log1p, log, a product, a difference) stays far below
        // the near-miss threshold and only a 50-digit term1 < 0 is a witness.
        a.term1.add(
            r.term1, std::max(r.term1_terms, std::numeric_limits<double>::min()),
            [&] { return mp().term1; }, point, i);
        a.term2.add(
            r.term2, std::abs(r.term2), [&] { return mp().term2; }, point, i);
        a.tau_part.add(
            r.tau_part, std::abs(r.tau_part), [&] { return mp().tau_part; }, point, i);
        if (i % kRemark1IdentityStride == 0) {
          // ln T2 - ln T1 of the printed (5), (8) in Arb at 192 bits (radius far below the
          // allowance), against the decomposition at 50 digits.
          BallPrecision precision(kRemark1RecheckBits);
          const lemmas::SettlingParams<Ball> b{Ball(s.p),   Ball(s.q), Ball(s.mu1),
                                               Ball(s.mu2), Ball(0.0), Ball(s.tau)};
          const Ball ln1 = log(lemmas::settling_time_lemma1(b));
          const Ball ln2 = log(lemmas::settling_time_classical(b));
          const mp50 scale = 1 + abs(to_mp50(ln1)) + abs(to_mp50(ln2));
          a.identity.add(d.value_mp(lemmas::convert<mp50>(s)).total(), to_mp50(ln2 - ln1), scale,
                         point, i);
        }
      });
}

ClaimResult check_residual_set(const RunContext& ctx, const Formula& level) {
  const std::uint64_t n = ctx.samples_or(20'000);
  const auto acc = run_campaign(
      ctx, n, [] { return ResidualAcc{}; },
      [&](std::uint64_t i, SampleStream& rng, ResidualAcc& a) {
        const Params s = sample_truth_params(rng);
        const double v_res = level.value(s);
        for (double f : kDriftOffsets) {
          // Margin: -(dV/dt)/(mu1 V^p + mu2 V^q) = 1 - mu3/(mu1 V^p + mu2 V^q) > 0, through
          // logarithms (V^q overflows double for large q).
          const double log_v = std::log(v_res) + std::log1p(f);
          const double a1 = std::log(s.mu1) + s.p * log_v, a2 = std::log(s.mu2) + s.q * log_v;
          const double log_pos = std::max(a1, a2) + std::log1p(std::exp(-std::abs(a1 - a2)));
          a.drift.add(
              -std::expm1(std::log(s.mu3) - log_pos), 1.0,
              [&] {
                const ParamsMp m = lemmas::convert<mp50>(s);
                const mp50 vm = level.value_mp(m) * (1 + mp50(f));
                const mp50 pos = m.mu1 * pow(vm, m.p) + m.mu2 * pow(vm, m.q);
                return mp50(-lemmas::comparison_rhs(m, vm) / pos);
              },
              [&] {
                auto j = params_json(s);
                j["index"] = i;
                j["V_over_V_res"] = 1 + f;
                return j;
              },
              i);
        }
        const double T = settling_time_exact(s);
        if (std::isfinite(T) && T > 0) {
          ++a.reached;
        } else {
          ++a.not_reached;
          a.keep_unreached(i, params_json(s));
        }
      });
  ClaimResult r = result_from_tally(
      acc.drift,
      fmt::format("reached (T_exact finite) on {}/{} samples; drift < 0 at V_res and above at {} "
                  "points, smallest relative margin {:.3g}; {} rechecked at 50 digits",
                  acc.reached, acc.reached + acc.not_reached, acc.drift.samples(),
                  acc.drift.worst_relative_margin(), acc.drift.rechecks()));
  r.samples = acc.reached + acc.not_reached;
  r.worst["reached"] = acc.reached;
  if (acc.not_reached > 0) {
    r.verdict = Verdict::fails;
    r.witness = {{"not_reached", acc.not_reached}, {"point", acc.unreached}};
  }
  return r;
}

ClaimResult check_remark1(const RunContext& ctx, const std::string& t2_factor) {
  const Remark1Acc a = check_t1_lt_t2(ctx, ctx.samples_or(10'000'000), t2_factor);
  ClaimResult r = result_from_tally(a.tally, "");
  const nlohmann::json w = a.tally.worst();
  const double smallest = w.value("relative_margin", kInf);  // 1 - T1/T2 at the worst point
  r.tight = {{"smallest_1_minus_T1_over_T2", smallest},
             {"where", w.value("point", nlohmann::json::object())},
             {"infimum_T2_over_T1", 1.0},
             {"attained", false},
             {"approached_when",
              "min(l,1-l) -> 0 (l=(1-p)/(q-p)), tau -> 1, mu1/mu2 near 1; see claim "
              "remark1.log_ratio_decomposition: ln(T2/T1) = [ln(1+l(rho-1)) - l ln rho] + "
              "[ln(sin(pi m)/(pi m)) - ln(1-m)] + m ln(1/tau), m = min(l,1-l), rho = mu1/mu2"}};
  r.worst["unresolved_at_200_digits"] = a.tally.unresolved();
  r.worst["tight_stratum_samples"] = a.tight_samples;
  r.evidence = fmt::format(
      "T1 of (5) < {}T2 of (8), both as printed, on {} samples ({} placed where T2/T1 -> 1); {} "
      "near misses (1 - T1/T2 < 1e-9) rechecked with the printed formulas in Arb balls at 57 "
      "digits (211 where 57 cannot decide; {} undecided at 211){}; smallest 1 - T1/T2 = {:.3g} at "
      "p={}, q={}, tau={}",
      t2_factor == "1" ? "" : t2_factor + " ", a.tally.samples(), a.tight_samples,
      a.tally.rechecks(), a.tally.unresolved(),
      a.tally.violations() ? fmt::format("; {} counterexamples", a.tally.violations()) : "",
      smallest, w.value("point", nlohmann::json::object()).value("p", 0.0),
      w.value("point", nlohmann::json::object()).value("q", 0.0),
      w.value("point", nlohmann::json::object()).value("tau", 0.0));
  return r;
}

ClaimResult check_remark1_decomposition(const RunContext& ctx, const Remark1Decomposition& d) {
  const auto a = check_remark1_decomposition(ctx, ctx.samples_or(1'000'000), d);
  ClaimResult r;
  r.samples = a.term1.samples();
  r.rechecks =
      a.term1.rechecks() + a.term2.rechecks() + a.tau_part.rechecks() + a.identity.points();
  r.worst = {{"term1", a.term1.worst()},
             {"term2", a.term2.worst()},
             {"tau_part", a.tau_part.worst()},
             {"identity_mp50", a.identity.json()}};
  const std::pair<const char*, const MarginTally*> parts[] = {
      {"term1 >= 0", &a.term1}, {"term2 > 0", &a.term2}, {"tau part >= 0", &a.tau_part}};
  for (const auto& [what, t] : parts) {
    if (t->violations() > 0 && r.witness.is_null()) {
      r.witness = t->witness();
      r.witness["part"] = what;
    }
  }
  if (!a.identity.ok() && r.witness.is_null()) {
    r.witness = a.identity.json();
    r.witness["part"] = "term1 + term2 + tau part = ln T2 - ln T1";
  }
  const bool unresolved = a.term1.unresolved() + a.term2.unresolved() + a.tau_part.unresolved() > 0;
  r.verdict = !r.witness.is_null() ? Verdict::fails
              : unresolved         ? Verdict::undecided
                                   : Verdict::holds;
  r.evidence = fmt::format(
      "on {} samples: term1 >= 0 (smallest relative {:.3g}, {} rechecked at 50 digits), term2 > 0 "
      "(smallest {:.3g}), m ln(1/tau) >= 0; the sum equals ln T2 - ln T1 of the printed (5), (8) "
      "at 50 digits on {} samples ({} disagree; worst {:.3g} of the 1e-40 allowance){}",
      a.term1.samples(), a.term1.worst_relative_margin(), a.term1.rechecks(),
      a.term2.worst().value("margin", 0.0), a.identity.points(), a.identity.disagreements(),
      a.identity.json().value("deviation_over_allowance", 0.0),
      r.witness.is_null() ? "" : fmt::format("; fails: {}", r.witness["part"].get<std::string>()));
  return r;
}

ClaimResult check_reflection(const RunContext& ctx, const Formula& reflection) {
  const std::uint64_t n = ctx.samples_or(1'000'000);
  const std::uint64_t n_mp = std::min(n, kReflectionMp50Samples);
  const auto acc = run_campaign(
      ctx, n, [] { return ReflectionAcc{}; },
      [&](std::uint64_t i, SampleStream& rng, ReflectionAcc& a) {
        const Params s = sample_remark1(rng);
        const double t5 = lemmas::settling_time_lemma1(s);
        const double t9 = reflection.value(s);
        auto point = [&] {
          auto j = params_json(s);
          j.erase("mu3");
          j["index"] = i;
          j["l"] = lemmas::reflection_l(s.p, s.q);
          j["T1_5"] = t5;
          j["T1_9"] = t9;
          return j;
        };
        a.ulps_double.add(std::abs(t9 - t5) / (std::abs(t5) * kEps), point, i);
        if (i < n_mp) {
          const ParamsMp m = lemmas::convert<mp50>(s);
          const mp50 m5 = lemmas::settling_time_lemma1(m), m9 = reflection.value_mp(m);
          a.rel_mp50.add(static_cast<double>(abs(m9 - m5) / m5), point, i);
        }
      });
  ClaimResult r;
  r.samples = acc.ulps_double.samples;
  r.rechecks = acc.rel_mp50.samples;
  const bool ok = acc.rel_mp50.max_dev <= static_cast<double>(kReflectionMp50Tol);
  r.verdict = ok ? Verdict::holds : Verdict::fails;
  r.worst = {{"max_deviation_double_ulps", acc.ulps_double.max_dev},
             {"where_double", acc.ulps_double.where},
             {"max_relative_deviation_mp50", acc.rel_mp50.max_dev},
             {"where_mp50", acc.rel_mp50.where}};
  if (!ok) r.witness = acc.rel_mp50.where;
  r.evidence = fmt::format(
      "(9) == (5): max relative deviation {:.3g} at 50 digits ({} samples); in double {:.3g} ulps "
      "({} samples; the largest near l -> 1, where sin(l pi) is ill-conditioned)",
      acc.rel_mp50.max_dev, acc.rel_mp50.samples, acc.ulps_double.max_dev, acc.ulps_double.samples);
  return r;
}

Formula residual_level_lemma1() {
  return {[](const Params& s) { return lemmas::residual_bound_lemma1(s); },
          [](const ParamsMp& m) { return lemmas::residual_bound_lemma1(m); }};
}
Formula reflection_form_remark2() {
  return {[](const Params& s) { return lemmas::settling_time_lemma1_reflection(s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma1_reflection(m); }};
}

void register_lemma1_claims(Registry& r) {
  r.add({"lemma1.valid_bound", "Lemma 1, (5)",
         "T <= T1 = max{Gamma(l)Gamma(1-l)/(mu1(q-p)) (mu1/(tau mu2))^l, "
         "Gamma(l)Gamma(1-l)/(tau mu1(q-p)) (tau mu1/mu2)^l}",
         kBoundVsTruthTest, claim_lemma1_valid});
  r.add({"lemma1.residual_set", "Lemma 1, (4)",
         "the residual set F_x = {V <= min{(mu3/((1-tau)mu1))^(1/p), (mu3/((1-tau)mu2))^(1/q)}} is "
         "reached in finite time and kept",
         test_name("ClaimsSettling.ResidualSetCatchesLevelBelowEquilibrium"),
         [](const RunContext& c) { return check_residual_set(c); }});
  r.add({"remark1.t1_lt_t2", "Remark 1, (8)",
         "T1 < T2 = 1/(tau mu1 (1-p)) + 1/(tau mu2 (q-1)) for 0<p<1<q, tau in (0,1), mu1, mu2 > 0",
         test_name("ClaimsSettling.Remark1CatchesSlightlySmallT2"),
         [](const RunContext& c) { return check_remark1(c); }});
  r.add({"remark1.log_ratio_decomposition", "Remark 1, (5), (8)",
         "ln(T2/T1) = [ln(1 + l(rho-1)) - l ln rho] + [ln(sin(pi m)/(pi m)) - ln(1-m)] + "
         "m ln(1/tau) (m = min(l, 1-l), rho = mu1/mu2), each part >= 0 and the second > 0",
         test_name("ClaimsSettling.Remark1DecompositionCatchesAWrongTerm"),
         [](const RunContext& c) { return check_remark1_decomposition(c); }});
  r.add({"remark2.reflection", "Remark 2, (9)",
         "with Gamma(l)Gamma(1-l) = pi/sin(l pi), T1 of (5) equals (9)",
         test_name("ClaimsSettling.Remark2CatchesPerturbedReflection"),
         [](const RunContext& c) { return check_reflection(c); }});
}

}  // namespace ppfxt::numeric::settling
