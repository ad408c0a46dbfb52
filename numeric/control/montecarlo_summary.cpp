#include "numeric/control/montecarlo_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/math/special_functions/beta.hpp>

namespace ppfxt::numeric {

std::pair<double, double> clopper_pearson_95(std::uint64_t k, std::uint64_t n) {
  if (n == 0 || k > n) throw std::invalid_argument("clopper_pearson_95: needs 0 <= k <= n, n >= 1");
  constexpr double kAlpha = 0.05;
  const double kd = static_cast<double>(k), nd = static_cast<double>(n);
  const double lo = k == 0 ? 0.0 : boost::math::ibeta_inv(kd, nd - kd + 1, kAlpha / 2);
  const double hi = k == n ? 1.0 : boost::math::ibeta_inv(kd + 1, nd - kd, 1 - kAlpha / 2);
  return {lo, hi};
}

double quantile(std::vector<double>& v, double q) {
  if (v.empty()) throw std::invalid_argument("quantile of no values");
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  // On an order statistic itself, that one (0 times an infinite difference would be NaN).
  if (h == static_cast<double>(lo)) return v[lo];
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

namespace {

QuantileSet quantiles_of(std::vector<double>& v) {
  QuantileSet q;
  if (v.empty()) return q;
  for (std::size_t i = 0; i < std::size(kSummaryQuantiles); ++i) {
    q.at[i] = quantile(v, kSummaryQuantiles[i]);
  }
  return q;
}

}  // namespace

std::vector<LawSummary> summarize(const MonteCarloResult& r) {
  std::vector<LawSummary> out;
  for (const auto& law : r.laws) {
    std::vector<double> cost, peak, e1, entry;
    LawSummary s;
    s.name = law;
    const MonteCarloRecord* worst = nullptr;
    auto worse = [](const MonteCarloRecord& a, const MonteCarloRecord& b) {
      if (a.exit_time.has_value() != b.exit_time.has_value()) return a.exit_time.has_value();
      if (a.exit_time) return *a.exit_time < *b.exit_time;
      const double lowest = -std::numeric_limits<double>::infinity();  // none: the least
      return a.max_abs_e1_after_Ts.value_or(lowest) > b.max_abs_e1_after_Ts.value_or(lowest);
    };
    for (const auto& rec : r.records) {
      if (rec.law != law) continue;
      ++s.runs;
      s.in_funnel += rec.in_funnel ? 1 : 0;
      cost.push_back(rec.integral_u1_sq);
      peak.push_back(rec.peak_abs_u1);
      if (rec.max_abs_e1_after_Ts) e1.push_back(*rec.max_abs_e1_after_Ts);
      s.stopped_non_finite += rec.stopped_non_finite ? 1 : 0;
      if (rec.t_enter_residual)
        entry.push_back(*rec.t_enter_residual);
      else
        ++s.never_entered_residual;
      if (!worst || worse(rec, *worst)) worst = &rec;
    }
    if (s.runs == 0) continue;
    s.clopper_pearson_95 = clopper_pearson_95(s.in_funnel, s.runs);
    s.fraction = static_cast<double>(s.in_funnel) / static_cast<double>(s.runs);
    s.integral_u1_sq = quantiles_of(cost);
    s.peak_abs_u1 = quantiles_of(peak);
    s.max_abs_e1_after_Ts = quantiles_of(e1);
    s.t_enter_residual = quantiles_of(entry);
    s.worst_run = worst->index;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace ppfxt::numeric
