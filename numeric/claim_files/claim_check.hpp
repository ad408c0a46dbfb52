// The checks of a claim file's claims (numeric/claim_files/claim_file.hpp), with the verdicts and
// evidence of the built-in claims (numeric/engine/claim.hpp):
//   inequality (each link a <= b or a < b of the chain):
//     1. `samples` seeded points of the domain (domain_sampler.hpp), evaluated in double; a point
//        whose relative margin is below kNearMissRel (or not finite) is rechecked in Arb balls at
//        kRecheckBits50 (50 digits), then kRecheckBits200 (200 digits) where 50 do not decide its
//        sign (numeric/engine/recheck.hpp MarginTally). `fails` only on a point of the domain
//        whose ball of b - a lies entirely on the wrong side (< 0, or <= 0 for a strict link:
//        an exact ball 0).
//     2. on a bounded domain of real or rational variables, an Arb branch and bound of
//        sup (a - b) < 0 per link (numeric/proof/branch_and_bound.hpp, budget --max-boxes,
//        --max-seconds): `certified` when every link is, `fails` on a point ball of the search
//        certainly on the wrong side, else `undecided` with what is left. An unbounded domain or
//        an integer variable is sampled only: `holds` at best, the evidence says why.
//   identity: GiNaC normal() of lhs - rhs (numeric/claims/identities.hpp from_residuals at points
//   of the
//     domain); `certified` when it is 0; `fails` only with a point of the domain where an Arb
//     ball of lhs - rhs excludes 0 (the sampled points are searched too); else `undecided`.
//   sup f = c (inf: f >= c, the same with -f): sampled points whose ball of f lies certainly above
//     c are witnesses (`fails`); on a bounded real domain the supremum is enclosed by branch and
//     bound to kSupRelTolerance (10+ digits) with the point where it is approached: `fails` when
//     a point's ball is certainly above c, `loose` with the tight value when the enclosure's
//     upper end lies certainly more than one unit of c's last printed digit below c (for an exact
//     ratio: below c at all), `certified` when sup <= c within that unit, else `undecided`.
//     On an unbounded or integer domain: `holds` with the sampled supremum (no tail proof:
//     neither `loose` nor `certified`).
// Throws std::logic_error on a claim the parser cannot produce.
#pragma once

#include <cstdint>
#include <vector>

#include "numeric/claim_files/claim_file.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::claim_files {

/// Samples of a claim when --samples is not given: a few milliseconds per claim in double.
inline constexpr std::uint64_t kDefaultClaimSamples = 20000;
/// Arb precision of the first recheck rung: 170 bits are 51 decimal digits.
inline constexpr long kRecheckBits50 = 170;
/// Arb precision of the second rung: 670 bits are 201 decimal digits.
inline constexpr long kRecheckBits200 = 670;
/// Width of a supremum's enclosure relative to max(1, |c|): 1e-11 gives 10+ significant digits.
inline constexpr double kSupRelTolerance = 1e-11;
/// Box budget of one branch and bound when --max-boxes is not given.
inline constexpr std::uint64_t kDefaultClaimBoxes = 200000;
/// Time budget of one branch and bound [s] when --max-seconds is not given.
inline constexpr double kDefaultClaimSeconds = 60;

/// The check of claim `c` of file `f`, with ctx's seed, samples, shard and budgets.
numeric::ClaimResult check_claim(const ClaimFile& f, const Claim& c,
                                 const numeric::RunContext& ctx);

/// A registry of every claim of `files` (ids as in the files; the test named is the one that
/// exercises the generic checkers). The files must outlive the registry. Throws
/// std::invalid_argument when two files share a claim id.
numeric::Registry claim_registry(const std::vector<ClaimFile>& files);

}  // namespace ppfxt::claim_files
