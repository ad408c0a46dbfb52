// What the settling-time claims of Section II.B share: the quantity under test as a parameter
// (a Bound, a Formula, an IaFormula defaulting to the lemmas/ template), so that the tests hand
// each checker a deliberately wrong formula and see it caught (failing verdict, witness showing
// the error); the check of a settling bound against the ground truth T_exact; the verdict of a
// tally.
//
// Sampling goes through numeric/engine/campaign.hpp: sample i of the claim ctx.claim is drawn from
// SampleStream(ctx.seed, ctx.claim, i), so a checker run outside Registry::run_one needs
// ctx.for_claim(id). Throws std::invalid_argument on bad parameters handed to a checker;
// quadrature failures (std::domain_error) propagate.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "lemmas/scalar.hpp"
#include "numeric/claims/settling_samplers.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/engine/recheck.hpp"
#include "numeric/engine/sampler.hpp"

namespace ppfxt::numeric::settling {

/// Near-miss threshold of claims compared with T_exact: T_exact in double is accurate to
/// kSettlingTruthRelTol = 1e-10 (measured: a few 1e-15 typical, see settling_truth_test), the
/// bounds to ~1e-13; 1e-8 leaves two decades of head-room above the truth's tolerance.
inline constexpr double kTruthNearMissRel = 1e-8;

/// A settling bound under test: its value in double and at 50 digits, and the magnitude of the
/// terms it is computed from (the scale of its rounding error, e.g. Tbar pi/2 for (10)).
struct Bound {
  std::function<double(const Params&)> value;
  std::function<mp50(const ParamsMp&)> value_mp;
  std::function<double(const Params&)> scale;
};

/// Draws the parameters of one sample.
using ParamSampler = std::function<Params(SampleStream&)>;
/// Converts a double sample to the 50-digit parameters (exact for rational exponents).
using ParamLift = std::function<ParamsMp(const Params&)>;

/// A formula under test evaluated in double and at 50 digits (a residual level, a closed form, a
/// tight bound). The registered claims pass the lemmas/ templates; tests inject wrong ones.
struct Formula {
  std::function<double(const Params&)> value;
  std::function<mp50(const ParamsMp&)> value_mp;
};
/// I_a(x) of (13) in double and at 50 digits (a >= 2 integer).
struct IaFormula {
  std::function<double(int, double)> value;
  std::function<mp50(int, const mp50&)> value_mp;
};

/// bound(s) >= T_exact(s) (from V0 = infinity) on n samples of ctx.claim: margin bound - T_exact,
/// scale max(bound scale, T_exact); near misses (kTruthNearMissRel) rechecked with the bound at
/// 50 digits and T_exact at 50 digits (or the double T_exact when its 1e-10 already decides).
MarginTally check_bound_vs_truth(const RunContext& ctx, std::uint64_t n, const ParamSampler& sample,
                                 const Bound& bound, const ParamLift& lift);

/// The test of check_bound_vs_truth, named by every *.valid_bound claim.
inline constexpr const char* kBoundVsTruthTest =
    "tests/numeric/claims/settling_checks_test.cpp:ClaimsSettling.BoundVsTruthCatchesHalfT1";

/// The claim result of a tally: holds if no violation, fails with the worst (50-digit
/// rechecked) point as witness otherwise.
ClaimResult result_from_tally(const MarginTally& t, std::string evidence);

}  // namespace ppfxt::numeric::settling
