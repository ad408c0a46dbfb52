// The generic settling-time checkers (numeric/claims/settling_checks.hpp).
#include "numeric/claims/settling_checks.hpp"

#include <algorithm>
#include <limits>

#include "numeric/engine/campaign.hpp"
#include "numeric/proof/settling_truth.hpp"

namespace ppfxt::numeric::settling {

ClaimResult result_from_tally(const MarginTally& t, std::string evidence) {
  ClaimResult r;
  r.samples = t.samples();
  r.rechecks = t.rechecks();
  r.worst = t.worst();
  // A near miss whose sign the recheck could not decide is no counterexample, and no proof.
  r.verdict = t.violations() > 0   ? Verdict::fails
              : t.unresolved() > 0 ? Verdict::undecided
                                   : Verdict::holds;
  if (t.violations() > 0) {
    r.witness = t.worst();  // the most violated point; rechecked at 50 digits (margin_mp50)
    r.witness["violations"] = t.violations();
  }
  r.evidence = std::move(evidence);
  return r;
}

MarginTally check_bound_vs_truth(const RunContext& ctx, std::uint64_t n, const ParamSampler& sample,
                                 const Bound& bound, const ParamLift& lift) {
  auto make = [] { return MarginTally(Strictness::non_strict, kTruthNearMissRel); };
  return run_campaign(ctx, n, make, [&](std::uint64_t i, SampleStream& rng, MarginTally& t) {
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
          return mp50(bm - settling_time_exact(m, mp50(std::numeric_limits<double>::infinity())));
        },
        [&] {
          auto j = params_json(s);
          j["index"] = i;
          j["bound"] = b;
          j["T_exact"] = truth;
          j["ratio"] = b / truth;
          return j;
        },
        i);
  });
}

}  // namespace ppfxt::numeric::settling
