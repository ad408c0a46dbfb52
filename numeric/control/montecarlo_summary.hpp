// The summary of a Monte Carlo campaign (numeric/control/montecarlo.hpp), per law: how many runs
// stayed in the funnel, with the 95% Clopper-Pearson interval of that fraction, the quantiles of
// int u1^2, peak |u1|, max |e1| after Ts and the entry time into the residual band (4), and the
// worst run. A typed result: the report floor (numeric/report/montecarlo_json.hpp) writes it,
// and the claims read it, without a JSON document in between.
// Throws std::invalid_argument from clopper_pearson_95 / quantile on arguments out of range.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "numeric/control/montecarlo.hpp"

namespace ppfxt::numeric {

/// 95% Clopper-Pearson interval of a binomial proportion k / n (n >= 1).
std::pair<double, double> clopper_pearson_95(std::uint64_t k, std::uint64_t n);

/// Quantile q in [0, 1] of `v` (linear interpolation between order statistics, Hyndman-Fan
/// type 7); `v` is sorted in place. Throws std::invalid_argument when v is empty.
double quantile(std::vector<double>& v, double q);

/// The quantiles a summary gives, in this order.
inline constexpr double kSummaryQuantiles[] = {0.0, 0.05, 0.5, 0.95, 1.0};
inline constexpr const char* kSummaryQuantileNames[] = {"min", "p05", "median", "p95", "max"};

/// The quantiles of one quantity over a law's runs: none over no value (no run reached Ts, or
/// no run entered the residual band). A value may be +inf (a cost beyond double).
struct QuantileSet {
  std::optional<double> at[std::size(kSummaryQuantiles)];
};

struct LawSummary {
  std::string name;
  std::uint64_t runs = 0;
  std::uint64_t in_funnel = 0;
  double fraction = 0;  ///< in_funnel / runs
  std::pair<double, double> clopper_pearson_95{0, 0};
  std::uint64_t never_entered_residual = 0;
  std::uint64_t stopped_non_finite = 0;
  QuantileSet integral_u1_sq, peak_abs_u1, max_abs_e1_after_Ts, t_enter_residual;
  /// The run that left the funnel earliest, else the one with the largest max |e1| after Ts.
  std::uint64_t worst_run = 0;
};

/// One summary per law with at least one record, in the campaign's law order.
std::vector<LawSummary> summarize(const MonteCarloResult& r);

}  // namespace ppfxt::numeric
