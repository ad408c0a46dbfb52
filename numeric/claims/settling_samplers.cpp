// Parameter samplers of the settling-time claims (numeric/claims/settling_samplers.hpp).
#include "numeric/claims/settling_samplers.hpp"

#include <algorithm>
#include <cmath>

namespace ppfxt::numeric::settling {

namespace {

/// Ranges of the T_exact-based samples. The residual level R6 is drawn directly (log-uniform
/// over kResidualDecades either side of 1) and mu3 = (1-tau) mu1 R6^p set from it, so that the
/// residual bound is representable while p, q, tau, mu1, mu2 reach their edges.
constexpr double kGapPTruth = 1e-6;      ///< p within 1e-6 of 0 or 1
constexpr double kQm1MinTruth = 1e-6;    ///< q - 1 from 1e-6
constexpr double kQm1MaxTruth = 1e3;     ///< ... to 1e3 (beyond, T_exact goes to mp50)
constexpr double kMuDecadesTruth = 1e6;  ///< mu1, mu2 in [1e-6, 1e6]
constexpr double kGapTau = 1e-6;  ///< tau within 1e-6 of 0 or 1 (closer: the bounds meet T_exact
                                  ///< within its 1e-10 and every sample needs a 50-digit T_exact)

}  // namespace

nlohmann::json params_json(const Params& s) {
  return {{"p", s.p}, {"q", s.q}, {"mu1", s.mu1}, {"mu2", s.mu2}, {"mu3", s.mu3}, {"tau", s.tau}};
}

ParamsMp lift_plain(const Params& s) { return lemmas::convert<mp50>(s); }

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

Params sample_lemma2_params(SampleStream& rng) {
  Params s = sample_truth_params(rng);
  s.p = std::max(std::ldexp(std::round(std::ldexp(s.p, 52)), -52), 0x1.0p-52);
  if (!(s.p < 1)) s.p = 1 - 0x1.0p-52;
  s.q = 2 - s.p;
  s.mu3 =
      mu3_for_residual(s.p, s.mu1, s.tau, rng.log_uniform(1 / kResidualDecades, kResidualDecades));
  return s;
}

Params sample_lemma3_params(SampleStream& rng, int a) {
  Params s = sample_truth_params(rng);
  s.p = std::clamp(std::ldexp(std::round(std::ldexp(s.p, 40)), -40), 0x1.0p-40, 1 - 0x1.0p-40);
  s.q = a - (a - 1) * s.p;
  s.mu3 =
      mu3_for_residual(s.p, s.mu1, s.tau, rng.log_uniform(1 / kResidualDecades, kResidualDecades));
  return s;
}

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

namespace {
/// Remark 1 sampling ranges: q up to 1e6, mu over 1e-12..1e12, the edges of p and tau.
constexpr double kRemark1MuMin = 1e-12, kRemark1MuMax = 1e12;
constexpr double kRemark1Qm1Min = 1e-15, kRemark1Qm1Max = 1e6 - 1;
constexpr double kRemark1Gap = 1e-15;
/// Share of samples in the stratum where T2/T1 -> 1 (m -> 0, tau -> 1, rho near 1).
constexpr double kRemark1TightShare = 0.05;
}  // namespace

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

}  // namespace ppfxt::numeric::settling
