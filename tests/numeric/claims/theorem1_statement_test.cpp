// numeric/claims/theorem1_statement: the committed excerpt is the paper's text (checked line by
// line against the LaTeX source at kSeedPath or $PPFXT_PAPER_SOURCE, which must be present, and
// the verdicts computed on the whole source equal those on the excerpt); each claim gives
// `unstated`/`misprint` on the printed text and turns to `holds` once the text states what is
// missing (and the assumption claim to `unstated` once the assumptions are removed); a search
// that finds nothing gives `undecided`; the sentences of the findings follow the text and the
// values they are given.
#include "numeric/claims/theorem1_statement.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ppfxt::numeric {
namespace {

/// Where the project keeps the paper's LaTeX source (not in the repository); the environment
/// variable PPFXT_PAPER_SOURCE names another place.
constexpr const char* kSeedPath = "/work/shared/seed/000_a9107caa9377b881.txt";

/// The Sim I values the claims are registered with (scenarios/sim1.toml).
lemmas::ControlGains<double> sim1_smoothing() {
  lemmas::ControlGains<double> g;
  g.delta1 = g.epsilon1 = g.delta2 = g.epsilon2 = 0.1;
  return g;
}
constexpr lemmas::Ratio kP{3, 5}, kQ{5, 3};

/// The excerpt with `from` replaced by `to` (once, in the chunk that has it).
struct Edited {
  std::vector<std::string> texts;
  std::vector<PaperChunk> chunks;
  Edited(const std::string& from, const std::string& to) {
    bool done = false;
    for (const auto& c : theorem1_excerpt()) texts.emplace_back(c.text);
    for (auto& t : texts) {
      const auto pos = t.find(from);
      if (!done && pos != std::string::npos) t.replace(pos, from.size(), to), done = true;
    }
    EXPECT_TRUE(done) << from;
    for (std::size_t i = 0; i < texts.size(); ++i) {
      const auto& c = theorem1_excerpt()[i];
      chunks.push_back({c.first_line, c.equations_before, texts[i]});
    }
  }
};

TEST(Theorem1Statement, ExcerptIsThePapersText) {
  const char* env = std::getenv("PPFXT_PAPER_SOURCE");
  const std::filesystem::path seed = env ? env : kSeedPath;
  // Without the source nothing is compared: that is a failure, not a pass.
  ASSERT_TRUE(std::filesystem::exists(seed))
      << "the paper's LaTeX source is missing at " << seed
      << " (set PPFXT_PAPER_SOURCE to its path): the excerpt cannot be checked";
  std::ifstream in(seed);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string all = ss.str();
  std::vector<std::string> lines;
  std::istringstream ls(all);
  for (std::string l; std::getline(ls, l);) lines.push_back(l);
  for (const auto& c : theorem1_excerpt()) {
    std::istringstream cs{std::string(c.text)};
    int n = c.first_line;
    for (std::string l; std::getline(cs, l); ++n) {
      ASSERT_LE(n, static_cast<int>(lines.size()));
      EXPECT_EQ(l, lines[n - 1]) << "line " << n;
    }
    int eqs = 0;
    for (int i = 0; i + 1 < c.first_line; ++i) {
      if (lines[i].find("\\begin{equation}") != std::string::npos) ++eqs;
    }
    EXPECT_EQ(eqs, c.equations_before) << "chunk at line " << c.first_line;
  }
  // The whole paper gives the same verdicts and the same uses as the excerpt.
  const std::vector<PaperChunk> whole{{1, 0, all}};
  const auto& ex = theorem1_excerpt();
  EXPECT_EQ(check_assumptions_stated(whole).verdict, check_assumptions_stated(ex).verdict);
  EXPECT_EQ(check_dbar1_defined(whole, 0.3).worst, check_dbar1_defined(ex, 0.3).worst);
  EXPECT_EQ(check_t1_defined(whole).worst, check_t1_defined(ex).worst);
  EXPECT_EQ(check_omega_hat_d(whole).worst, check_omega_hat_d(ex).worst);
  EXPECT_EQ(check_smoothing_constants(whole, sim1_smoothing()).verdict,
            check_smoothing_constants(ex, sim1_smoothing()).verdict);
  EXPECT_EQ(check_gain_condition(whole, 1, kP, 1.5, kQ).verdict,
            check_gain_condition(ex, 1, kP, 1.5, kQ).verdict);
}

TEST(Theorem1Statement, MissingAssumptionsAreCaught) {
  const ClaimResult printed = check_assumptions_stated(theorem1_excerpt());
  EXPECT_EQ(printed.verdict, Verdict::holds) << printed.evidence;
  EXPECT_EQ(printed.samples, 2u);
  Edited none("\\begin{assumption}\nThe desired", "The desired");
  const ClaimResult one = check_assumptions_stated(none.chunks);
  EXPECT_EQ(one.verdict, Verdict::unstated) << one.evidence;
  EXPECT_EQ(one.findings.size(), 1u);
}

TEST(Theorem1Statement, DefinitionsAreFound) {
  const ClaimResult d = check_dbar1_defined(theorem1_excerpt(), 0.3);
  EXPECT_EQ(d.verdict, Verdict::unstated) << d.evidence;
  ASSERT_EQ(d.findings.size(), 1u);
  EXPECT_EQ(d.findings[0].source, "(38)-(39)");
  const ClaimResult t = check_t1_defined(theorem1_excerpt());
  EXPECT_EQ(t.verdict, Verdict::unstated) << t.evidence;
  ASSERT_EQ(t.worst["uses"].size(), 1u);
  EXPECT_EQ(t.worst["uses"][0]["line"], 394);
  // Stated, they are found.
  Edited dd("where $1/2 < p", "where ${\\bar d}_1 = \\sup |d_1|$, $1/2 < p");
  EXPECT_EQ(check_dbar1_defined(dd.chunks, 0.3).verdict, Verdict::holds);
  Edited tt("Then when $t > {t_1}$",
            "Let ${t_1}$ denote the differentiator's settling time. "
            "Then when $t > {t_1}$");
  EXPECT_EQ(check_t1_defined(tt.chunks).verdict, Verdict::holds);
}

TEST(Theorem1Statement, OmegaHatReadingIsChecked) {
  const ClaimResult r = check_omega_hat_d(theorem1_excerpt());
  EXPECT_EQ(r.verdict, Verdict::misprint) << r.evidence;
  ASSERT_EQ(r.worst["d_dt_Omega_hat"].size(), 1u);
  EXPECT_EQ(r.worst["d_dt_Omega_hat"][0]["equation"], 37);
  EXPECT_EQ(r.worst["Omega_hat_other"].size(), 0u);
  Edited fixed("{\\dot {\\hat \\Omega} }", "{\\dot {\\hat \\Omega}_d }");
  EXPECT_EQ(check_omega_hat_d(fixed.chunks).verdict, Verdict::holds);
}

TEST(Theorem1Statement, SmoothingConstraintsAreFound) {
  const ClaimResult r = check_smoothing_constants(theorem1_excerpt(), sim1_smoothing());
  EXPECT_EQ(r.verdict, Verdict::unstated) << r.evidence;
  Edited stated("where ${\\hat \\Omega _d}$",
                "where $\\delta_1 > 0, \\varepsilon_1 > 0, \\delta_2 > 0, \\varepsilon_2 > 0$ and "
                "${\\hat \\Omega _d}$");
  EXPECT_EQ(check_smoothing_constants(stated.chunks, sim1_smoothing()).verdict, Verdict::holds);
}

TEST(Theorem1Statement, GainConditionIsChecked) {
  const ClaimResult r = check_gain_condition(theorem1_excerpt(), 1, kP, 1.5, kQ);
  EXPECT_EQ(r.verdict, Verdict::unstated) << r.evidence;
  EXPECT_NEAR(r.worst["k11_over_1p_minus_half"].get<double>(), 0.125, 1e-15);
  EXPECT_NEAR(r.worst["k12_over_1q_minus_half"].get<double>(), 0.0625, 1e-15);
  Edited stated("${k_{11}} > 0,{k_{12}} > 0", "${k_{11}} > (1+p)/2,{k_{12}} > (1+q)/2");
  EXPECT_EQ(check_gain_condition(stated.chunks, 1, kP, 1.5, kQ).verdict, Verdict::holds);
}

// A search that finds nothing is `undecided`, never the favourable verdict.
TEST(Theorem1Statement, FailedSearchIsUndecided) {
  const std::vector<PaperChunk> none{{1, 0, "Nothing of the paper."}};
  EXPECT_EQ(check_dbar1_defined(none, 0.3).verdict, Verdict::undecided);
  EXPECT_EQ(check_t1_defined(none).verdict, Verdict::undecided);
  EXPECT_EQ(check_omega_hat_d(none).verdict, Verdict::undecided);
  EXPECT_EQ(check_smoothing_constants(none, sim1_smoothing()).verdict, Verdict::undecided);
  EXPECT_EQ(check_gain_condition(none, 1, kP, 1.5, kQ).verdict, Verdict::undecided);
  EXPECT_EQ(check_assumptions_stated(none).verdict, Verdict::undecided);
  // One symbol missing is enough: epsilon_2 renamed everywhere it occurs in (36)-(37).
  std::vector<std::string> texts;
  std::vector<PaperChunk> renamed;
  for (const auto& c : theorem1_excerpt()) {
    std::string t(c.text);
    for (auto pos = t.find("varepsilon _2"); pos != std::string::npos;
         pos = t.find("varepsilon _2")) {
      t.replace(pos, 13, "varrho _2");
    }
    texts.push_back(t);
  }
  for (std::size_t i = 0; i < texts.size(); ++i) {
    renamed.push_back(
        {theorem1_excerpt()[i].first_line, theorem1_excerpt()[i].equations_before, texts[i]});
  }
  const ClaimResult s = check_smoothing_constants(renamed, sim1_smoothing());
  EXPECT_EQ(s.verdict, Verdict::undecided) << s.evidence;
  // The coefficients of (39) not found: undecided, whatever the conditions on the gains.
  Edited no39("\\frac{{{k_{11}}}}{{1 + p}} - \\frac{1}{2}", "k_{11}");
  EXPECT_EQ(check_gain_condition(no39.chunks, 1, kP, 1.5, kQ).verdict, Verdict::undecided);
  // Theorem 1's citation not found: undecided.
  Edited uncited("\\emph{Assumptions 1-2}", "the assumptions");
  EXPECT_EQ(check_assumptions_stated(uncited.chunks).verdict, Verdict::undecided);
}

// Bounds are read whatever their first digit and whichever relation states them.
TEST(Theorem1Statement, GainBoundsAreReadInEveryForm) {
  // "k_11 > 0.8" is a bound, not positivity (starts with "0"): not one ppfxt can compare with
  // (1+p)/2 for every p, so undecided; quoted in the evidence.
  Edited point8("${k_{11}} > 0,", "${k_{11}} > 0.8,");
  const ClaimResult a = check_gain_condition(point8.chunks, 1, kP, 1.5, kQ);
  EXPECT_EQ(a.verdict, Verdict::undecided) << a.evidence;
  EXPECT_NE(a.evidence.find("'k_11>0.8' (line 366)"), std::string::npos) << a.evidence;
  // \ge and \geq state bounds as ">" does.
  Edited ge("${k_{11}} > 0,{k_{12}} > 0", "${k_{11}} \\ge (1+p)/2,{k_{12}} \\geq (1+q)/2");
  EXPECT_EQ(check_gain_condition(ge.chunks, 1, kP, 1.5, kQ).verdict, Verdict::holds);
  // ... and so does the bound written before the gain.
  Edited before("${k_{11}} > 0,{k_{12}} > 0", "$(1+p)/2 < {k_{11}}, (1+q)/2 \\le {k_{12}}");
  EXPECT_EQ(check_gain_condition(before.chunks, 1, kP, 1.5, kQ).verdict, Verdict::holds);
  // "0 < k_11" is positivity as "k_11 > 0" is.
  Edited zero_before("${k_{11}} > 0,", "$0 < {k_{11}},");
  EXPECT_EQ(check_gain_condition(zero_before.chunks, 1, kP, 1.5, kQ).verdict, Verdict::unstated);
}

// The sentences of the findings are computed from the text and the values given, not typed in.
TEST(Theorem1Statement, FindingSentencesFollowTheirInputs) {
  // Gains that violate the condition are said to violate it; values not the paper's say so.
  const ClaimResult bad = check_gain_condition(theorem1_excerpt(), 0.5, kP, 1.5, kQ);
  ASSERT_EQ(bad.findings.size(), 1u);
  const std::string& w = bad.findings[0].what;
  EXPECT_NE(w.find("violate the condition"), std::string::npos) << w;
  EXPECT_EQ(w.find("satisf"), std::string::npos) << w;
  EXPECT_NE(w.find("k11 = 0.5 (the scenario's; the paper gives 1, line 430)"), std::string::npos)
      << w;
  const ClaimResult good = check_gain_condition(theorem1_excerpt(), 1, kP, 1.5, kQ);
  ASSERT_EQ(good.findings.size(), 1u);
  EXPECT_NE(good.findings[0].what.find("k11 = 1 (the paper's, line 430)"), std::string::npos);
  EXPECT_NE(good.findings[0].what.find("p = 3/5 (the paper's, line 430)"), std::string::npos);
  EXPECT_NE(good.findings[0].what.find("so they satisfy the condition"), std::string::npos);
  // The assumptions are quoted from the text.
  Edited weaker("The disturbances are bounded as well as smooth.", "The disturbances are small.");
  const ClaimResult a = check_assumptions_stated(weaker.chunks);
  EXPECT_EQ(a.verdict, Verdict::holds) << a.evidence;
  EXPECT_NE(a.evidence.find("Assumption 2 (line 109): 'The disturbances are small.'"),
            std::string::npos)
      << a.evidence;
  EXPECT_EQ(a.evidence.find("smooth"), a.evidence.find("smooth and known")) << a.evidence;
  // Which smoothing constants the paper gives is read from its text: delta_1 only.
  lemmas::ControlGains<double> g = sim1_smoothing();
  g.epsilon1 = 0.2;
  const ClaimResult s = check_smoothing_constants(theorem1_excerpt(), g);
  ASSERT_EQ(s.findings.size(), 1u);
  const std::string& sw = s.findings[0].what;
  EXPECT_NE(sw.find("delta1 = 0.1 (the paper's, line 430)"), std::string::npos) << sw;
  EXPECT_NE(sw.find("epsilon1 = 0.2 (the scenario's assumption: the paper gives no value)"),
            std::string::npos)
      << sw;
  // dbar_1's reading: the scenario's amplitude of d1 against the paper's d_1 = 0.3 sin(2t).
  const ClaimResult d = check_dbar1_defined(theorem1_excerpt(), 0.5);
  ASSERT_EQ(d.findings.size(), 1u);
  EXPECT_NE(d.findings[0].what.find("amplitude of d1 = 0.5 (the scenario's; the paper gives 0.3, "
                                    "line 423)"),
            std::string::npos)
      << d.findings[0].what;
}

// (37)'s misprint reading needs Omega_hat without _d nowhere but on the left of (37).
TEST(Theorem1Statement, OmegaHatMisprintNeedsNoOtherUse) {
  Edited other("\\lambda _1^{ - 1}{\\left( {{{\\hat \\Omega }_d} - {{\\bar d}_1}} \\right)^2}",
               "\\lambda _1^{ - 1}{\\left( {{\\hat \\Omega } - {{\\bar d}_1}} \\right)^2}");
  const ClaimResult r = check_omega_hat_d(other.chunks);
  EXPECT_EQ(r.verdict, Verdict::undecided) << r.evidence;
  EXPECT_TRUE(r.findings.empty());
  const ClaimResult printed = check_omega_hat_d(theorem1_excerpt());
  ASSERT_EQ(printed.findings.size(), 1u);
  EXPECT_NE(printed.findings[0].what.find(
                "while (36), (37), (38), (39) and the running text use Omega_hat_d"),
            std::string::npos)
      << printed.findings[0].what;
}

}  // namespace
}  // namespace ppfxt::numeric
