// Every settling bound of Section II.B for one parameter set, with the precondition of each
// decided exactly (what `ppfxt settle` prints and the verify figures draw):
//   T1 (5) and the residual bound V_res = min{R6, R7} (4), Lemma 1 (any 0 < p < 1 < q);
//   T2 (8), Remark 1;
//   Lemma 2 (10), needs p + q = 2 exactly;
//   Lemma 3 (11)-(13), needs (a - 1) p + q = a for an integer a >= 2, i.e. a = (q - p)/(1 - p);
//   Lemma 4 (14)-(15) as printed, needs p = p2/p1, q = q2/q1 with naturals;
//   lemma4_tight, each split of (6)/(7) integrated down to its residual level (any real p, q);
//   T_exact, the time of the comparison system to reach V_res (numeric/settling_truth.hpp).
// Exactness: a precondition is decided on the exact rationals of the command line (app::Number);
// a number written with sqrt, pi or e, or with more digits than a 63-bit ratio holds, is not
// exact and fails the preconditions of Lemmas 2-4.
// Throws std::invalid_argument (via lemmas::validate) naming the parameter and the paper's
// constraint when p, q, mu1, mu2, tau are out of range, and when mu3 <= 0 or V0 <= 0.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "lemmas/settling_params.hpp"

namespace ppfxt::app {

/// The largest a for which Lemma 3's closed form is evaluated: I_a (13) sums floor(a/2) terms;
/// beyond this the bound is reported as not evaluated rather than computed slowly.
inline constexpr long kMaxLemma3A = 100000;

/// A bound may fall below the ground truth T_exact only by the error of the two evaluations:
/// T_exact is good to kSettlingTruthRelTol = 1e-10 relative, the closed forms to a few hundred
/// ulps; ten times the former is the margin. A bound further below T_exact is not a valid bound
/// (a bug or a false lemma) and is never named `tightest`.
inline constexpr double kBoundBelowTruthRelTol = 1e-9;

/// Bounds that agree to this relative difference are equal up to the rounding of their different
/// evaluations (closed form against quadrature: a few 1e-16 measured, e.g. Lemma 3 and the tight
/// bound, which are the same integral for (a-1)p + q = a); the first in the order T1, T2,
/// lemma2, lemma3, lemma4, lemma4_tight is then named `tightest`, so a printed lemma wins a tie.
inline constexpr double kBoundTieRelTol = 1e-12;

struct SettleInput {
  Number p, q, mu1, mu2, mu3, tau;  ///< as parsed; the double values are used for the formulas
  double V0 = std::numeric_limits<double>::infinity();  ///< initial V, > 0 (default: worst case)
};

/// Whether a lemma's precondition holds, and the sentence saying why not.
struct Precondition {
  bool holds = false;
  std::string failure;  ///< e.g. "Lemma 2 needs p + q = 2 exactly per (10); got ..."
};

struct Lemma3Bound {
  long a = 0;
  double bound = 0;
};

struct SettleBounds {
  double T1 = 0;
  double T2 = 0;
  std::optional<double> lemma2;
  std::optional<Lemma3Bound> lemma3;
  std::optional<double> lemma4;
  double lemma4_tight = 0;
  double residual_V = 0;
  double T_exact = 0;
  std::string tightest;              ///< name of the smallest valid bound
  std::vector<std::string> invalid;  ///< bounds below T_exact (beyond kBoundBelowTruthRelTol)
  Precondition lemma2_pre, lemma3_pre, lemma4_pre;
};

/// Preconditions decided exactly (see the header comment).
Precondition lemma2_precondition(const Number& p, const Number& q);
/// On success `a` is set.
Precondition lemma3_precondition(const Number& p, const Number& q, long* a);
Precondition lemma4_precondition(const Number& p, const Number& q);

/// Checks the domain of every parameter (throws as described above).
void validate_settle_input(const SettleInput& in);

/// Computes every bound; validates first.
SettleBounds compute_settle_bounds(const SettleInput& in);

/// A Number for a rational known in the code (figure parameter sets).
Number exact_number(lemmas::Ratio r);
/// A Number for a double known in the code (no exact form is claimed).
Number double_number(double v);

}  // namespace ppfxt::app
