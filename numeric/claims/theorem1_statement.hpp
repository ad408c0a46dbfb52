// What Theorem 1 rests on, checked by computation over the paper's LaTeX text (the committed
// excerpt numeric/claims/theorem1_excerpt.inc, made by tools/make_theorem1_excerpt.py; the test
// compares it with the whole source and fails where that is missing). Each claim scans the text
// with braces and blanks removed ("{{\bar d}_1}" -> "\bard_1"), locates every use of a symbol by
// line and equation number ((n) = the n-th equation environment), and decides whether the paper
// defines or constrains it; where it does not, the verdict is `unstated` and a finding gives the
// place used and the reading ppfxt takes. A search that finds nothing to decide on (the symbol,
// the citation or the coefficient is not in the text) gives `undecided`, never the favourable
// verdict:
//   theorem1.assumptions_stated   "Assumptions 1-2" of Theorem 1 are stated environments (their
//                                 text is quoted from the source).
//   theorem1.dbar1_defined        d̄1 of (38)-(39) is defined.
//   theorem1.t1_defined           t1 of "when t > t1" before (39) is defined.
//   theorem1.omega_hat_d          (37) is the law of the Omega_hat_d that (36), (38), (39) use
//                                 (as printed its left side is Omega_hat: `misprint`).
//   theorem1.smoothing_constants  delta_1, eps_1, delta_2, eps_2 of (36)-(37) are constrained.
//   theorem1.gain_condition       the (39) coefficients k11/(1+p) - 1/2, k12/(1+q) - 1/2 that
//                                 (40) needs positive are made positive by a stated condition
//                                 ("k_11 >", "\ge", or "... < k_11"; a bound "0" is positivity).
// A scenario value printed next to the text says whether the paper gives it (provenance): the
// running text's "symbol = value" against the scenario's value.
// No throws beyond allocation.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lemmas/control_law.hpp"
#include "lemmas/rational.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric {

/// Consecutive lines of the LaTeX source: the number of the first, the equation environments
/// before it, and the text.
struct PaperChunk {
  int first_line = 1;
  int equations_before = 0;
  std::string_view text;
};

/// The committed excerpt.
const std::vector<PaperChunk>& theorem1_excerpt();

/// One use of a symbol: line, equation number (0 = running text) and the normalised line.
struct TextHit {
  int line = 0;
  int equation = 0;
  std::string after;   ///< the normalised text after the token (up to 12 characters)
  std::string before;  ///< the normalised text before the token (up to 12 characters)
};

/// Every occurrence of `token` (normalised: no braces, no blanks); a token that starts with a
/// letter or digit only where it starts a word (not after a letter or a backslash).
std::vector<TextHit> find_symbol(const std::vector<PaperChunk>& text, std::string_view token);

/// Whether a use defines its symbol: followed by "=", ":=", "\triangleq", "\le", "\ge", "<",
/// ">", "is", "denote(s)", "\in" or "\buildrel" (the test of the "is it defined" claims).
bool defines_symbol(const TextHit& h);

/// The lines the text covers, as "25, 104-110, 330-403".
std::string scanned_lines(const std::vector<PaperChunk>& text);

/// The body of every `env` environment (the raw text between \begin{env} and \end{env}), with
/// the line its text starts on.
struct EnvironmentBody {
  int line = 0;
  std::string text;
};
std::vector<EnvironmentBody> environment_bodies(const std::vector<PaperChunk>& text,
                                                std::string_view env);

/// A value of a scenario as ppfxt prints it next to the paper's text.
struct ScenarioValue {
  std::string token;                   ///< the symbol in the LaTeX, normalised ("\\lambda_3")
  std::string name;                    ///< as ppfxt prints it ("lambda3")
  double value = 0;                    ///< the scenario's value
  std::optional<lemmas::Ratio> ratio;  ///< p, q: compared with the text's "\\frac{num}{den}"
};
/// The running text's value of v.token that equals v's value (its line), if any.
std::optional<int> paper_line_of(const std::vector<PaperChunk>& text, const ScenarioValue& v);
/// "k11 = 1 (the paper's, line 430)", "lambda3 = 0.1 (the scenario's assumption: the paper gives
/// no value)" or "x = 2 (the scenario's; the paper gives 3, line 7)": the scenario's value against
/// every "symbol = number" of the running text.
std::string provenance(const std::vector<PaperChunk>& text, const ScenarioValue& v);

ClaimResult check_assumptions_stated(const std::vector<PaperChunk>& text);
/// `d_amp`: the amplitude of d1 the scenarios take as dbar1.
ClaimResult check_dbar1_defined(const std::vector<PaperChunk>& text, double d_amp);
ClaimResult check_t1_defined(const std::vector<PaperChunk>& text);
ClaimResult check_omega_hat_d(const std::vector<PaperChunk>& text);
/// `scenario`: the smoothing constants a scenario takes (delta1, epsilon1, delta2, epsilon2).
ClaimResult check_smoothing_constants(const std::vector<PaperChunk>& text,
                                      const lemmas::ControlGains<double>& scenario);
/// `k11, p, k12, q`: the scenario gains, for the margins of the reading.
ClaimResult check_gain_condition(const std::vector<PaperChunk>& text, double k11, lemmas::Ratio p,
                                 double k12, lemmas::Ratio q);

void register_theorem1_statement_claims(Registry& r);

}  // namespace ppfxt::numeric
