// Margins, near misses and the 50-digit recheck shared by every sampled claim.
//
// A sampled claim evaluates, per point, a margin in double: >= 0 (or > 0 for a strict claim)
// when the claim holds there, together with a scale (the size of the terms the margin is the
// difference of). A point whose relative margin margin/scale is below `near_miss_rel` is a near
// miss: its margin is re-evaluated in mp50 by the same template formula before anything is
// concluded. A counterexample is only ever a point whose mp50 margin violates the claim.
//
// recheck_ladder goes up to 200 digits where 50 cannot decide the sign of a margin; a margin
// that even the top rung cannot decide is unresolved: never a counterexample, and a claim with
// unresolved points and no counterexample is undecided (verdict_of_tally).
//
// MarginTally keeps the worst (smallest relative margin) point, the first confirmed
// counterexample, and the counts; tallies of threads or shards merge.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <nlohmann/json.hpp>

#include "lemmas/scalar.hpp"
#include "numeric/engine/state_json.hpp"

namespace ppfxt::numeric {

/// Relative margin below which a double evaluation is not trusted and the point is rechecked at
/// 50 digits: 2^-20 (about 1e-6) leaves ten decimal digits of head-room above the rounding error
/// of the sampled formulas (a few hundred ulps at most, measured by the formula tests).
inline constexpr double kNearMissRel = 0x1.0p-20;

enum class Strictness { non_strict, strict };  ///< claim is margin >= 0, or margin > 0

/// The second rung of the recheck ladder: 200 decimal digits.
using mp200 = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<200>>;

/// A 200-digit margin smaller than this (relative to the sample's scale) is unresolved: the
/// rechecked formulas lose at most ~50 of the 200 digits, so its sign is not known. It is
/// counted, never taken as a counterexample, and makes a claim without one undecided.
inline constexpr double kMp200ResolutionRel = 1e-150;

/// What a recheck found: the high-precision margin, or that its sign could not be decided (then
/// `margin` is 0 and stands for nothing). A plain mp50 converts to a resolved result.
struct Rechecked {
  mp50 margin;
  bool resolved = true;
  Rechecked(mp50 m) : margin(std::move(m)) {}  // NOLINT: implicit, a decided margin
  static Rechecked unresolved() {
    Rechecked r{mp50(0)};
    r.resolved = false;
    return r;
  }
};

/// The recheck ladder: margin(mp50{}) and, where its magnitude is below `mp50_resolution_rel`
/// times `scale` (50 digits cannot decide its sign), margin(mp200{}); unresolved when 200 digits
/// cannot decide either. A 0 at 50 digits is such a margin too: the terms agreeing to 50 digits
/// is no proof that they are equal, so it goes on to 200 digits, and a 0 there (below the 200-
/// digit resolution like any other) is unresolved, never a decided equality.
template <class Margin>
Rechecked recheck_ladder(const Margin& margin, double scale, double mp50_resolution_rel) {
  const mp50 m = margin(mp50{});
  const double sc = scale > 0 ? scale : 1.0;
  if (m != 0 && abs(m) >= mp50(mp50_resolution_rel) * mp50(sc)) return m;
  const mp200 mh = margin(mp200{});
  if (abs(mh) >= mp200(kMp200ResolutionRel) * mp200(sc)) return static_cast<mp50>(mh);
  return Rechecked::unresolved();
}

/// Converts an mp50 value to double for reporting.
inline double to_double(const mp50& x) { return static_cast<double>(x); }

class MarginTally {
 public:
  explicit MarginTally(Strictness strict = Strictness::non_strict,
                       double near_miss_rel = kNearMissRel)
      : strict_(strict), near_miss_rel_(near_miss_rel) {}

