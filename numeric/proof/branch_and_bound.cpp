#include "numeric/proof/branch_and_bound.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <vector>

namespace ppfxt::numeric {

namespace {

struct Box {
  std::vector<double> lo, hi;
  double upper = 0;  // upper end of g on the box
  int depth = 0;
};
struct ByUpper {
  bool operator()(const Box& a, const Box& b) const { return a.upper < b.upper; }
};

std::vector<Ball> balls_of(const std::vector<double>& lo, const std::vector<double>& hi) {
  std::vector<Ball> out;
  out.reserve(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) out.push_back(Ball::interval(lo[i], hi[i]));
  return out;
}

/// Upper end of g on a box; +inf for a non-finite ball (a division by a ball containing 0).
double upper_of(const Ball& b) {
  return b.is_finite() ? b.upper() : std::numeric_limits<double>::infinity();
}

}  // namespace

MaxSearchResult maximize_below(const BoxFunction& g, std::span<const Range> domain,
                               const MaxSearchOptions& opt) {
  return maximize_below_upper([&g](std::span<const Ball> box) { return upper_of(g(box)); }, g,
                              domain, opt);
}

MaxSearchResult maximize_below_upper(const BoxUpper& box_upper, const BoxFunction& g,
                                     std::span<const Range> domain, const MaxSearchOptions& opt) {
  if (domain.empty()) throw std::invalid_argument("maximize_below: empty domain");
  for (const auto& [lo, hi] : domain) {
    if (!(lo <= hi)) throw std::invalid_argument("maximize_below: inverted range");
  }
  BallPrecision precision(opt.precision_bits);
  const auto t0 = std::chrono::steady_clock::now();
  const double refute_at = std::isnan(opt.refute_threshold) ? opt.threshold : opt.refute_threshold;
  const std::size_t n = domain.size();
  MaxSearchResult res;
  res.sup_lower = -std::numeric_limits<double>::infinity();
  std::priority_queue<Box, std::vector<Box>, ByUpper> queue;
  std::vector<Box> stuck;  // boxes at the minimal width, not below the threshold
  double stuck_upper = -std::numeric_limits<double>::infinity();

  auto probe_midpoint = [&](const Box& b) {
    std::vector<double> mid(n);
    for (std::size_t i = 0; i < n; ++i) mid[i] = 0.5 * (b.lo[i] + b.hi[i]);
    std::vector<Ball> pt;
    for (double m : mid) pt.emplace_back(m);
    const Ball v = g(pt);
    ++res.boxes;
    if (v.is_finite() && v.lower() > res.sup_lower) {
      res.sup_lower = v.lower();
      res.argmax = mid;
    }
  };
  auto push = [&](Box b) {
    b.upper = box_upper(balls_of(b.lo, b.hi));
    if (std::isnan(b.upper)) b.upper = std::numeric_limits<double>::infinity();
    ++res.boxes;
    res.max_depth = std::max(res.max_depth, b.depth);
    probe_midpoint(b);
    queue.push(std::move(b));
  };
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  Box root;
  for (const auto& [lo, hi] : domain) {
    root.lo.push_back(lo);
    root.hi.push_back(hi);
  }
  push(root);

  while (true) {
    const double top = queue.empty() ? -std::numeric_limits<double>::infinity() : queue.top().upper;
    res.sup_upper = std::max(top, stuck_upper);
    if (res.sup_lower >= refute_at) {
      res.outcome = SearchOutcome::refuted;  // a point ball lies certainly at or above threshold
      break;
    }
    if (res.sup_upper < opt.threshold &&
        (opt.sup_tolerance <= 0 || res.sup_upper - res.sup_lower <= opt.sup_tolerance ||
         queue.empty())) {
      res.outcome = SearchOutcome::certified;
      break;
    }
    const bool out_of_boxes = res.boxes >= opt.max_boxes;
    const bool out_of_time = elapsed() >= opt.max_seconds;
    if (queue.empty() || out_of_boxes || out_of_time) {
      // Every box below the threshold proves the claim (only the width of the supremum
      // enclosure was not reached); otherwise what is left is reported.
      if (res.sup_upper < opt.threshold) {
        res.outcome = SearchOutcome::certified;
      } else {
        res.outcome = SearchOutcome::undecided;
        res.stop_reason = queue.empty()  ? "minimal box width reached"
                          : out_of_boxes ? "box budget"
                                         : "time budget";
      }
      break;
    }
    Box b = queue.top();
    queue.pop();
    // Split the widest coordinate, measured in units of its domain width.
    std::size_t k = 0;
    double widest = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const double span = domain[i].second - domain[i].first;
      const double w = span > 0 ? (b.hi[i] - b.lo[i]) / span : 0;
      if (w > widest) widest = w, k = i;
    }
    if (widest < opt.min_width) {
      stuck_upper = std::max(stuck_upper, b.upper);
      if (!(b.upper < opt.threshold)) stuck.push_back(std::move(b));
      continue;
    }
    const double mid = 0.5 * (b.lo[k] + b.hi[k]);
    Box left = b, right = b;
    left.hi[k] = mid;
    right.lo[k] = mid;
    left.depth = right.depth = b.depth + 1;
    push(std::move(left));
    push(std::move(right));
  }
  if (res.outcome == SearchOutcome::undecided) {
    auto add_left = [&](const Box& b) {
      if (b.upper < opt.threshold) return;
      if (res.left_hull.empty()) {
        for (std::size_t i = 0; i < n; ++i) res.left_hull.emplace_back(b.lo[i], b.hi[i]);
      }
      for (std::size_t i = 0; i < n; ++i) {
        res.left_hull[i].first = std::min(res.left_hull[i].first, b.lo[i]);
        res.left_hull[i].second = std::max(res.left_hull[i].second, b.hi[i]);
      }
      ++res.left_boxes;
    };
    for (const auto& b : stuck) add_left(b);
    while (!queue.empty()) {
      add_left(queue.top());
      queue.pop();
    }
  }
  return res;
}

}  // namespace ppfxt::numeric
