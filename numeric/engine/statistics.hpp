// Accumulators of sampled claims besides MarginTally (numeric/engine/recheck.hpp), merged across
// the blocks of a campaign (numeric/engine/campaign.hpp) and across the shards of a run
// (numeric/engine/campaign_state.hpp):
//   DeviationStats: the largest deviation of an identity and where (NaN counts as the largest);
//   RatioStats:     the range and geometric mean of a ratio of two bounds and where its ends are.
// Both are order-free: ties go to the lower sample index (the `index` of add(); callers that
// pass none get the first-come behaviour), and the sum of RatioStats is exact (ExactSum), so
// the blocks or shards merged in any order give the single run's accumulator. state() and
// load_state() keep them as JSON exactly (load_state(state()) is the same accumulator);
// load_state throws nlohmann::json::exception or std::invalid_argument on a state that state()
// cannot have written.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include <nlohmann/json.hpp>

#include "numeric/engine/exact_sum.hpp"
#include "numeric/engine/state_json.hpp"

namespace ppfxt::numeric {

/// Whether (d, i) ranks above (best, best_index) as the largest deviation: NaN above every
/// number, then the larger value, then the lower sample index.
inline bool deviation_above(double d, std::uint64_t i, double best, std::uint64_t best_index) {
  if (std::isnan(d) != std::isnan(best)) return std::isnan(d);
  if (!std::isnan(d) && d != best) return d > best;
  return i < best_index;
}

struct DeviationStats {
  double max_dev = 0;  ///< largest deviation (in the unit of the claim: ulps or relative)
  nlohmann::json where = nlohmann::json::object();  ///< its point ({} while every deviation is 0)
  std::uint64_t samples = 0;
  std::uint64_t where_index = 0;  ///< sample index of `where`
  bool recorded = false;          ///< a deviation > 0 (or NaN) was seen
  void add(double dev, const std::function<nlohmann::json()>& point, std::uint64_t index = 0) {
    ++samples;
    if (!(dev > 0) && !std::isnan(dev)) return;
    if (!recorded || deviation_above(dev, index, max_dev, where_index)) {
      max_dev = dev;
      where_index = index;
      where = point();
      recorded = true;
    }
  }
  void merge(const DeviationStats& o) {
    samples += o.samples;
    if (o.recorded &&
        (!recorded || deviation_above(o.max_dev, o.where_index, max_dev, where_index))) {
      max_dev = o.max_dev;
      where_index = o.where_index;
      where = o.where;
      recorded = true;
    }
  }
  nlohmann::json state() const {
    return {{"samples", samples},
            {"max_dev", double_state(max_dev)},
            {"where_index", where_index},
            {"recorded", recorded},
            {"where", where}};
  }
  void load_state(const nlohmann::json& j) {
    samples = j.at("samples").get<std::uint64_t>();
    max_dev = double_from_state(j.at("max_dev"));
    where_index = j.at("where_index").get<std::uint64_t>();
    recorded = j.at("recorded").get<bool>();
    where = j.at("where");
  }
};

/// A ratio (e.g. printed bound / tight bound) over the samples: smallest, largest, the geometric
/// mean exp(sum ln ratio / n) (the sum exact, numeric/engine/exact_sum.hpp), and how often the
/// first bound was strictly above the second. A NaN ratio is counted and never an end.
struct RatioStats {
  double min_ratio = std::numeric_limits<double>::infinity(), max_ratio = 0;
  ExactSum sum_log;
  std::uint64_t n = 0, strictly_above = 0;
  std::uint64_t min_index = 0, max_index = 0;  ///< sample indices of at_min, at_max
  bool has_min = false, has_max = false;
  nlohmann::json at_max = nlohmann::json::object(), at_min = nlohmann::json::object();
  void add(double ratio, bool above, const std::function<nlohmann::json()>& point,
           std::uint64_t index = 0) {
    ++n;
    sum_log.add(std::log(ratio));
    if (above) ++strictly_above;
    if (ratio > max_ratio || (has_max && ratio == max_ratio && index < max_index)) {
      max_ratio = ratio;
      max_index = index;
      has_max = true;
      at_max = point();
    }
    if (ratio < min_ratio || (has_min && ratio == min_ratio && index < min_index)) {
      min_ratio = ratio;
      min_index = index;
      has_min = true;
      at_min = point();
    }
  }
  void merge(const RatioStats& o) {
    n += o.n;
    sum_log.merge(o.sum_log);
    strictly_above += o.strictly_above;
    if (o.has_max && (o.max_ratio > max_ratio ||
                      (has_max && o.max_ratio == max_ratio && o.max_index < max_index))) {
      max_ratio = o.max_ratio;
      max_index = o.max_index;
      has_max = true;
      at_max = o.at_max;
    }
    if (o.has_min && (o.min_ratio < min_ratio ||
                      (has_min && o.min_ratio == min_ratio && o.min_index < min_index))) {
      min_ratio = o.min_ratio;
      min_index = o.min_index;
      has_min = true;
      at_min = o.at_min;
    }
  }
  double geometric_mean() const { return n ? std::exp(sum_log.value() / double(n)) : 1.0; }
  nlohmann::json json() const {
    return {{"samples", n},
            {"min_ratio", min_ratio},
            {"max_ratio", max_ratio},
            {"geometric_mean_ratio", geometric_mean()},
            {"strictly_above", strictly_above},
            {"at_min", at_min},
            {"at_max", at_max}};
  }
  nlohmann::json state() const {
    return {{"n", n},
            {"strictly_above", strictly_above},
            {"sum_log", sum_log.state()},
            {"min",
             {{"has", has_min},
              {"ratio", double_state(min_ratio)},
              {"index", min_index},
              {"at", at_min}}},
            {"max",
             {{"has", has_max},
              {"ratio", double_state(max_ratio)},
              {"index", max_index},
              {"at", at_max}}}};
  }
  void load_state(const nlohmann::json& j) {
    n = j.at("n").get<std::uint64_t>();
    strictly_above = j.at("strictly_above").get<std::uint64_t>();
    sum_log.load_state(j.at("sum_log"));
    const auto& lo = j.at("min");
    has_min = lo.at("has").get<bool>();
    min_ratio = double_from_state(lo.at("ratio"));
    min_index = lo.at("index").get<std::uint64_t>();
    at_min = lo.at("at");
    const auto& hi = j.at("max");
    has_max = hi.at("has").get<bool>();
    max_ratio = double_from_state(hi.at("ratio"));
    max_index = hi.at("index").get<std::uint64_t>();
    at_max = hi.at("at");
  }
};

}  // namespace ppfxt::numeric
