// What the sampled inequalities of Section II.C (Lemmas 5-8, (16)-(20)) share. A sampled
// inequality is a Campaign: one MarginTally per side of the inequality, filled by
// numeric/engine/campaign.hpp (a pure function of (seed, claim id, sample index), so campaigns of
// shards merge to the single-run campaign), plus the agreement of the cancellation-free forms
// with the printed ones. record() puts one side of one sample through the recheck ladder
// (numeric/engine/recheck.hpp: 50, then 200 digits for a margin that cancels); summarise() turns
// a campaign into the ClaimResult fields every inequality claim shares.
// The claims: numeric/claims/inequality_lemma5_6.hpp, inequality_lemma7.hpp,
// inequality_lemma8.hpp. Throws std::invalid_argument when campaigns of different shapes merge.
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <boost/math/tools/minima.hpp>

#include "lemmas/scalar.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/engine/recheck.hpp"
#include "numeric/engine/sampler.hpp"
#include "numeric/proof/form_agreement.hpp"

namespace ppfxt::numeric::inequalities {

/// One side of an inequality with its tally, plus the count of points whose double evaluation
/// said "violated" (before the recheck: false alarms = double_violations - tally.violations()).
struct Side {
  std::string name;  ///< "lower" (0 <= ...) or "upper" (... < bound)
  Strictness strictness = Strictness::non_strict;
  MarginTally tally;
  std::uint64_t double_violations = 0;
  /// Points drawn in an equality case of the inequality, recognised exactly from the inputs
  /// (h = 1, equal magnitudes, ...): both sides are equal by the lemma's equality condition, so
  /// no margin is computed (a margin of 0 agrees to any precision and decides nothing) and the
  /// point is not counted as a sample.
  std::uint64_t equalities = 0;
};

struct Campaign {
  std::vector<Side> sides;
  /// The cancellation-free forms a campaign samples, checked against the printed ones at 50
  /// digits on every kFormCheckStride-th sample (Lemmas 7 and 8; empty for the others).
  FormAgreement forms;
  /// Merges another campaign of the same claim (threads, shards); sides match by position.
  void merge(const Campaign& o);
  /// The campaign kept by a shard and rebuilt by the merge (numeric/engine/campaign_state.hpp):
  /// the sides' tallies and counts by position, and the form agreement. load_state fills a
  /// campaign of the same shape (make_campaign) and throws std::invalid_argument on another.
  nlohmann::json state() const;
  void load_state(const nlohmann::json& j);
};

/// Every this many samples of Lemma 7 and 8 the stable form is compared with the printed one at
/// 50 digits (the cost of two 50-digit evaluations against one double evaluation).
inline constexpr std::uint64_t kFormCheckStride = 8;

/// A 50-digit margin smaller than this (relative to the sample's scale) is not trusted: the
/// rechecked formulas lose at most ~25 of the 50 digits (Young's relative gap for |D| >= 1e-22,
/// the printed power sums when the entries span 60 decades), so below 1e-25 the point is
/// re-evaluated at 200 digits (recheck_ladder). An exact 0 is accepted at 50 digits: the forms
/// used are exactly 0 in the equality cases of the lemmas (equal magnitudes, h = 1, equal
/// entries, w = 0, v = 0).
inline constexpr double kMp50ResolutionRel = 1e-25;

/// Whether a margin is a difference of nearby terms (its 50-digit value can lose its sign to
/// rounding: go up the ladder) or a product of positive factors (cancellation-free: its relative
/// accuracy does not depend on its size, however small, so 50 digits decide).
enum class Rounding { cancels, cancellation_free };

/// The ladder of numeric/engine/recheck.hpp for a margin that cancels; 50 digits for one that
/// cannot.
template <class Margin>
Rechecked recheck_ladder(const Margin& margin, double scale, Rounding kind) {
  if (kind == Rounding::cancellation_free) return margin(mp50{});
  return numeric::recheck_ladder(margin, scale, kMp50ResolutionRel);
}

/// Records one side of one sample: the double margin, the ladder recheck and the point.

template <class Margin, class Point>
void record(Side& side, std::uint64_t index, double scale, const Margin& margin, const Point& point,
            Rounding kind) {
  const double m = margin(0.0);
  const bool violated_in_double = side.strictness == Strictness::strict ? !(m > 0) : !(m >= 0);
  if (violated_in_double) ++side.double_violations;
  side.tally.add(
      m, scale, [&] { return recheck_ladder(margin, scale, kind); }, point, index);
}

/// A campaign with one empty side per (name, strictness).
Campaign make_campaign(std::initializer_list<std::pair<const char*, Strictness>> sides);

/// The ClaimResult fields every sampled claim shares: counts, worst per side, witness, verdict
/// fails on a confirmed counterexample, else undecided where a side has near misses 200 digits
/// could not decide, else holds (the caller refines with its analysis).
ClaimResult summarise(const Campaign& c);

/// The evidence line of a failed Lemma 7 / 8 claim: which check produced the witness.
std::string failure_text(const ClaimResult& r, const std::string& statement);

/// Points at which the stable form was compared with the printed one (0 when not checked).
std::uint64_t form_points(const ClaimResult& r);

/// x in scientific notation with n significant digits.
std::string digits(const mp50& x, int n = 30);

/// A sign drawn with equal odds.
inline double random_sign(SampleStream& rng) { return rng.chance(0.5) ? 1.0 : -1.0; }

/// Maximiser of f over [lo, hi] (f: mp50 -> mp50, unimodal near its grid maximum): a grid scan
/// in double of kScanPoints points, then Brent's method at 50 digits on the two grid cells around
/// the best grid point. Returns (argmax, max).
inline constexpr int kScanPoints = 241;
template <class F>
std::pair<mp50, mp50> maximise(const F& f, double lo, double hi) {
  int best = 0;
  double best_val = -1;
  for (int k = 0; k < kScanPoints; ++k) {
    const double s = lo + (hi - lo) * k / (kScanPoints - 1);
    const double v = static_cast<double>(f(mp50(s)));
    if (v > best_val) best_val = v, best = k;
  }
  if (best == 0 || best == kScanPoints - 1) {
    throw std::domain_error("maximise: the maximum lies on the end of the scanned interval");
  }
  const double step = (hi - lo) / (kScanPoints - 1);
  const mp50 a(lo + step * (best - 1)), b(lo + step * (best + 1));
  const int bits = std::numeric_limits<mp50>::digits / 2;
  std::uintmax_t iters = 1000;
  const auto [x, negf] = boost::math::tools::brent_find_minima([&](const mp50& s) { return -f(s); },
                                                               a, b, bits, iters);
  return {x, -negf};
}

/// A cancellation-free form at 50 digits, as the stable-vs-printed check evaluates it.
using StableForm3 = std::function<mp50(const mp50&, const mp50&, const mp50&)>;
using StableForm2 = std::function<mp50(const mp50&, const mp50&)>;

/// Scales shared by the Lemma 7 and 8 samples.
inline constexpr double kScaleMin = 1e-30,
                        kScaleMax = 1e30;  ///< delta, delta_v: squares stay normal
inline constexpr double kFarRatio = 1e15;  ///< |w| / scale in [1e-15, 1e15]
/// The printed constant of Lemma 7 / the bound of (20) is "approached" if the supremum is within
/// this of it (the 50-digit sup is good to ~45 digits).
inline constexpr double kTightTol = 1e-30;

}  // namespace ppfxt::numeric::inequalities
