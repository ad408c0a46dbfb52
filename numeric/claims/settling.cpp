// The settling-time claims of Section II.B: Lemma 1 (4)-(5), Remark 1 (8), Remark 2 (9),
// Lemma 2 (10), Lemma 3 (11)-(13), Lemma 4 (14)-(15). See numeric/claims/settling.hpp for the
// sampling scheme and numeric/proof/remark1_margin.hpp for the analysis of where T1 and T2 come close.
#include "numeric/claims/settling.hpp"

#include <fmt/format.h>

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma2.hpp"
#include "lemmas/lemma3.hpp"
#include "lemmas/lemma4.hpp"
#include "lemmas/rational.hpp"
#include "lemmas/remark1.hpp"
#include "numeric/proof/ball.hpp"
#include "numeric/claims/all_claims.hpp"
#include "numeric/proof/remark1_margin.hpp"
#include "numeric/proof/settling_truth.hpp"

namespace ppfxt::numeric {
namespace settling {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();
const char* const kTestFile = "tests/numeric/claims/settling_test.cpp";

std::string test_name(const char* name) { return std::string(kTestFile) + ":" + name; }

nlohmann::json params_json(const Params& s) {
  return {{"p", s.p}, {"q", s.q}, {"mu1", s.mu1}, {"mu2", s.mu2}, {"mu3", s.mu3}, {"tau", s.tau}};
}

ParamsMp lift_plain(const Params& s) { return lemmas::convert<mp50>(s); }

// ------------------------------------------------------------------------------------------
// Parameter samplers (edges reached on purpose: SampleStream::edge_biased, log-uniform scales).

/// Ranges of the T_exact-based samples. The residual level R6 is drawn directly (log-uniform
/// over kResidualDecades either side of 1) and mu3 = (1-tau) mu1 R6^p set from it, so that the
/// residual bound is representable while p, q, tau, mu1, mu2 reach their edges.
constexpr double kGapPTruth = 1e-6;      ///< p within 1e-6 of 0 or 1
constexpr double kQm1MinTruth = 1e-6;    ///< q - 1 from 1e-6
constexpr double kQm1MaxTruth = 1e3;     ///< ... to 1e3 (beyond, T_exact goes to mp50)
constexpr double kMuDecadesTruth = 1e6;  ///< mu1, mu2 in [1e-6, 1e6]
constexpr double kResidualDecades = 1e6;
constexpr double kGapTau = 1e-6;  ///< tau within 1e-6 of 0 or 1 (closer: the bounds meet T_exact
                                  ///< within its 1e-10 and every sample needs a 50-digit T_exact)

double mu3_for_residual(double p, double mu1, double tau, double R6) {
  return (1 - tau) * mu1 * std::pow(R6, p);
}

Params sample_truth_params(SampleStream& rng) {
  Params s;
  s.p = rng.edge_biased(0, 1, kGapPTruth);
  s.q = 1 + rng.log_uniform(kQm1MinTruth, kQm1MaxTruth);
  s.mu1 = rng.log_uniform(1 / kMuDecadesTruth, kMuDecadesTruth);
  s.mu2 = rng.log_uniform(1 / kMuDecadesTruth, kMuDecadesTruth);
  s.tau = rng.edge_biased(0, 1, kGapTau);
  s.mu3 =
      mu3_for_residual(s.p, s.mu1, s.tau, rng.log_uniform(1 / kResidualDecades, kResidualDecades));
  return s;
}

/// p a multiple of 2^-52, so that q = 2 - p is exact (Lemma 2's precondition holds exactly).
Params sample_lemma2_params(SampleStream& rng) {
  Params s = sample_truth_params(rng);
  s.p = std::max(std::ldexp(std::round(std::ldexp(s.p, 52)), -52), 0x1.0p-52);
  if (!(s.p < 1)) s.p = 1 - 0x1.0p-52;
  s.q = 2 - s.p;
  s.mu3 =
      mu3_for_residual(s.p, s.mu1, s.tau, rng.log_uniform(1 / kResidualDecades, kResidualDecades));
  return s;
}

/// Largest a sampled for Lemma 3 (the issue asks for a = 2..16 at least).
constexpr int kLemma3MaxA = 16;
/// p a multiple of 2^-40 so that q = a - (a-1) p is exact for a <= 16.
Params sample_lemma3_params(SampleStream& rng, int a) {
  Params s = sample_truth_params(rng);
  s.p = std::clamp(std::ldexp(std::round(std::ldexp(s.p, 40)), -40), 0x1.0p-40, 1 - 0x1.0p-40);
  s.q = a - (a - 1) * s.p;
  s.mu3 =
      mu3_for_residual(s.p, s.mu1, s.tau, rng.log_uniform(1 / kResidualDecades, kResidualDecades));
  return s;
}

/// Lemma 4 exponents: small naturals, p = p2/p1 in (0,1), q = q2/q1 > 1.
constexpr int kLemma4MaxDen = 9;
constexpr int kLemma4MaxQ = 8;  ///< q2 <= kLemma4MaxQ q1
struct RationalSample {
  Params s;
  lemmas::Ratio p, q;
};
RationalSample sample_lemma4(SampleStream& rng) {
  const auto p1 = rng.integer(2, kLemma4MaxDen);
  const auto p2 = rng.integer(1, p1 - 1);
  const auto q1 = rng.integer(1, kLemma4MaxDen);
  const auto q2 = rng.integer(q1 + 1, kLemma4MaxQ * q1);
  RationalSample r{sample_truth_params(rng), lemmas::Ratio::make(p2, p1),
                   lemmas::Ratio::make(q2, q1)};
  r.s.p = r.p.value<double>();
  r.s.q = r.q.value<double>();
  r.s.mu3 = mu3_for_residual(r.s.p, r.s.mu1, r.s.tau,
                             rng.log_uniform(1 / kResidualDecades, kResidualDecades));
  return r;
}
ParamsMp lift_rational(const Params& s, lemmas::Ratio p, lemmas::Ratio q) {
  ParamsMp m = lemmas::convert<mp50>(s);
  m.p = p.value<mp50>();
  m.q = q.value<mp50>();
  return m;
}

}  // namespace

// ------------------------------------------------------------------------------------------
// Generic checkers.

ClaimResult result_from_tally(const MarginTally& t, std::string evidence) {
  ClaimResult r;
  r.samples = t.samples();
  r.rechecks = t.rechecks();
  r.worst = t.worst();
  r.verdict = t.violations() > 0 ? Verdict::fails : Verdict::holds;
  if (t.violations() > 0) {
    r.witness = t.worst();  // the most violated point; rechecked at 50 digits (margin_mp50)
    r.witness["violations"] = t.violations();
  }
  r.evidence = std::move(evidence);
  return r;
}

MarginTally check_bound_vs_truth(const RunContext& ctx, std::string_view id, std::uint64_t n,
                                 const ParamSampler& sample, const Bound& bound,
                                 const ParamLift& lift) {
  auto make = [] { return MarginTally(Strictness::non_strict, kTruthNearMissRel); };
  return run_samples(ctx, id, n, make, [&](std::uint64_t i, SampleStream& rng, MarginTally& t) {
    const Params s = sample(rng);
    const double b = bound.value(s);
    const double truth = settling_time_exact(s);
    const double scale = std::max(bound.scale(s), truth);
    t.add(
        b - truth, scale,
        [&] {
          const ParamsMp m = lift(s);
          const mp50 bm = bound.value_mp(m);
          // The double T_exact decides when its 1e-10 error is far below the margin.
          if (abs(bm - mp50(truth)) > mp50(16 * kSettlingTruthRelTol * truth)) {
            return mp50(bm - mp50(truth));
          }
          return mp50(bm - settling_time_exact(m, mp50(kInf)));
        },
        [&] {
          auto j = params_json(s);
          j["index"] = i;
          j["bound"] = b;
          j["T_exact"] = truth;
          j["ratio"] = b / truth;
          return j;
        });
  });
}

/// Remark 1 sampling ranges: q up to 1e6, mu over 1e-12..1e12, the edges of p and tau.
constexpr double kRemark1MuMin = 1e-12, kRemark1MuMax = 1e12;
constexpr double kRemark1Qm1Min = 1e-15, kRemark1Qm1Max = 1e6 - 1;
constexpr double kRemark1Gap = 1e-15;
/// Share of samples in the stratum where T2/T1 -> 1 (m -> 0, tau -> 1, rho near 1).
constexpr double kRemark1TightShare = 0.05;

Params sample_remark1(SampleStream& rng, bool* tight) {
  Params s;
  s.mu3 = 0;  // Remark 1 does not involve mu3
  const bool in_tight = rng.chance(kRemark1TightShare);
  if (tight) *tight = in_tight;
  if (in_tight) {
    s.tau = 1 - rng.log_uniform(kRemark1Gap, 1e-2);
    if (rng.chance(0.5)) {  // l -> 0: p -> 1 faster than q -> 1
      s.p = 1 - rng.log_uniform(kRemark1Gap, 1e-3);
      s.q = 1 + rng.log_uniform(1e-3, kRemark1Qm1Max);
    } else {  // l -> 1: q -> 1 faster than p -> 1
      s.p = rng.uniform(0, 1 - 1e-3);
      if (!(s.p > 0)) s.p = 0.5;
      s.q = 1 + rng.log_uniform(kRemark1Gap, 1e-3);
    }
    s.mu1 = rng.log_uniform(kRemark1MuMin, kRemark1MuMax);
    s.mu2 = s.mu1 * rng.log_uniform(1e-3, 1e3);
    return s;
  }
  s.p = rng.edge_biased(0, 1, kRemark1Gap);
  s.q = 1 + rng.log_uniform(kRemark1Qm1Min, kRemark1Qm1Max);
  s.tau = rng.edge_biased(0, 1, kRemark1Gap);
  s.mu1 = rng.log_uniform(kRemark1MuMin, kRemark1MuMax);
  s.mu2 = rng.log_uniform(kRemark1MuMin, kRemark1MuMax);
  return s;
}

void Remark1Acc::merge(const Remark1Acc& o) {
  tally.merge(o.tally);
  tight_samples += o.tight_samples;
  unresolved += o.unresolved;
}

namespace {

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

}  // namespace

Remark1Acc check_t1_lt_t2(const RunContext& ctx, std::string_view id, std::uint64_t n,
                          const std::string& t2_factor) {
  const double k = std::stod(t2_factor);
  if (!(k > 0) || !std::isfinite(k)) {
    throw std::invalid_argument("check_t1_lt_t2: t2_factor must be a positive decimal");
  }
  return run_samples(
      ctx, id, n, [] { return Remark1Acc{}; },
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
          if (m.contains_zero()) {
            ++a.unresolved;
            return mp50(0);
          }
          return to_mp50(m);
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

Remark1Decomposition remark1_decomposition() {
  return {[](const Params& s) { return remark1_log_ratio(s); },
          [](const ParamsMp& m) { return remark1_log_ratio(m); }};
}

Remark1DecompositionAcc check_remark1_decomposition(const RunContext& ctx, std::string_view id,
                                                    std::uint64_t n,
                                                    const Remark1Decomposition& d) {
  return run_samples(
      ctx, id, n, [] { return Remark1DecompositionAcc{}; },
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

namespace {

// ------------------------------------------------------------------------------------------
// Bounds under test.

Bound lemma1_bound() {
  return {[](const Params& s) { return lemmas::settling_time_lemma1(s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma1(m); },
          [](const Params& s) { return lemmas::settling_time_lemma1(s); }};
}

/// Scale of (10): Tbar pi/2 (the arctan terms cancel against pi/2).
double lemma2_scale(const Params& s) { return lemmas::lemma2_tbar(s) * lemmas::pi<double>() / 2; }

Bound lemma2_bound() {
  return {[](const Params& s) { return lemmas::settling_time_lemma2(s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma2(m); }, lemma2_scale};
}

ParamsMp lift_lemma2(const Params& s) {
  ParamsMp m = lemmas::convert<mp50>(s);
  m.q = 2 - m.p;  // exact already in double; kept explicit
  return m;
}

/// Scale of (11)-(12): max(Tbar3, Tbar4) pi/(a sin(pi/a)) (I_a differences cancel against it).
double lemma3_scale(int a, const Params& s) {
  const double tbar3 = std::pow(s.tau * s.mu1 / s.mu2, 1.0 / a) / ((1 - s.p) * s.tau * s.mu1);
  const double tbar4 = std::pow(s.mu1 / (s.tau * s.mu2), 1.0 / a) / ((1 - s.p) * s.mu1);
  return std::max(tbar3, tbar4) * lemmas::lemma3_full_integral<double>(a);
}

/// Scale of (14) and of the tight bound: the larger full integral of (5).
double lemma4_scale(const Params& s) { return lemmas::settling_time_lemma1(s); }

// ------------------------------------------------------------------------------------------
// Deviation statistics for identities (Remark 2, Lemma 2 == Lemma 3 with a = 2, ...).

struct DeviationStats {
  double max_dev = 0;  ///< largest deviation (in the unit of the claim: ulps or relative)
  nlohmann::json where = nlohmann::json::object();
  std::uint64_t samples = 0;
  void add(double dev, const std::function<nlohmann::json()>& point) {
    ++samples;
    if (!(dev <= max_dev)) {  // NaN counts as the worst
      max_dev = dev;
      where = point();
    }
  }
  void merge(const DeviationStats& o) {
    samples += o.samples;
    if (o.max_dev > max_dev || std::isnan(o.max_dev)) {
      max_dev = o.max_dev;
      where = o.where;
    }
  }
};

/// ln of a ratio in a histogram of decades (for "how far apart" statistics).
struct RatioStats {
  double min_ratio = kInf, max_ratio = 0, sum_log = 0;
  std::uint64_t n = 0, strictly_above = 0;
  nlohmann::json at_max = nlohmann::json::object(), at_min = nlohmann::json::object();
  void add(double ratio, bool above, const std::function<nlohmann::json()>& point) {
    ++n;
    sum_log += std::log(ratio);
    if (above) ++strictly_above;
    if (ratio > max_ratio) {
      max_ratio = ratio;
      at_max = point();
    }
    if (ratio < min_ratio) {
      min_ratio = ratio;
      at_min = point();
    }
  }
  void merge(const RatioStats& o) {
    n += o.n;
    sum_log += o.sum_log;
    strictly_above += o.strictly_above;
    if (o.max_ratio > max_ratio) {
      max_ratio = o.max_ratio;
      at_max = o.at_max;
    }
    if (o.min_ratio < min_ratio) {
      min_ratio = o.min_ratio;
      at_min = o.at_min;
    }
  }
  nlohmann::json json() const {
    return {{"samples", n},
            {"min_ratio", min_ratio},
            {"max_ratio", max_ratio},
            {"geometric_mean_ratio", n ? std::exp(sum_log / double(n)) : 1.0},
            {"strictly_above", strictly_above},
            {"at_min", at_min},
            {"at_max", at_max}};
  }
};

// ------------------------------------------------------------------------------------------
// Claims.

ClaimResult claim_lemma1_valid(const RunContext& ctx) {
  const char* id = "lemma1.valid_bound";
  const auto t = check_bound_vs_truth(ctx, id, ctx.samples_or(20'000), sample_truth_params,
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
  nlohmann::json unreached = nullptr;
  void merge(const ResidualAcc& o) {
    drift.merge(o.drift);
    reached += o.reached;
    not_reached += o.not_reached;
    if (unreached.is_null()) unreached = o.unreached;
  }
};

ClaimResult claim_lemma1_residual(const RunContext& ctx, const Formula& level) {
  const char* id = "lemma1.residual_set";
  const std::uint64_t n = ctx.samples_or(20'000);
  const auto acc = run_samples(
      ctx, id, n, [] { return ResidualAcc{}; },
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
              });
        }
        const double T = settling_time_exact(s);
        if (std::isfinite(T) && T > 0) {
          ++a.reached;
        } else {
          ++a.not_reached;
          if (a.unreached.is_null()) a.unreached = params_json(s);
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

ClaimResult claim_remark1(const RunContext& ctx, const std::string& t2_factor) {
  const char* id = "remark1.t1_lt_t2";
  const Remark1Acc a = check_t1_lt_t2(ctx, id, ctx.samples_or(10'000'000), t2_factor);
  ClaimResult r = result_from_tally(a.tally, "");
  // An unresolved near miss is counted by the strict tally as a violation; it is not a
  // counterexample: with no other violation the claim is undecided, not failed.
  if (a.unresolved > 0 && a.tally.violations() <= a.unresolved) {
    r.verdict = Verdict::undecided;
    r.witness = nullptr;
  }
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
  r.worst["unresolved_at_200_digits"] = a.unresolved;
  r.worst["tight_stratum_samples"] = a.tight_samples;
  r.evidence = fmt::format(
      "T1 of (5) < {}T2 of (8), both as printed, on {} samples ({} placed where T2/T1 -> 1); {} "
      "near misses (1 - T1/T2 < 1e-9) rechecked with the printed formulas in Arb balls at 57 "
      "digits (211 where 57 cannot decide; {} undecided at 211){}; smallest 1 - T1/T2 = {:.3g} at "
      "p={}, q={}, tau={}",
      t2_factor == "1" ? "" : t2_factor + " ", a.tally.samples(), a.tight_samples,
      a.tally.rechecks(), a.unresolved,
      a.tally.violations() ? fmt::format("; {} counterexamples", a.tally.violations()) : "",
      smallest, w.value("point", nlohmann::json::object()).value("p", 0.0),
      w.value("point", nlohmann::json::object()).value("q", 0.0),
      w.value("point", nlohmann::json::object()).value("tau", 0.0));
  return r;
}

ClaimResult claim_remark1_decomposition(const RunContext& ctx, const Remark1Decomposition& d) {
  const char* id = "remark1.log_ratio_decomposition";
  const auto a = check_remark1_decomposition(ctx, id, ctx.samples_or(1'000'000), d);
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
  r.verdict = r.witness.is_null() ? Verdict::holds : Verdict::fails;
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
};

ClaimResult claim_remark2(const RunContext& ctx, const Formula& reflection) {
  const char* id = "remark2.reflection";
  const std::uint64_t n = ctx.samples_or(1'000'000);
  const std::uint64_t n_mp = std::min(n, kReflectionMp50Samples);
  const auto acc = run_samples(
      ctx, id, n, [] { return ReflectionAcc{}; },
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
        a.ulps_double.add(std::abs(t9 - t5) / (std::abs(t5) * kEps), point);
        if (i < n_mp) {
          const ParamsMp m = lemmas::convert<mp50>(s);
          const mp50 m5 = lemmas::settling_time_lemma1(m), m9 = reflection.value_mp(m);
          a.rel_mp50.add(static_cast<double>(abs(m9 - m5) / m5), point);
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

ClaimResult claim_lemma2_valid(const RunContext& ctx) {
  const char* id = "lemma2.valid_bound";
  const auto t = check_bound_vs_truth(ctx, id, ctx.samples_or(10'000), sample_lemma2_params,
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
};

ClaimResult claim_lemma2_relation(const RunContext& ctx, const Formula& lemma2) {
  const char* id = "lemma2.relation";
  const std::uint64_t n = ctx.samples_or(200'000);
  const auto acc = run_samples(
      ctx, id, n, [] { return RelationAcc{}; },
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
            point);
        a.ulps_l3.add(std::abs(l2 - l3) / (scale * kEps), point);
        if (i < kRelationMp50Samples) {
          const ParamsMp m = lift_lemma2(s);
          const mp50 m2 = lemma2.value_mp(m), m3 = lemmas::settling_time_lemma3(2, m);
          a.rel_l3_mp50.add(static_cast<double>(abs(m2 - m3) / mp50(scale)), point);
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
};

ClaimResult claim_lemma3_ia(const RunContext& ctx, const IaFormula& ia) {
  const char* id = "lemma3.ia_closed_form";
  const std::uint64_t per_a =
      ctx.samples ? std::max<std::uint64_t>(ctx.samples / 15, 2) : kIaPointsPerA;
  const std::uint64_t n = per_a * (kLemma3MaxA - 1);
  const auto acc = run_samples(
      ctx, id, n, [] { return IaAcc{}; },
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
        acc_.mp.add(static_cast<double>(abs(cf - ref) / full), point);
        acc_.dbl.add(static_cast<double>(abs(mp50(cfd) - ref) / full) / kEps, point);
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

/// a up to which the full integral is checked.
constexpr int kFullIntegralMaxA = 64;
/// I_a is evaluated at X = 1e20 and the tail int_X^inf ds/(1+s^a) = X^(1-a)/(a-1) -
/// X^(1-2a)/(2a-1) + O(X^(1-3a)) added: the remainder is below 1e-59.
const mp50 kFullIntegralX("1e20");
const mp50 kFullIntegralMp50Tol("1e-40");

ClaimResult claim_lemma3_full(const RunContext&, const IaFormula& ia) {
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

ClaimResult claim_lemma3_valid(const RunContext& ctx) {
  const char* id = "lemma3.valid_bound";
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
  const auto t = check_bound_vs_truth(ctx, id, ctx.samples_or(10'000), sampler, b, lift);
  return result_from_tally(
      t, fmt::format("max{{T3,T4}} >= T_exact on {} samples with (a-1)p + q = a, a = 2..{}; "
                     "smallest relative margin {:.3g}; {} rechecked at 50 digits",
                     t.samples(), kLemma3MaxA, t.worst_relative_margin(), t.rechecks()));
}

// Lemma 4 ---------------------------------------------------------------------------------------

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
  const auto t = check_bound_vs_truth(ctx, "lemma4.printed_valid", ctx.samples_or(10'000),
                                      lemma4_sampler(), lemma4_printed(), lemma4_lift());
  return result_from_tally(
      t, fmt::format("max{{T5,T6}} of (14) as printed >= T_exact on {} samples (p = p2/p1, q = "
                     "q2/q1, naturals <= {}); smallest relative margin {:.3g}; {} rechecked",
                     t.samples(), kLemma4MaxDen * kLemma4MaxQ, t.worst_relative_margin(),
                     t.rechecks()));
}

ClaimResult claim_lemma4_tight_valid(const RunContext& ctx) {
  const auto t = check_bound_vs_truth(ctx, "lemma4.tight_valid", ctx.samples_or(10'000),
                                      lemma4_sampler(), lemma4_tight(), lemma4_lift());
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
};

PrintedTightAcc sample_printed_vs_tight(const RunContext& ctx, std::uint64_t n,
                                        const Formula& tight) {
  return run_samples(
      ctx, "lemma4.printed_vs_tight", n, [] { return PrintedTightAcc{}; },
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
            point);
        a.ratio.add(pr / ti, pr - ti > kLemma4NearMissRel * lemma4_scale(r.s), point);
      });
}

ClaimResult claim_lemma4_printed_vs_tight(const RunContext& ctx, const Formula& tight) {
  const auto acc = sample_printed_vs_tight(ctx, ctx.samples_or(20'000), tight);
  ClaimResult r = result_from_tally(
      acc.above,
      fmt::format("printed (14) >= tight on {} samples; printed/tight from {:.6g} to {:.6g} "
                  "(geometric mean {:.6g}); strictly above on {}",
                  acc.above.samples(), acc.ratio.min_ratio, acc.ratio.max_ratio,
                  acc.ratio.n ? std::exp(acc.ratio.sum_log / double(acc.ratio.n)) : 1.0,
                  acc.ratio.strictly_above));
  if (r.verdict != Verdict::fails && acc.ratio.strictly_above > 0) r.verdict = Verdict::loose;
  r.tight = acc.ratio.json();
  r.tight["tight_bound"] =
      "max{ int_{R6}^inf dV/(tau mu1 V^p + mu2 V^q), int_{R7}^inf dV/(mu1 V^p + tau mu2 V^q) }";
  return r;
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
};

ClaimResult claim_lemma4_with_lemma23(const RunContext& ctx, const Formula& tight) {
  const char* id = "lemma4.with_lemma2_3";
  const std::uint64_t n = ctx.samples_or(10'000);
  const auto acc = run_samples(
      ctx, id, n, [] { return WithLemma23Acc{}; },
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
        a.tight_dev.add(std::abs(ti - closed) / scale, point);
        a.printed_ratio.add(pr / closed, pr - closed > kTightVsClosedFormRel * scale, point);
        if (i < kWithLemma23Mp50Samples) {
          const ParamsMp m = lift_rational(s, p, q);
          const mp50 cm =
              a_ == 2 ? lemmas::settling_time_lemma2(m) : lemmas::settling_time_lemma3(a_, m);
          const mp50 tm = tight.value_mp(m);
          a.tight_dev_mp.add(static_cast<double>(abs(tm - cm) / mp50(scale)), point);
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
      acc.printed_ratio.max_ratio,
      acc.printed_ratio.n ? std::exp(acc.printed_ratio.sum_log / double(acc.printed_ratio.n)) : 1.0,
      acc.printed_ratio.strictly_above);
  return r;
}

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

Formula residual_level_lemma1() {
  return {[](const Params& s) { return lemmas::residual_bound_lemma1(s); },
          [](const ParamsMp& m) { return lemmas::residual_bound_lemma1(m); }};
}
Formula reflection_form_remark2() {
  return {[](const Params& s) { return lemmas::settling_time_lemma1_reflection(s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma1_reflection(m); }};
}
Formula bound_lemma2() {
  return {[](const Params& s) { return lemmas::settling_time_lemma2(s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma2(m); }};
}
IaFormula ia_lemma3() {
  return {[](int a, double x) { return lemmas::lemma3_Ia(a, x); },
          [](int a, const mp50& x) { return lemmas::lemma3_Ia(a, x); }};
}
Formula tight_bound_lemma4() {
  return {[](const Params& s) { return lemmas::settling_time_lemma4_tight(s); },
          [](const ParamsMp& m) { return lemmas::settling_time_lemma4_tight(m); }};
}

ClaimResult check_remark1(const RunContext& ctx, const std::string& t2_factor) {
  return claim_remark1(ctx, t2_factor);
}
ClaimResult check_remark1_decomposition(const RunContext& ctx, const Remark1Decomposition& d) {
  return claim_remark1_decomposition(ctx, d);
}
ClaimResult check_residual_set(const RunContext& ctx, const Formula& level) {
  return claim_lemma1_residual(ctx, level);
}
ClaimResult check_reflection(const RunContext& ctx, const Formula& reflection) {
  return claim_remark2(ctx, reflection);
}
ClaimResult check_lemma2_relation(const RunContext& ctx, const Formula& lemma2) {
  return claim_lemma2_relation(ctx, lemma2);
}
ClaimResult check_ia_closed_form(const RunContext& ctx, const IaFormula& ia) {
  return claim_lemma3_ia(ctx, ia);
}
ClaimResult check_full_integral(const RunContext& ctx, const IaFormula& ia) {
  return claim_lemma3_full(ctx, ia);
}
ClaimResult check_printed_vs_tight(const RunContext& ctx, const Formula& tight) {
  return claim_lemma4_printed_vs_tight(ctx, tight);
}
ClaimResult check_with_lemma23(const RunContext& ctx, const Formula& tight) {
  return claim_lemma4_with_lemma23(ctx, tight);
}

}  // namespace settling

void register_settling_claims(Registry& r) {
  using namespace settling;
  r.add({"lemma1.valid_bound", "Lemma 1, (5)",
         "T <= T1 = max{Gamma(l)Gamma(1-l)/(mu1(q-p)) (mu1/(tau mu2))^l, "
         "Gamma(l)Gamma(1-l)/(tau mu1(q-p)) (tau mu1/mu2)^l}",
         test_name("ClaimsSettling.BoundVsTruthCatchesHalfT1"), claim_lemma1_valid});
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
  r.add({"lemma2.valid_bound", "Lemma 2, (10)",
         "if p + q = 2, T <= Tbar max{pi/2 - atan(...), pi/2 - atan(...)}",
         test_name("ClaimsSettling.BoundVsTruthCatchesHalfT1"), claim_lemma2_valid});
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
         "if (a-1)p + q = a, a >= 2 integer, T <= max{T3, T4}",
         test_name("ClaimsSettling.BoundVsTruthCatchesHalfT1"), claim_lemma3_valid});
  r.add({"lemma4.printed_valid", "Lemma 4, (14)-(15)",
         "if p = p2/p1, q = q2/q1 (naturals), T <= max{T5, T6} (I_ef as printed)",
         test_name("ClaimsSettling.BoundVsTruthCatchesHalfT1"), claim_lemma4_printed_valid});
  r.add(
      {"lemma4.tight_valid", "Lemma 4, (14)-(15)",
       "T <= max{T5, T6} with I_ef carrying the split coefficients (tau mu1, mu2) / (mu1, tau mu2)",
       test_name("ClaimsSettling.BoundVsTruthCatchesHalfT1"), claim_lemma4_tight_valid});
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

}  // namespace ppfxt::numeric
