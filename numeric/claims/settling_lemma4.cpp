// The claims of Lemma 4 ((14)-(15)): see numeric/claims/settling_lemma4.hpp.
#include "numeric/claims/settling_lemma4.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "numeric/engine/campaign.hpp"
#include "numeric/engine/statistics.hpp"

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma2.hpp"
#include "lemmas/lemma3.hpp"
#include "lemmas/lemma4.hpp"
#include "lemmas/rational.hpp"
#include "numeric/claims/settling_lemma2_3.hpp"
#include "numeric/proof/settling_truth.hpp"

namespace ppfxt::numeric::settling {

namespace {

const char* const kTestFile = "tests/numeric/claims/settling_lemma4_test.cpp";

std::string test_name(const char* name) { return std::string(kTestFile) + ":" + name; }

/// Scale of (14) and of the tight bound: the larger full integral of (5).
double lemma4_scale(const Params& s) { return lemmas::settling_time_lemma1(s); }

thread_local lemmas::Ratio current_p{1, 2}, current_q{3, 2};

ParamSampler lemma4_sampler() {
  return [](SampleStream& rng) {
    const RationalSample r = sample_lemma4(rng);
    current_p = r.p;
    current_q = r.q;
    return r.s;
  };
}
ParamLift lemma4_lift() {
  return [](const Params& s) { return lift_rational(s, current_p, current_q); };
}

Bound lemma4_printed() {
  return {[](const Params& s) { return lemmas::settling_time_lemma4(s, current_p, current_q); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma4(m, current_p, current_q); },
          lemma4_scale};
}
Bound lemma4_tight() {
  return {[](const Params& s) { return lemmas::settling_time_lemma4_tight(s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma4_tight(m); }, lemma4_scale};
}

ClaimResult claim_lemma4_printed_valid(const RunContext& ctx) {
  const auto t = check_bound_vs_truth(ctx, ctx.samples_or(10'000), lemma4_sampler(),
                                      lemma4_printed(), lemma4_lift());
  return result_from_tally(
      t, fmt::format("max{{T5,T6}} of (14) as printed >= T_exact on {} samples (p = p2/p1, q = "
                     "q2/q1, naturals <= {}); smallest relative margin {:.3g}; {} rechecked",
                     t.samples(), kLemma4MaxDen * kLemma4MaxQ, t.worst_relative_margin(),
                     t.rechecks()));
}

ClaimResult claim_lemma4_tight_valid(const RunContext& ctx) {
  const auto t = check_bound_vs_truth(ctx, ctx.samples_or(10'000), lemma4_sampler(), lemma4_tight(),
                                      lemma4_lift());
  return result_from_tally(
      t, fmt::format("the tight bound (I_ef with tau mu1 / tau mu2) >= T_exact on {} samples; "
                     "smallest relative margin {:.3g}; {} rechecked",
                     t.samples(), t.worst_relative_margin(), t.rechecks()));
}

/// Near-miss threshold of printed (14) against the tight bound: both come from the same
/// tanh-sinh power integrals (lemmas/power_integral.hpp, error ~1e-15 of the full integral), so
/// 1e-11 of the scale leaves four decades of head-room.
constexpr double kLemma4NearMissRel = 1e-11;

struct PrintedTightAcc {
  MarginTally above{Strictness::non_strict, kLemma4NearMissRel};
  RatioStats ratio;
  void merge(const PrintedTightAcc& o) {
    above.merge(o.above);
    ratio.merge(o.ratio);
  }
  nlohmann::json state() const { return {{"above", above.state()}, {"ratio", ratio.state()}}; }
  void load_state(const nlohmann::json& j) {
    above.load_state(j.at("above"));
    ratio.load_state(j.at("ratio"));
  }
};

PrintedTightAcc sample_printed_vs_tight(const RunContext& ctx, std::uint64_t n,
                                        const Formula& tight) {
  return run_campaign(
      ctx, n, [] { return PrintedTightAcc{}; },
      [&](std::uint64_t i, SampleStream& rng, PrintedTightAcc& a) {
        const RationalSample r = sample_lemma4(rng);
        const double pr = lemmas::settling_time_lemma4(r.s, r.p, r.q);
        const double ti = tight.value(r.s);
        auto point = [&] {
          auto j = params_json(r.s);
          j["index"] = i;
          j["p_ratio"] = r.p.str();
          j["q_ratio"] = r.q.str();
          j["printed"] = pr;
          j["tight"] = ti;
          return j;
        };
        a.above.add(
            pr - ti, lemma4_scale(r.s),
            [&] {
              const ParamsMp m = lift_rational(r.s, r.p, r.q);
              return mp50(lemmas::settling_time_lemma4(m, r.p, r.q) - tight.value_mp(m));
            },
            point, i);
        a.ratio.add(pr / ti, pr - ti > kLemma4NearMissRel * lemma4_scale(r.s), point, i);
      });
}

/// Agreement asked of the tight bound with Lemma 2/3 (the same integral, by quadrature vs closed
/// form), relative to the scale of the cancelling terms: 1e-10 in double (quadrature at
/// sqrt(eps) tolerance; measured up to 4.3e-12 on 1e4 samples), 1e-35 at 50 digits.
constexpr double kTightVsClosedFormRel = 1e-10;
const mp50 kTightVsClosedFormMp50("1e-35");
constexpr std::uint64_t kWithLemma23Mp50Samples = 50;

struct WithLemma23Acc {
  DeviationStats tight_dev, tight_dev_mp;
  RatioStats printed_ratio;
  void merge(const WithLemma23Acc& o) {
    tight_dev.merge(o.tight_dev);
    tight_dev_mp.merge(o.tight_dev_mp);
    printed_ratio.merge(o.printed_ratio);
  }
  nlohmann::json state() const {
    return {{"tight_dev", tight_dev.state()},
            {"tight_dev_mp", tight_dev_mp.state()},
            {"printed_ratio", printed_ratio.state()}};
  }
  void load_state(const nlohmann::json& j) {
    tight_dev.load_state(j.at("tight_dev"));
    tight_dev_mp.load_state(j.at("tight_dev_mp"));
    printed_ratio.load_state(j.at("printed_ratio"));
  }
};

/// The Lemma 4 finding of lemma4.printed_vs_tight (verdict loose), with the sampled ratio range
/// `ratio` (RatioStats::json) and numbers at the paper's exponents p = 3/5, q = 5/3.
Finding lemma4_finding(const nlohmann::json& ratio) {
  const lemmas::Ratio p = lemmas::Ratio::make(3, 5), q = lemmas::Ratio::make(5, 3);
  const Params s{0.6, 5.0 / 3.0, 1.0, 1.0, 0.5, 0.5};
  const double pr = lemmas::settling_time_lemma4(s, p, q);
  const double ti = lemmas::settling_time_lemma4_tight(s);
  const double te = settling_time_exact(s);
  const double t1 = lemmas::settling_time_lemma1(s);
  return {
      "Lemma 4",
      "I_ef in (14)-(15) is printed with mu1, mu2, but T5 integrates the split (6) "
      "(coefficients tau mu1, mu2) and T6 the split (7) (mu1, tau mu2): the subtracted "
      "integrals are too small, so the printed bound is valid but looser than what the proof "
      "gives",
      fmt::format("printed/tight from {:.6g} to {:.6g} on {} samples (claim "
                  "lemma4.printed_vs_tight); p=3/5, q=5/3, mu1=mu2=1, mu3=0.5, tau=0.5: printed "
                  "max{{T5,T6}} = {:.10g}, with tau mu1 / tau mu2 in I_ef = {:.10g}, T1 = "
                  "{:.10g}, T_exact = {:.10g}",
                  ratio.value("min_ratio", 0.0), ratio.value("max_ratio", 0.0),
                  ratio.value("samples", 0), pr, ti, t1, te)};
}

}  // namespace

ClaimResult check_printed_vs_tight(const RunContext& ctx, const Formula& tight) {
  const auto acc = sample_printed_vs_tight(ctx, ctx.samples_or(20'000), tight);
  ClaimResult r = result_from_tally(
      acc.above,
      fmt::format("printed (14) >= tight on {} samples; printed/tight from {:.6g} to {:.6g} "
                  "(geometric mean {:.6g}); strictly above on {}",
                  acc.above.samples(), acc.ratio.min_ratio, acc.ratio.max_ratio,
                  acc.ratio.geometric_mean(), acc.ratio.strictly_above));
  if (r.verdict != Verdict::fails && acc.ratio.strictly_above > 0) r.verdict = Verdict::loose;
  r.tight = acc.ratio.json();
  r.tight["tight_bound"] =
      "max{ int_{R6}^inf dV/(tau mu1 V^p + mu2 V^q), int_{R7}^inf dV/(mu1 V^p + tau mu2 V^q) }";
  return r;
}
ClaimResult check_with_lemma23(const RunContext& ctx, const Formula& tight) {
  const std::uint64_t n = ctx.samples_or(10'000);
  const auto acc = run_campaign(
      ctx, n, [] { return WithLemma23Acc{}; },
      [&](std::uint64_t i, SampleStream& rng, WithLemma23Acc& a) {
        // p = p2/p1 and q = a - (a-1) p = (a p1 - (a-1) p2)/p1; a = 2 is Lemma 2 (p + q = 2).
        const int a_ = static_cast<int>(rng.integer(2, kLemma3MaxA));
        const auto p1 = rng.integer(2, kLemma4MaxDen);
        const auto p2 = rng.integer(1, p1 - 1);
        const lemmas::Ratio p = lemmas::Ratio::make(p2, p1);
        const lemmas::Ratio q = lemmas::Ratio::make(a_ * p1 - (a_ - 1) * p2, p1);
        Params s = sample_truth_params(rng);
        s.p = p.value<double>();
        s.q = q.value<double>();
        s.mu3 = mu3_for_residual(s.p, s.mu1, s.tau,
                                 rng.log_uniform(1 / kResidualDecades, kResidualDecades));
        const double closed =
            a_ == 2 ? lemmas::settling_time_lemma2(s) : lemmas::settling_time_lemma3(a_, s);
        const double scale = a_ == 2 ? lemma2_scale(s) : lemma3_scale(a_, s);
        const double ti = tight.value(s);
        const double pr = lemmas::settling_time_lemma4(s, p, q);
        auto point = [&] {
          auto j = params_json(s);
          j["index"] = i;
          j["a"] = a_;
          j["p_ratio"] = p.str();
          j["q_ratio"] = q.str();
          j["closed_form"] = closed;
          j["tight"] = ti;
          j["printed"] = pr;
          return j;
        };
        a.tight_dev.add(std::abs(ti - closed) / scale, point, i);
        a.printed_ratio.add(pr / closed, pr - closed > kTightVsClosedFormRel * scale, point, i);
        if (i < kWithLemma23Mp50Samples) {
          const ParamsMp m = lift_rational(s, p, q);
          const mp50 cm =
              a_ == 2 ? lemmas::settling_time_lemma2(m) : lemmas::settling_time_lemma3(a_, m);
          const mp50 tm = tight.value_mp(m);
          a.tight_dev_mp.add(static_cast<double>(abs(tm - cm) / mp50(scale)), point, i);
        }
      });
  ClaimResult r;
  r.samples = acc.tight_dev.samples;
  r.rechecks = acc.tight_dev_mp.samples;
  const bool tight_ok = acc.tight_dev.max_dev <= kTightVsClosedFormRel &&
                        acc.tight_dev_mp.max_dev <= static_cast<double>(kTightVsClosedFormMp50);
  const bool printed_equal = acc.printed_ratio.strictly_above == 0;
  r.verdict = printed_equal ? Verdict::holds : (tight_ok ? Verdict::misprint : Verdict::fails);
  r.worst = {{"tight_vs_lemma2_3_max_dev", acc.tight_dev.max_dev},
             {"tight_vs_lemma2_3_max_dev_mp50", acc.tight_dev_mp.max_dev},
             {"where", acc.tight_dev.where}};
  r.tight = {{"printed_over_lemma2_3", acc.printed_ratio.json()},
             {"tight_equals_lemma2_3", tight_ok}};
  if (!tight_ok) {  // the tight bound itself is off: its worst deviation is the witness
    r.witness = acc.tight_dev.where;
    r.witness["tight_vs_lemma2_3_dev"] = acc.tight_dev.max_dev;
  } else if (!printed_equal) {
    r.witness = acc.printed_ratio.at_max;
    r.findings.push_back(Finding{
        "Lemma 4",
        "under the preconditions of Lemma 2 (p+q=2) or Lemma 3 ((a-1)p+q=a) the printed (14)-(15) "
        "does not reduce to Lemma 2 / Lemma 3; with tau mu1 / tau mu2 in I_ef it does",
        fmt::format("claim lemma4.with_lemma2_3, {} samples: printed/(Lemma 2/3) up to {:.6g}, "
                    "strictly above on {}; the corrected bound equals Lemma 2/3 to {:.3g} "
                    "(double) and {:.3g} (50 digits) of the scale",
                    acc.printed_ratio.n, acc.printed_ratio.max_ratio,
                    acc.printed_ratio.strictly_above, acc.tight_dev.max_dev,
                    acc.tight_dev_mp.max_dev)});
  }
  r.evidence = fmt::format(
      "under p+q=2 / (a-1)p+q=a ({} samples): tight == Lemma 2/3 to {:.3g} (double) and {:.3g} "
      "(50 digits) of the scale; printed (14) exceeds them by a factor up to {:.6g} (geometric "
      "mean {:.6g}), strictly on {}",
      acc.tight_dev.samples, acc.tight_dev.max_dev, acc.tight_dev_mp.max_dev,
      acc.printed_ratio.max_ratio, acc.printed_ratio.geometric_mean(),
      acc.printed_ratio.strictly_above);
  return r;
}

Formula tight_bound_lemma4() {
  return {[](const Params& s) { return lemmas::settling_time_lemma4_tight(s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma4_tight(m); }};
}

void register_lemma4_claims(Registry& r) {
  r.add({"lemma4.printed_valid", "Lemma 4, (14)-(15)",
         "if p = p2/p1, q = q2/q1 (naturals), T <= max{T5, T6} (I_ef as printed)",
         kBoundVsTruthTest, claim_lemma4_printed_valid});
  r.add(
      {"lemma4.tight_valid", "Lemma 4, (14)-(15)",
       "T <= max{T5, T6} with I_ef carrying the split coefficients (tau mu1, mu2) / (mu1, tau mu2)",
       kBoundVsTruthTest, claim_lemma4_tight_valid});
  r.add({"lemma4.printed_vs_tight", "Lemma 4, (14)-(15)",
         "Lemma 4 as printed against the bound its proof gives",
         test_name("ClaimsSettling.Lemma4PrintedVsTightCatchesTightAbovePrinted"),
         [](const RunContext& ctx) {
           ClaimResult res = check_printed_vs_tight(ctx);
           if (res.verdict == Verdict::loose) res.findings.push_back(lemma4_finding(res.tight));
           return res;
         }});
  r.add({"lemma4.with_lemma2_3", "Lemma 4, (14)-(15)",
         "under the preconditions of Lemma 2 (p+q=2) or Lemma 3 ((a-1)p+q=a), Lemma 4 gives "
         "Lemma 2 / Lemma 3",
         test_name("ClaimsSettling.Lemma4WithLemma23CatchesTightOffClosedForm"),
         [](const RunContext& c) { return check_with_lemma23(c); }});
}

}  // namespace ppfxt::numeric::settling
