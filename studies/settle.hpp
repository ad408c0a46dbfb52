// Every settling bound of Section II.B for one parameter set, with the precondition of each
// decided exactly (what `ppfxt settle` prints and the verify figures draw):
//   T1 (5) and the residual bound V_res = min{R6, R7} (4), Lemma 1 (any 0 < p < 1 < q);
//   T2 (8), Remark 1;
//   Lemma 2 (10), needs p + q = 2 exactly;
//   Lemma 3 (11)-(13), needs (a - 1) p + q = a for an integer a >= 2, i.e. a = (q - p)/(1 - p);
//   Lemma 4 (14)-(15) as printed, needs p = p2/p1, q = q2/q1 with naturals;
//   lemma4_tight, each split of (6)/(7) integrated down to its residual level (any real p, q);
//   T_exact, the time of the comparison system to reach V_res (numeric/proof/settling_truth.hpp).
// Exactness: a precondition and every range is decided on the exact rationals of the input
// (studies::Number::rational); a number written with sqrt, pi or e is not exact and fails the
// preconditions of Lemmas 2-4.
// Numbers: every bound is evaluated at 50 digits from the exact rationals and held as its natural
// logarithm (SettleBounds::precise): the complements 1 - p, q - 1, 1 - tau are taken exactly from
// the rationals, the bounds by lemmas/settling_log.hpp (log space; the residual level
// R6 = (.)^(1/p) leaves even the 50-digit range for p -> 0), T_exact at 50 digits with its error
// estimate (numeric/proof/settling_truth.hpp). The preconditions are lemmas/preconditions.hpp;
// here they are only worded. The double fields
// are the nearest doubles (+inf or 0 outside the double range; the figures use them).
// Throws studies::InputError (studies/input_error.hpp) naming the parameter and the paper's
// constraint when p, q, mu1, mu2, tau are out of range or mu3 <= 0 or V0 <= 0, and naming the
// range ppfxt computes (kSettleMin .. kSettleMax below) when a parameter is inside the paper's
// domain but outside it.
// settle() is the study behind `ppfxt settle`: it returns a SettleResult, a plain struct holding
// every bound with the 17 significant digits printed (what a Python binding hands on as is), and
// settle_json() writes it as the one JSON object of `settle --json`.
#pragma once

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"
#include "studies/input_error.hpp"
#include "studies/number.hpp"

