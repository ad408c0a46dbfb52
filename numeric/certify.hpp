// Interval (Arb ball) certificates of the paper's inequalities, verdict `certified` (DESIGN.md
// section 3). Each certificate is a best-first branch-and-bound on the claim's domain: the
// claim is written as sup g < threshold, g is evaluated on boxes with ppfxt::Ball through the
// lemmas/ templates (no formula re-typed), and a box is done once the ball's upper end is below
// the threshold. Point evaluations (balls at box midpoints) give the lower end of the supremum
// and, if one is certainly >= threshold, a rigorous counterexample. Unbounded domains are closed
// by an analytic tail bound, stated with each certificate and itself evaluated in Ball.
//
// Claims (register_certified_claims, numeric/claims.hpp):
//   lemma8.sqrt_bound.certified  (19) with dv = 1 (the gap is homogeneous of degree 1 in (v, dv),
//                                so dv = 1 is no loss), v in [0, V], evenness for v < 0, tail
//                                gap(v) <= 1/v^3 for v >= V.
//   lemma8.atan_bound.certified  (20) with dv = 1, v in [0, V] (near 0: gap <= v since
//                                atan <= pi/2), tail from atan(y) <= y - y^3/3 + y^5/5.
//   lemma7.bound.certified       (18) with delta = 1 (homogeneous), rho = eps/delta in
//                                [1e-3, 1e3] reduced to [1e-3, 1] by the symmetry eps <-> delta,
//                                w = eps t, tail ratio <= sqrt(1 + rho^2)/t.
//   remark1.t1_lt_t2.certified   (8) vs (5) on a compact box, mu2 = 1 and mu1 = mu1/mu2 (T1 and
//                                T2 are homogeneous of degree -1 in (mu1, mu2)); T1/T2 depends on
//                                (p, q) only through l = (1-p)/(q-p) and increases with tau, so
//                                the search runs on (l, mu1/mu2) at the largest tau, with the
//                                mean-value form (ball dual numbers, digamma for Gamma').
// Throws std::invalid_argument on an empty or inverted domain.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "numeric/ball.hpp"
#include "numeric/claim.hpp"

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
};

/// Best-first branch-and-bound for sup g < threshold on the box `domain`.
MaxSearchResult maximize_below(const BoxFunction& g, std::span<const Range> domain,
                               const MaxSearchOptions& options);

/// (19) with the constant num/den (0.2576 = 2576/10000 as printed). `v_max` is V.
ClaimResult certify_lemma8_sqrt_bound(long num = 2576, long den = 10000, double v_max = 4);
/// (20): 0 <= gap(v) < (2/pi) dv, `factor` scales the bound (1 as printed).
ClaimResult certify_lemma8_atan_bound(double factor = 1, double v_max = 10);
/// (18) for rho = eps/delta in [rho_min, rho_max] (0 < rho_min <= 1 <= rho_max), with the
/// bound eps delta / sqrt(eps^2 + delta^2) scaled by `factor` (1 as printed).
ClaimResult certify_lemma7_bound(double rho_min = 1e-3, double rho_max = 1e3, double factor = 1);

/// The compact box of the Remark 1 certificate.
struct Remark1Box {
  Range p{0.05, 0.95};
  Range q{1.05, 20};
  Range tau{0.05, 0.95};
  Range log10_mu_ratio{-3, 3};  ///< log10(mu1/mu2)
};
/// T1 < T2 on `box`; `t2_factor` scales T2 (1 as printed; < 1 to test that a false claim is
/// caught).
ClaimResult certify_remark1(const Remark1Box& box = {}, double t2_factor = 1,
                            std::uint64_t max_boxes = 1'000'000);

}  // namespace ppfxt::numeric
