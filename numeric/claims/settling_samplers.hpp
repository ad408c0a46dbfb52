// The parameter draws of the settling-time claims of Section II.B: each reaches the edges of its
// domain on purpose (SampleStream::edge_biased, log-uniform scales over many decades), and each
// is a pure function of the sample stream it is handed.
//   sample_truth_params: 0 < p < 1 < q, mu1, mu2, tau, and mu3 set from a log-uniform residual
//     level (the samples compared with T_exact, numeric/proof/settling_truth.hpp);
//   sample_lemma2_params / sample_lemma3_params: the same with p + q = 2 / (a-1)p + q = a exact;
//   sample_lemma4: p = p2/p1, q = q2/q1 small naturals (Lemma 4), kept as exact ratios;
//   sample_remark1: Remark 1's wider ranges, with a stratum where T2/T1 -> 1
//     (numeric/proof/remark1_margin.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include "lemmas/rational.hpp"
#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"
#include "numeric/engine/sampler.hpp"

namespace ppfxt::numeric::settling {

using Params = lemmas::SettlingParams<double>;
using ParamsMp = lemmas::SettlingParams<mp50>;

/// Residual levels R6 are drawn log-uniform in [1/kResidualDecades, kResidualDecades].
inline constexpr double kResidualDecades = 1e6;
/// Largest a sampled for Lemma 3 (the issue asks for a = 2..16 at least).
inline constexpr int kLemma3MaxA = 16;
/// Lemma 4 exponents: small naturals, p = p2/p1 in (0,1) with p1 <= kLemma4MaxDen, q = q2/q1 > 1.
inline constexpr int kLemma4MaxDen = 9;
inline constexpr int kLemma4MaxQ = 8;  ///< q2 <= kLemma4MaxQ q1

/// The parameters of a sample as JSON (p, q, mu1, mu2, mu3, tau).
nlohmann::json params_json(const Params& s);
/// The 50-digit parameters of a double sample (exact).
ParamsMp lift_plain(const Params& s);
/// mu3 = (1 - tau) mu1 R6^p: the mu3 whose residual level (4) is R6.
double mu3_for_residual(double p, double mu1, double tau, double R6);

Params sample_truth_params(SampleStream& rng);
/// p a multiple of 2^-52, so that q = 2 - p is exact (Lemma 2's precondition holds exactly).
Params sample_lemma2_params(SampleStream& rng);
/// p a multiple of 2^-40 so that q = a - (a-1) p is exact for a <= kLemma3MaxA.
Params sample_lemma3_params(SampleStream& rng, int a);

struct RationalSample {
  Params s;
  lemmas::Ratio p, q;
};
RationalSample sample_lemma4(SampleStream& rng);
/// The 50-digit parameters with p and q the exact ratios.
ParamsMp lift_rational(const Params& s, lemmas::Ratio p, lemmas::Ratio q);

/// The Remark 1 sample: edges of 0 < p < 1 < q (q up to 1e6), tau, mu1/mu2 over 1e-12..1e12,
/// with a stratum placed where T2/T1 -> 1 (see numeric/proof/remark1_margin.hpp). `tight` is set
/// when the sample comes from that stratum.
Params sample_remark1(SampleStream& rng, bool* tight = nullptr);

}  // namespace ppfxt::numeric::settling
