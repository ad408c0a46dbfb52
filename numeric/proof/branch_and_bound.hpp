// Best-first branch and bound for sup g < threshold on a box (the proof method of every interval
// certificate, numeric/claims/certified.cpp): g is evaluated on boxes with ppfxt::Ball through
// the lemmas/ templates, and a box is done once the ball's upper end is below the threshold. Point
// evaluations (balls at box midpoints) give the lower end of the supremum and, if one is certainly
// >= threshold, a rigorous counterexample. Outcomes: certified (every box below the threshold),
// refuted (a point ball at or above the refute threshold), undecided (box or time budget, or the
// minimal box width reached; the boxes left and their hull are reported).
// Throws std::invalid_argument on an empty domain or an inverted range.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "numeric/proof/ball.hpp"

namespace ppfxt::numeric {

/// One coordinate range [lo, hi] of a box domain.
using Range = std::pair<double, double>;

/// g evaluated on a box (one ball per coordinate, each enclosing its range).
using BoxFunction = std::function<Ball(std::span<const Ball>)>;

struct MaxSearchOptions {
  double threshold = 0;  ///< the claim is sup g < threshold (certified below it)
  /// A point whose ball lies at or above this refutes the claim; when the true threshold is not
  /// a double, certify below its lower end and refute above its upper end. NaN: `threshold`.
  double refute_threshold = std::numeric_limits<double>::quiet_NaN();
  double sup_tolerance = 0;             ///< > 0: also narrow [sup_lower, sup_upper] to this width
  std::uint64_t max_boxes = 1'000'000;  ///< evaluation budget (boxes evaluated)
  double max_seconds = std::numeric_limits<double>::infinity();  ///< wall-time budget
  double min_width = 1e-14;   ///< a box narrower than this (per unit of domain width) is not split
  long precision_bits = 128;  ///< Ball working precision of the search
};

enum class SearchOutcome { certified, refuted, undecided };

struct MaxSearchResult {
  SearchOutcome outcome = SearchOutcome::undecided;
  double sup_lower = 0;        ///< a value g certainly reaches (lower end of a point ball)
  double sup_upper = 0;        ///< no point of the domain has g above this (rounded outward)
  std::vector<double> argmax;  ///< the point where sup_lower was found
  std::uint64_t boxes = 0;     ///< boxes evaluated
  int max_depth = 0;           ///< deepest bisection level
  /// undecided: why the search stopped ("box budget", "time budget", "minimal box width").
  std::string stop_reason;
  std::uint64_t left_boxes = 0;  ///< boxes not shown below the threshold when it stopped
  std::vector<Range> left_hull;  ///< the smallest box containing all of them (empty if none)
};

/// Best-first branch-and-bound for sup g < threshold on the box `domain`.
MaxSearchResult maximize_below(const BoxFunction& g, std::span<const Range> domain,
                               const MaxSearchOptions& options);

/// g's upper end on a box (+inf where there is no bound), for an enclosure that is not a ball
/// (numeric/proof/expr_ball.hpp: ExtBall, a half-line at a compactified end).
using BoxUpper = std::function<double(std::span<const Ball>)>;

/// maximize_below with the box evaluation given as an upper end (box_upper) and the point
/// evaluation at box midpoints as a ball (point); the same search and outcomes otherwise.
MaxSearchResult maximize_below_upper(const BoxUpper& box_upper, const BoxFunction& point,
                                     std::span<const Range> domain,
                                     const MaxSearchOptions& options);

}  // namespace ppfxt::numeric