  /// Records one point. `margin` and `scale` (> 0) are the double evaluation; `recheck()` returns
  /// the mp50 margin (or a Rechecked, which may be unresolved: counted, with relative margin 0 for
  /// the worst point, never a violation) and is called only for near misses; `point()` returns a
  /// JSON description of the sample and is called only when the point becomes the worst or a
  /// counterexample. `index` (the sample index) breaks ties: among equal worst margins, and among
  /// witnesses, the lowest index is kept, so tallies of shards or threads merge to the single-run
  /// result in any order (callers that pass no index get the first-come behaviour).
  template <class Recheck, class Point>
  void add(double margin, double scale, Recheck&& recheck, Point&& point, std::uint64_t index = 0) {
    ++samples_;
    double rel = scale > 0 ? margin / scale : margin;
    bool violated = false;
    bool undecided = false;
    std::optional<double> mp_margin;
    if (!(rel >= near_miss_rel_)) {  // also catches NaN
      ++rechecks_;
      const Rechecked re = recheck();
      const mp50& m = re.margin;
      if (!re.resolved) {
        ++unresolved_;
        undecided = true;
        rel = 0;
      } else {
        mp_margin = to_double(m);
        rel = scale > 0 ? static_cast<double>(m / mp50(scale)) : static_cast<double>(m);
        violated = strict_ == Strictness::strict ? !(m > 0) : !(m >= 0);
      }
    }
    if (!worst_ || rel < worst_rel_ || (rel == worst_rel_ && index < worst_index_)) {
      worst_rel_ = rel;
      worst_index_ = index;
      worst_ = nlohmann::json{
          {"relative_margin", rel}, {"margin", margin}, {"scale", scale}, {"point", point()}};
      if (mp_margin) (*worst_)["margin_mp50"] = *mp_margin;
      if (undecided) (*worst_)["sign_unresolved_at_200_digits"] = true;
    }
    if (violated) {
      ++violations_;
      if (!witness_ || index < witness_index_) {
        witness_index_ = index;
        witness_ = nlohmann::json{{"margin_mp50", *mp_margin},
                                  {"margin_double", margin},
                                  {"scale", scale},
                                  {"point", point()}};
      }
    }
  }

  /// Merges another tally (threads, shards). On equal indices the earlier witness / worst point
  /// is kept, otherwise the one with the lower sample index.
  void merge(const MarginTally& o) {
    samples_ += o.samples_;
    rechecks_ += o.rechecks_;
    unresolved_ += o.unresolved_;
    violations_ += o.violations_;
    if (o.worst_ && (!worst_ || o.worst_rel_ < worst_rel_ ||
                     (o.worst_rel_ == worst_rel_ && o.worst_index_ < worst_index_))) {
      worst_ = o.worst_;
      worst_rel_ = o.worst_rel_;
      worst_index_ = o.worst_index_;
    }
    if (o.witness_ && (!witness_ || o.witness_index_ < witness_index_)) {
      witness_ = o.witness_;
      witness_index_ = o.witness_index_;
    }
  }

  /// The tally as JSON and back (numeric/engine/campaign_state.hpp): a shard keeps it, a merge
  /// rebuilds it; load_state(state()) gives the same tally (numeric/engine/state_json.hpp).
  nlohmann::json state() const {
    const auto opt = [](const std::optional<nlohmann::json>& j) {
      return j ? *j : nlohmann::json(nullptr);
    };
    return {{"samples", samples_},
            {"rechecks", rechecks_},
            {"violations", violations_},
            {"unresolved", unresolved_},
            {"worst_relative_margin", double_state(worst_ ? worst_rel_ : 0.0)},
            {"worst_index", worst_index_},
            {"witness_index", witness_index_},
            {"worst", opt(worst_)},
            {"witness", opt(witness_)}};
  }
  void load_state(const nlohmann::json& j) {
    samples_ = j.at("samples").get<std::uint64_t>();
    rechecks_ = j.at("rechecks").get<std::uint64_t>();
    violations_ = j.at("violations").get<std::uint64_t>();
    unresolved_ = j.at("unresolved").get<std::uint64_t>();
    worst_index_ = j.at("worst_index").get<std::uint64_t>();
    witness_index_ = j.at("witness_index").get<std::uint64_t>();
    worst_.reset();
    witness_.reset();
    worst_rel_ = std::numeric_limits<double>::infinity();
    if (!j.at("worst").is_null()) {
      worst_ = j.at("worst");
      worst_rel_ = double_from_state(j.at("worst_relative_margin"));
    }
    if (!j.at("witness").is_null()) witness_ = j.at("witness");
  }

  std::uint64_t samples() const { return samples_; }
  std::uint64_t rechecks() const { return rechecks_; }
  std::uint64_t violations() const { return violations_; }
  /// Near misses whose sign no rung of the recheck could decide.
  std::uint64_t unresolved() const { return unresolved_; }
  double worst_relative_margin() const { return worst_rel_; }
  nlohmann::json worst() const { return worst_ ? *worst_ : nlohmann::json::object(); }
  nlohmann::json witness() const { return witness_ ? *witness_ : nlohmann::json(nullptr); }

 private:
  Strictness strict_;
  double near_miss_rel_;
  std::uint64_t samples_ = 0, rechecks_ = 0, violations_ = 0, unresolved_ = 0;
  double worst_rel_ = std::numeric_limits<double>::infinity();
  std::uint64_t worst_index_ = 0, witness_index_ = 0;
  std::optional<nlohmann::json> worst_;
  std::optional<nlohmann::json> witness_;
};

}  // namespace ppfxt::numeric
