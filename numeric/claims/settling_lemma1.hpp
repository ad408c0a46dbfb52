// The claims of Lemma 1 ((4), (5)), Remark 1 ((8)) and Remark 2 ((9)), Section II.B, and their
// checkers; register_lemma1_claims adds them to the registry (ids lemma1.valid_bound,
// lemma1.residual_set, remark1.t1_lt_t2, remark1.log_ratio_decomposition, remark2.reflection).
// Every checker samples ctx.claim's stream (numeric/claims/settling_checks.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "numeric/claims/settling_checks.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/engine/recheck.hpp"
#include "numeric/proof/form_agreement.hpp"
#include "numeric/proof/remark1_margin.hpp"

namespace ppfxt::numeric::settling {

/// Near-miss threshold of the Remark 1 margin 1 - T1/T2 in double: (5) and (8) in double are
/// good to a few 1e-14 relative over the sampled domain (measured against Arb in
/// ClaimsSettling.Remark1DoubleMarginErrorIsFarBelowTheNearMissThreshold), so a double margin
/// above 1e-9 has five decades of head-room and every smaller one is rechecked.
inline constexpr double kRemark1NearMissRel = 1e-9;
/// The Remark 1 recheck ladder, in Arb balls (rigorous, and Gamma in Arb is cheap): 192 bits
/// (57 digits) first, 704 bits (211 digits) where that ball still contains 0.
inline constexpr long kRemark1RecheckBits = 192;
inline constexpr long kRemark1RecheckBitsHigh = 704;

/// What the Remark 1 check gathers: the tally of the margin 1 - T1/(k T2) of the printed (5)
/// and (8) on every sample (near misses rechecked in Arb at 57, then 211 digits; the points even
/// 211 digits could not decide are the tally's unresolved ones).
struct Remark1Acc {
  MarginTally tally{Strictness::strict, kRemark1NearMissRel};
  std::uint64_t tight_samples = 0;  ///< samples drawn in the stratum where T2/T1 -> 1
  void merge(const Remark1Acc& o);
  /// The accumulator kept by a shard and rebuilt by the merge (numeric/engine/campaign_state.hpp).
  nlohmann::json state() const;
  void load_state(const nlohmann::json& j);
};
/// T1 < k T2 on n samples (strict), T1 of (5) and T2 of (8) as printed (lemmas/lemma1.hpp,
/// lemmas/remark1.hpp), k the exact decimal `t2_factor` ("1" is Remark 1; tests pass
/// "0.999999999" and "0.5" to see a false statement caught).
Remark1Acc check_t1_lt_t2(const RunContext& ctx, std::uint64_t n,
                          const std::string& t2_factor = "1");

/// What the decomposition check gathers (numeric/proof/remark1_margin.hpp): each of the three
/// parts of ln(T2/T1) against 0 (term1 >= 0, term2 > 0, tau part >= 0; near misses at 50 digits)
/// and the identity term1 + term2 + tau part = ln T2 - ln T1 at 50 digits on every
/// kRemark1IdentityStride-th sample.
struct Remark1DecompositionAcc {
  MarginTally term1{Strictness::non_strict}, term2{Strictness::strict},
      tau_part{Strictness::non_strict};
  FormAgreement identity;
  void merge(const Remark1DecompositionAcc& o);
  nlohmann::json state() const;
  void load_state(const nlohmann::json& j);
};
inline constexpr std::uint64_t kRemark1IdentityStride = 16;
/// The decomposition under test: the stable form of numeric/proof/remark1_margin.hpp by default.
struct Remark1Decomposition {
  std::function<Remark1LogRatio<double>(const Params&)> value;
  std::function<Remark1LogRatio<mp50>(const ParamsMp&)> value_mp;
};
Remark1Decomposition remark1_decomposition();
Remark1DecompositionAcc check_remark1_decomposition(const RunContext& ctx, std::uint64_t n,
                                                    const Remark1Decomposition& d);

/// The lemmas/ formulas the registered claims use: V_res of (4), T1 of (9) (the reflection form).
Formula residual_level_lemma1();
Formula reflection_form_remark2();

/// remark1.t1_lt_t2 (T1 < k T2 on the printed formulas) and remark1.log_ratio_decomposition.
ClaimResult check_remark1(const RunContext& ctx, const std::string& t2_factor = "1");
ClaimResult check_remark1_decomposition(const RunContext& ctx,
                                        const Remark1Decomposition& d = remark1_decomposition());
/// lemma1.residual_set: the drift dV/dt of the comparison ODE is < 0 at level(s) (1 + f) for
/// the offsets f >= 0 (strict, rechecked at 50 digits), and T_exact is finite. A level at or
/// below the comparison equilibrium fails with the most violated point as witness.
ClaimResult check_residual_set(const RunContext& ctx,
                               const Formula& level = residual_level_lemma1());
/// remark2.reflection: (9) == (5) to kReflectionMp50Tol at 50 digits; witness the worst point.
ClaimResult check_reflection(const RunContext& ctx,
                             const Formula& reflection = reflection_form_remark2());

/// Adds lemma1.valid_bound, lemma1.residual_set, remark1.t1_lt_t2,
/// remark1.log_ratio_decomposition and remark2.reflection, in that order.
void register_lemma1_claims(Registry& r);

}  // namespace ppfxt::numeric::settling