namespace ppfxt::studies {

/// The largest a for which Lemma 3's closed form is evaluated: I_a (13) sums floor(a/2) terms;
/// beyond this the bound is reported as not evaluated rather than computed slowly.
inline constexpr long kMaxLemma3A = 100000;

/// The range `settle` computes, beyond the paper's open constraints 0 < p < 1 < q, mu > 0,
/// 0 < tau < 1 (each checked on the exact rational): p, 1 - p, q - 1, tau, 1 - tau and every mu
/// and V0 at least kSettleMin, q and every mu and V0 at most kSettleMax. The limits are those of
/// the 50-digit evaluation with every margin tested (tests/app/settle_test.cpp, the corner table
/// tests/app/data/settle_corners.inc): beyond them ln R6 = ln(.)/p, the Beta-form exponents and
/// the quadrature of T_exact leave the range where 50 digits carry 17 correct ones.
inline constexpr double kSettleMin = 1e-300;
inline constexpr double kSettleMax = 1e300;

/// A bound may fall below the ground truth T_exact only by the error of the two evaluations:
/// T_exact's own error estimate plus this relative margin for the 50-digit closed forms and
/// Beta-form integrals (good to 1e-40 relative; 1e-30 leaves room for the cancellation checks
/// of lemmas::kSettleMaxDigitsLost). A bound further below T_exact is not a valid bound (a bug or a
/// false lemma) and is never named `tightest`.
inline constexpr double kBoundBelowTruthRelTol = 1e-30;

/// In the kPlot evaluation (doubles): T_exact is good to kSettlingTruthRelTol = 1e-10 relative,
/// the closed forms to a few hundred ulps; ten times the former is the margin.
inline constexpr double kPlotBelowTruthRelTol = 1e-9;

/// Bounds that agree to this relative difference are equal up to the rounding of their different
/// evaluations (closed form against quadrature, e.g. Lemma 3 and the tight bound, which are the
/// same integral for (a-1)p + q = a); the first in the order T1, T2, lemma2, lemma3, lemma4,
/// lemma4_tight is then named `tightest`, so a printed lemma wins a tie.
inline constexpr double kBoundTieRelTol = 1e-12;

struct SettleInput {
  Number p, q, mu1, mu2, mu3, tau;  ///< as parsed (exact rationals where written so)
  /// Initial V, > 0; empty: infinity (the worst case over all initial conditions).
  std::optional<Number> V0;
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

/// The bounds at 50 digits, each as its natural logarithm (a bound may lie outside the double
/// range; residual_V even outside the 50-digit one, so it is never exponentiated here).
struct PreciseBounds {
  mp50 T1, T2, lemma4_tight, residual_V;
  std::optional<mp50> lemma2, lemma3, lemma4;
  /// T_exact and its error estimate, linear (T_exact = 0 only when V0 <= V_res).
  mp50 T_exact, T_exact_error;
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
  double T_exact_error = 0;
  PreciseBounds precise;
  std::string tightest;              ///< name of the smallest valid bound
  std::vector<std::string> invalid;  ///< bounds below T_exact (beyond its error, see above)
  Precondition lemma2_pre, lemma3_pre, lemma4_pre;
};

/// Preconditions decided exactly (see the header comment).
Precondition lemma2_precondition(const Number& p, const Number& q);
/// On success `a` is set.
Precondition lemma3_precondition(const Number& p, const Number& q, long* a);
Precondition lemma4_precondition(const Number& p, const Number& q);

/// Checks the domain of every parameter (throws as described above).
void validate_settle_input(const SettleInput& in);

/// kPrinted: every bound at 50 digits as described in the header comment (what `settle` prints;
/// about a second). kPlot: the double templates of lemmas/ and the double T_exact, good to
/// kSettlingTruthRelTol (1e-10) relative for the moderate parameter sets of the figures, where
/// 99 evaluations per curve are needed; `precise` is left empty.
enum class SettlePrecision { kPlot, kPrinted };

/// Computes every bound; validates first. The default is the figures' kPlot (the only caller
/// that does not print its numbers as such); `settle` asks for kPrinted.
SettleBounds compute_settle_bounds(const SettleInput& in,
                                   SettlePrecision precision = SettlePrecision::kPlot);

/// A Number for a rational known in the code (figure parameter sets).
Number exact_number(lemmas::Ratio r);
/// A Number for a double known in the code (no exact form is claimed).
Number double_number(double v);

/// The lemmas whose precondition settle() can be asked to require.
enum class SettleLemma { kLemma2, kLemma3, kLemma4 };
/// "lemma2", "lemma3", "lemma4".
std::string_view settle_lemma_name(SettleLemma lemma);
/// The lemma of that name; empty for any other text.
std::optional<SettleLemma> settle_lemma(std::string_view name);

struct SettleOptions {
  SettleInput input;
  /// Each listed lemma's precondition must hold: decided (exactly) before any bound is computed,
  /// a failure throws InputError with parameter "require lemmaN".
  std::vector<SettleLemma> require;
};

/// One value as `settle` prints it: `digits` holds 17 significant digits (log_value_text below:
/// a decimal exponent, or "exp(L)" beyond the 50-digit range); `nearest` is the nearest double
/// (+inf or 0 outside the double range). `in_double_range`: the value is a normal double, and
/// JSON writes `nearest` (which reads back to the same 17 digits), else the string `digits`.
struct SettleValue {
  std::string digits;
  double nearest = 0;
  bool in_double_range = false;
};

struct SettleLemma3Value {
  long a = 0;
  SettleValue bound;
};

/// Every bound of `settle` at 50 digits, printed to 17 (a bound whose precondition does not hold
/// is empty, and its Precondition says why).
struct SettleResult {
  SettleInput input;  ///< the parameters (their text and doubles are printed with the bounds)
  SettleValue T1, T2;
  std::optional<SettleValue> lemma2;
  std::optional<SettleLemma3Value> lemma3;
  std::optional<SettleValue> lemma4;
  SettleValue lemma4_tight, residual_V, T_exact, T_exact_error;
  std::string tightest;                    ///< name of the smallest valid bound
  std::vector<std::string> below_T_exact;  ///< bounds below T_exact (not valid bounds here)
  Precondition lemma2_pre, lemma3_pre, lemma4_pre;
};

/// The study of `ppfxt settle`: validates, decides the required preconditions, then every bound
/// at kPrinted. Throws InputError (bad input, a required precondition that fails) and
/// std::domain_error when the 50-digit evaluation cannot carry the parameter set to 17 digits.
SettleResult settle(const SettleOptions& options);

/// The JSON object of `settle --json`: the keys T1, T2, lemma2, lemma3 ({"a", "bound"}), lemma4,
/// lemma4_tight, residual_V, T_exact, T_exact_error (each a number or its digits, null when its
/// precondition fails), tightest, below_T_exact, V0 (a number or "infinity") and parameters.
nlohmann::json settle_json(const SettleResult& result);

/// A value given by its natural logarithm as text: {:.17g} of the double when it lies in the
/// normal double range, else 17 significant digits with a decimal exponent from the 50-digit
/// value ("1.2345678901234567e+310"), or "exp(L)" when even the decimal exponent is beyond the
/// 50-digit range (residual levels like 0.2^(1e300)).
std::string log_value_text(const mp50& log_value);
/// A linear 50-digit value (T_exact, its error) as text: "0", or as log_value_text.
std::string linear_value_text(const mp50& v);

}  // namespace ppfxt::studies
