// Accumulators of sampled claims besides MarginTally (numeric/engine/recheck.hpp), merged across
// the blocks of a campaign (numeric/engine/campaign.hpp) in block order:
//   DeviationStats: the largest deviation of an identity and where (NaN counts as the largest);
//   RatioStats:     the range and geometric mean of a ratio of two bounds and where its ends are.
// Ties keep the point recorded first (the lower sample index within a campaign).
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include <nlohmann/json.hpp>

namespace ppfxt::numeric {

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

/// A ratio (e.g. printed bound / tight bound) over the samples: smallest, largest, the geometric
/// mean exp(sum ln ratio / n), and how often the first bound was strictly above the second.
struct RatioStats {
  double min_ratio = std::numeric_limits<double>::infinity(), max_ratio = 0, sum_log = 0;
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
  double geometric_mean() const { return n ? std::exp(sum_log / double(n)) : 1.0; }
  nlohmann::json json() const {
    return {{"samples", n},
            {"min_ratio", min_ratio},
            {"max_ratio", max_ratio},
            {"geometric_mean_ratio", geometric_mean()},
            {"strictly_above", strictly_above},
            {"at_min", at_min},
            {"at_max", at_max}};
  }
};

}  // namespace ppfxt::numeric
