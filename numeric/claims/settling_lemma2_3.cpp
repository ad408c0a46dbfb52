// The claims of Lemma 2 ((10)) and Lemma 3 ((11)-(13)): see numeric/claims/settling_lemma2_3.hpp.
#include "numeric/claims/settling_lemma2_3.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "numeric/engine/campaign.hpp"
#include "numeric/engine/statistics.hpp"

#include <boost/math/quadrature/tanh_sinh.hpp>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma2.hpp"
#include "lemmas/lemma3.hpp"

namespace ppfxt::numeric::settling {

/// Scale of (10): Tbar pi/2 (the arctan terms cancel against pi/2).
double lemma2_scale(const Params& s) { return lemmas::lemma2_tbar(s) * lemmas::pi<double>() / 2; }

/// Scale of (11)-(12): max(Tbar3, Tbar4) pi/(a sin(pi/a)) (I_a differences cancel against it).
double lemma3_scale(int a, const Params& s) {
  const double tbar3 = std::pow(s.tau * s.mu1 / s.mu2, 1.0 / a) / ((1 - s.p) * s.tau * s.mu1);
  const double tbar4 = std::pow(s.mu1 / (s.tau * s.mu2), 1.0 / a) / ((1 - s.p) * s.mu1);
  return std::max(tbar3, tbar4) * lemmas::lemma3_full_integral<double>(a);
}

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
const char* const kTestFile = "tests/numeric/claims/settling_lemma2_3_test.cpp";

std::string test_name(const char* name) { return std::string(kTestFile) + ":" + name; }

Bound lemma2_bound() {
  return {[](const Params& s) { return lemmas::settling_time_lemma2(s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma2(m); }, lemma2_scale};
}

ParamsMp lift_lemma2(const Params& s) {
  ParamsMp m = lemmas::convert<mp50>(s);
  m.q = 2 - m.p;  // exact already in double; kept explicit
  return m;
}

ClaimResult claim_lemma2_valid(const RunContext& ctx) {
  const auto t = check_bound_vs_truth(ctx, ctx.samples_or(10'000), sample_lemma2_params,
                                      lemma2_bound(), lift_lemma2);
  return result_from_tally(
      t, fmt::format("(10) >= T_exact on {} samples with p + q = 2 exactly; smallest relative "
                     "margin {:.3g}; {} rechecked at 50 digits",
                     t.samples(), t.worst_relative_margin(), t.rechecks()));
}

/// "Equal to rounding": deviation of (10) from (11)-(12) with a = 2, in ulps of the scale of
/// the terms (Tbar pi/2). Both cancel the same way (pi/2 - atan x); 64 ulps covers atan, pow
/// and the I_a sums.
constexpr double kLemma2Lemma3MaxUlps = 64;
/// 50-digit agreement asked of (10) and (11) with a = 2 (the same closed form written twice).
const mp50 kLemma2Lemma3Mp50Tol("1e-40");
constexpr std::uint64_t kRelationMp50Samples = 2'000;

struct RelationAcc {
  MarginTally below_t1{Strictness::strict};
  DeviationStats ulps_l3, rel_l3_mp50;
  void merge(const RelationAcc& o) {
    below_t1.merge(o.below_t1);
    ulps_l3.merge(o.ulps_l3);
    rel_l3_mp50.merge(o.rel_l3_mp50);
  }
  nlohmann::json state() const {
    return {{"below_t1", below_t1.state()},
            {"ulps_l3", ulps_l3.state()},
            {"rel_l3_mp50", rel_l3_mp50.state()}};
  }
  void load_state(const nlohmann::json& j) {
    below_t1.load_state(j.at("below_t1"));
    ulps_l3.load_state(j.at("ulps_l3"));
    rel_l3_mp50.load_state(j.at("rel_l3_mp50"));
  }
};

// Lemma 3 -------------------------------------------------------------------------------------

/// int_0^x ds/(1+s^a) at 50 digits by tanh-sinh: [0, min(x,1)] directly, [1, x] as
/// int_{1/x}^1 t^(a-2)/(1+t^a) dt (s = 1/t), both smooth.
mp50 ia_quadrature(int a, const mp50& x) {
  thread_local boost::math::quadrature::tanh_sinh<mp50> integrator;
  const mp50 tol = sqrt(std::numeric_limits<mp50>::epsilon());
  auto f = [a](const mp50& s) { return 1 / (1 + pow(s, a)); };
  auto g = [a](const mp50& t) { return pow(t, a - 2) / (1 + pow(t, a)); };
  if (!(x > 0)) return mp50(0);
  mp50 v = integrator.integrate(f, mp50(0), x < 1 ? x : mp50(1), tol);
  if (x > 1) v += integrator.integrate(g, 1 / x, mp50(1), tol);
  return v;
}

/// 50-digit agreement asked of I_a (13) and the quadrature (40 of 50 digits: the closed form's
/// cancelling log terms lose at most log10(x^2) ~ 12 digits at x = 1e6).
const mp50 kIaMp50Tol("1e-36");
/// Double agreement of I_a (13) with the 50-digit quadrature, in ulps of the full integral
/// (the log terms of size ln(x^2)/a cancel: a few hundred ulps at x = 1e6).
constexpr double kIaDoubleMaxUlps = 1024;
constexpr double kIaMaxX = 1e6;
constexpr std::uint64_t kIaPointsPerA = 64;

struct IaAcc {
  DeviationStats mp, dbl;
  void merge(const IaAcc& o) {
    mp.merge(o.mp);
    dbl.merge(o.dbl);
  }
  nlohmann::json state() const { return {{"mp", mp.state()}, {"dbl", dbl.state()}}; }
  void load_state(const nlohmann::json& j) {
    mp.load_state(j.at("mp"));
    dbl.load_state(j.at("dbl"));
  }
};

/// a up to which the full integral is checked.
constexpr int kFullIntegralMaxA = 64;
/// I_a is evaluated at X = 1e20 and the tail int_X^inf ds/(1+s^a) = X^(1-a)/(a-1) -
/// X^(1-2a)/(2a-1) + O(X^(1-3a)) added: the remainder is below 1e-59.
const mp50 kFullIntegralX("1e20");
const mp50 kFullIntegralMp50Tol("1e-40");

ClaimResult claim_lemma3_valid(const RunContext& ctx) {
  // a is drawn per sample; the bound functors read it from a thread-local set by the sampler.
  thread_local int current_a = 2;
  ParamSampler sampler = [](SampleStream& rng) {
    current_a = static_cast<int>(rng.integer(2, kLemma3MaxA));
    return sample_lemma3_params(rng, current_a);
  };
  Bound b{[](const Params& s) { return lemmas::settling_time_lemma3(current_a, s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma3(current_a, m); },
          [](const Params& s) { return lemma3_scale(current_a, s); }};
  ParamLift lift = [](const Params& s) {
    ParamsMp m = lemmas::convert<mp50>(s);
    m.q = mp50(current_a) - mp50(current_a - 1) * m.p;
    return m;
  };
  const auto t = check_bound_vs_truth(ctx, ctx.samples_or(10'000), sampler, b, lift);
  return result_from_tally(
      t, fmt::format("max{{T3,T4}} >= T_exact on {} samples with (a-1)p + q = a, a = 2..{}; "
                     "smallest relative margin {:.3g}; {} rechecked at 50 digits",
                     t.samples(), kLemma3MaxA, t.worst_relative_margin(), t.rechecks()));
}

}  // namespace

ClaimResult check_lemma2_relation(const RunContext& ctx, const Formula& lemma2) {
  const std::uint64_t n = ctx.samples_or(200'000);
  const auto acc = run_campaign(
      ctx, n, [] { return RelationAcc{}; },
      [&](std::uint64_t i, SampleStream& rng, RelationAcc& a) {
        const Params s = sample_lemma2_params(rng);
        const double l2 = lemma2.value(s);
        const double t1 = lemmas::settling_time_lemma1(s);
        const double l3 = lemmas::settling_time_lemma3(2, s);
        const double scale = lemma2_scale(s);
        auto point = [&] {
          auto j = params_json(s);
          j["index"] = i;
          j["lemma2"] = l2;
          j["T1"] = t1;
          j["lemma3_a2"] = l3;
          return j;
        };
        a.below_t1.add(
            t1 - l2, std::max(t1, scale),
            [&] {
              const ParamsMp m = lift_lemma2(s);
              return mp50(lemmas::settling_time_lemma1(m) - lemma2.value_mp(m));
            },
            point, i);
        a.ulps_l3.add(std::abs(l2 - l3) / (scale * kEps), point, i);
        if (i < kRelationMp50Samples) {
          const ParamsMp m = lift_lemma2(s);
          const mp50 m2 = lemma2.value_mp(m), m3 = lemmas::settling_time_lemma3(2, m);
          a.rel_l3_mp50.add(static_cast<double>(abs(m2 - m3) / mp50(scale)), point, i);
        }
      });
  ClaimResult r = result_from_tally(
      acc.below_t1,
      fmt::format("(10) < T1 on {} samples (smallest margin {:.3g} of T1, {} rechecked); (10) == "
                  "(11)-(12) with a=2 to {:.3g} ulps of Tbar pi/2 in double, {:.3g} at 50 digits",
                  acc.below_t1.samples(), acc.below_t1.worst_relative_margin(),
                  acc.below_t1.rechecks(), acc.ulps_l3.max_dev, acc.rel_l3_mp50.max_dev));
  r.worst = {{"lemma2_below_T1", acc.below_t1.worst()},
             {"lemma2_vs_lemma3_a2_ulps", acc.ulps_l3.max_dev},
             {"where_ulps", acc.ulps_l3.where},
             {"lemma2_vs_lemma3_a2_mp50", acc.rel_l3_mp50.max_dev}};
  const bool eq_ok = acc.ulps_l3.max_dev <= kLemma2Lemma3MaxUlps &&
                     acc.rel_l3_mp50.max_dev <= static_cast<double>(kLemma2Lemma3Mp50Tol);
  if (!eq_ok && r.verdict != Verdict::fails) {  // a violation of (10) < T1 stays the witness
    r.verdict = Verdict::fails;
    r.witness = acc.ulps_l3.where;
  }
  return r;
}

ClaimResult check_ia_closed_form(const RunContext& ctx, const IaFormula& ia) {
  const std::uint64_t per_a =
      ctx.samples ? std::max<std::uint64_t>(ctx.samples / 15, 2) : kIaPointsPerA;
  const std::uint64_t n = per_a * (kLemma3MaxA - 1);
  const auto acc = run_campaign(
      ctx, n, [] { return IaAcc{}; },
      [&](std::uint64_t i, SampleStream& rng, IaAcc& acc_) {
        const int a = 2 + static_cast<int>(i / per_a);
        const std::uint64_t k = i % per_a;
        // x = 0, x = 1e6 and log-uniform in between (and a few below 1e-6).
        double x = k == 0 ? 0.0 : k == 1 ? kIaMaxX : rng.log_uniform(1e-8, kIaMaxX);
        const mp50 xm(x);
        const mp50 ref = ia_quadrature(a, xm);
        const mp50 cf = ia.value_mp(a, xm) - ia.value_mp(a, mp50(0));
        const double cfd = ia.value(a, x) - ia.value(a, 0.0);
        const mp50 full = lemmas::lemma3_full_integral<mp50>(a);
        auto point = [&] {
          return nlohmann::json{{"a", a}, {"x", x}, {"quadrature", static_cast<double>(ref)}};
        };
        acc_.mp.add(static_cast<double>(abs(cf - ref) / full), point, i);
        acc_.dbl.add(static_cast<double>(abs(mp50(cfd) - ref) / full) / kEps, point, i);
      });
  ClaimResult r;
  r.samples = acc.mp.samples;
  r.rechecks = acc.mp.samples;
  const bool ok =
      acc.mp.max_dev <= static_cast<double>(kIaMp50Tol) && acc.dbl.max_dev <= kIaDoubleMaxUlps;
  r.verdict = ok ? Verdict::holds : Verdict::fails;
  r.worst = {{"max_deviation_mp50_rel_full", acc.mp.max_dev},
             {"where_mp50", acc.mp.where},
             {"max_deviation_double_ulps_full", acc.dbl.max_dev},
             {"where_double", acc.dbl.where}};
  if (!ok)
    r.witness = acc.mp.max_dev > static_cast<double>(kIaMp50Tol) ? acc.mp.where : acc.dbl.where;
  r.evidence = fmt::format(
      "I_a(x) - I_a(0) of (13) == int_0^x ds/(1+s^a) for a = 2..{} at {} points, x in [0, 1e6]: "
      "max deviation {:.3g} (50 digits), {:.3g} ulps (double), relative to pi/(a sin(pi/a))",
      kLemma3MaxA, acc.mp.samples, acc.mp.max_dev, acc.dbl.max_dev);
  return r;
}

ClaimResult check_full_integral(const RunContext&, const IaFormula& ia) {
  DeviationStats dev;
  for (int a = 2; a <= kFullIntegralMaxA; ++a) {
    const mp50 X = kFullIntegralX;
    const mp50 tail = pow(X, 1 - a) / (a - 1) - pow(X, 1 - 2 * a) / (2 * a - 1);
    const mp50 lhs = ia.value_mp(a, X) + tail - ia.value_mp(a, mp50(0));
    const mp50 rhs = lemmas::lemma3_full_integral<mp50>(a);
    dev.add(static_cast<double>(abs(lhs - rhs) / rhs), [&] {
      return nlohmann::json{
          {"a", a}, {"lhs", static_cast<double>(lhs)}, {"rhs", static_cast<double>(rhs)}};
    });
  }
  ClaimResult r;
  r.samples = dev.samples;
  r.rechecks = dev.samples;
  r.verdict =
      dev.max_dev <= static_cast<double>(kFullIntegralMp50Tol) ? Verdict::holds : Verdict::fails;
  r.worst = {{"max_relative_deviation_mp50", dev.max_dev}, {"where", dev.where}};
  if (r.verdict == Verdict::fails) r.witness = dev.where;
  r.evidence = fmt::format(
      "I_a(inf) - I_a(0) == pi/(a sin(pi/a)) for a = 2..{} at 50 digits: max relative deviation "
      "{:.3g}",
      kFullIntegralMaxA, dev.max_dev);
  return r;
}

Formula bound_lemma2() {
  return {[](const Params& s) { return lemmas::settling_time_lemma2(s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma2(m); }};
}
IaFormula ia_lemma3() {
  return {[](int a, double x) { return lemmas::lemma3_Ia(a, x); },
          [](int a, const mp50& x) { return lemmas::lemma3_Ia(a, x); }};
}

void register_lemma2_3_claims(Registry& r) {
  r.add({"lemma2.valid_bound", "Lemma 2, (10)",
         "if p + q = 2, T <= Tbar max{pi/2 - atan(...), pi/2 - atan(...)}", kBoundVsTruthTest,
         claim_lemma2_valid});
  r.add({"lemma2.relation", "Lemma 2, (10)",
         "(10) is a further (smaller) estimate than T1 of (5), and equals Lemma 3 with a = 2",
         test_name("ClaimsSettling.Lemma2RelationCatchesBoundAboveT1"),
         [](const RunContext& c) { return check_lemma2_relation(c); }});
  r.add({"lemma3.ia_closed_form", "Lemma 3, (13)",
         "I_a(x) of (13) is an antiderivative of 1/(1+x^a) (a >= 2 integer)",
         test_name("ClaimsSettling.IaCatchesWrongAtanCoefficient"),
         [](const RunContext& c) { return check_ia_closed_form(c); }});
  r.add({"lemma3.full_integral", "Lemma 3, (11)-(12)",
         "int_0^inf ds/(1+s^a) = pi/(a sin(pi/a)) = I_a(inf) - I_a(0)",
         test_name("ClaimsSettling.IaCatchesWrongAtanCoefficient"),
         [](const RunContext& c) { return check_full_integral(c); }});
  r.add({"lemma3.valid_bound", "Lemma 3, (11)-(12)",
         "if (a-1)p + q = a, a >= 2 integer, T <= max{T3, T4}", kBoundVsTruthTest,
         claim_lemma3_valid});
}

}  // namespace ppfxt::numeric::settling
