// A claim that samples or certifies a rewritten (cancellation-free) form of a printed formula
// rests on the printed formula only if the two are equal. FormAgreement checks that equality at
// 50 digits, point by point: |stable - printed| <= kFormAgreementRel * scale, where `scale` is the
// magnitude of the terms the printed form is the difference of (so an ill-conditioned printed
// form is judged by the digits it still has, not excluded). A point outside that allowance is a
// witness that the claim's computation is not about the printed statement.
//
// Used by the Lemma 7 and Lemma 8 claims (sampled, numeric/claims/inequality_lemma7.cpp and
// inequality_lemma8.cpp, and certified, numeric/claims/certified.cpp). Agreements of threads and
// shards merge in any order (ties go to the lower sample index); state() and load_state() keep
// one as JSON exactly for the merge of shards (numeric/engine/campaign_state.hpp).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "lemmas/scalar.hpp"
#include "numeric/engine/state_json.hpp"

namespace ppfxt::numeric {

/// Allowance of |stable - printed| relative to the terms' magnitude: each 50-digit evaluation
/// carries a relative error of a few 1e-50 of that magnitude (a dozen operations), so 1e-40
/// leaves ten decades of head-room while any real difference of the forms exceeds it.
inline const mp50 kFormAgreementRel("1e-40");

class FormAgreement {
 public:
  /// Records one point: the stable and printed values at 50 digits and the magnitude of the
  /// printed form's terms (> 0). `point()` describes the sample (called for the worst only).
  template <class Point>
  void add(const mp50& stable, const mp50& printed, const mp50& scale, Point&& point,
           std::uint64_t index = 0) {
    ++points_;
    const mp50 allowance = kFormAgreementRel * (scale > 0 ? scale : mp50(1));
    double dev = static_cast<double>(abs(stable - printed) / allowance);
    if (std::isnan(dev)) dev = std::numeric_limits<double>::infinity();  // NaN never agrees
    if (!(dev <= 1)) ++disagreements_;
    if (points_ == 1 || dev > worst_dev_ || (dev == worst_dev_ && index < worst_index_)) {
      worst_dev_ = dev;
      worst_index_ = index;
      worst_ = nlohmann::json{{"point", point()},
                              {"stable_mp50", static_cast<double>(stable)},
                              {"printed_mp50", static_cast<double>(printed)},
                              {"deviation_over_allowance", dev}};
    }
  }
  void merge(const FormAgreement& o) {
    if (o.points_ == 0) return;
    if (points_ == 0 || o.worst_dev_ > worst_dev_ ||
        (o.worst_dev_ == worst_dev_ && o.worst_index_ < worst_index_)) {
      worst_dev_ = o.worst_dev_;
      worst_index_ = o.worst_index_;
      worst_ = o.worst_;
    }
    points_ += o.points_;
    disagreements_ += o.disagreements_;
  }
  nlohmann::json state() const {
    return {{"points", points_},
            {"disagreements", disagreements_},
            {"worst_index", worst_index_},
            {"worst_deviation", double_state(worst_dev_)},
            {"worst", worst_}};
  }
  void load_state(const nlohmann::json& j) {
    points_ = j.at("points").get<std::uint64_t>();
    disagreements_ = j.at("disagreements").get<std::uint64_t>();
    worst_index_ = j.at("worst_index").get<std::uint64_t>();
    worst_dev_ = double_from_state(j.at("worst_deviation"));
    worst_ = j.at("worst");
  }
  std::uint64_t points() const { return points_; }
  std::uint64_t disagreements() const { return disagreements_; }
  /// True when at least one point was checked and every point agreed.
  bool ok() const { return points_ > 0 && disagreements_ == 0; }
  /// The worst point (largest deviation over its allowance), with the counts.
  nlohmann::json json() const {
    nlohmann::json j = worst_;
    j["points"] = points_;
    j["disagreements"] = disagreements_;
    j["allowance_rel"] = static_cast<double>(kFormAgreementRel);
    return j;
  }

 private:
  std::uint64_t points_ = 0, disagreements_ = 0, worst_index_ = 0;
  double worst_dev_ = 0;
  nlohmann::json worst_ = nlohmann::json::object();
};

}  // namespace ppfxt::numeric
