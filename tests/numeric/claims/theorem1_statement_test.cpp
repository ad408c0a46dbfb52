// numeric/claims/theorem1_statement: the committed excerpt is the paper's text (checked line by
// line against the LaTeX source when it is present at kSeedPath, and the verdicts computed on
// the whole source equal those on the excerpt); each claim gives `unstated`/`misprint` on the
// printed text and turns to `holds` once the text states what is missing (and the assumption
// claim to `unstated` once the assumptions are removed).
#include "numeric/claims/theorem1_statement.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ppfxt::numeric {
namespace {

/// Where the project keeps the paper's LaTeX source (not in the repository).
constexpr const char* kSeedPath = "/work/shared/seed/000_a9107caa9377b881.txt";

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
  if (!std::filesystem::exists(kSeedPath)) {
    // Without the source, the excerpt's own numbering is checked: (36)-(39) where they belong.
    const auto uses = find_symbol(theorem1_excerpt(), "\\bard_1");
    ASSERT_EQ(uses.size(), 3u);
    EXPECT_EQ(uses[0].equation, 38);
    EXPECT_EQ(uses[2].equation, 39);
    return;
  }
  std::ifstream in(kSeedPath);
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
  EXPECT_EQ(check_dbar1_defined(whole).worst, check_dbar1_defined(ex).worst);
  EXPECT_EQ(check_t1_defined(whole).worst, check_t1_defined(ex).worst);
  EXPECT_EQ(check_omega_hat_d(whole).worst, check_omega_hat_d(ex).worst);
  EXPECT_EQ(check_smoothing_constants(whole).verdict, check_smoothing_constants(ex).verdict);
  EXPECT_EQ(check_gain_condition(whole, 1, 0.6, 1.5, 5.0 / 3).verdict,
            check_gain_condition(ex, 1, 0.6, 1.5, 5.0 / 3).verdict);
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
  const ClaimResult d = check_dbar1_defined(theorem1_excerpt());
  EXPECT_EQ(d.verdict, Verdict::unstated) << d.evidence;
  ASSERT_EQ(d.findings.size(), 1u);
  EXPECT_EQ(d.findings[0].source, "(38)-(39)");
  const ClaimResult t = check_t1_defined(theorem1_excerpt());
  EXPECT_EQ(t.verdict, Verdict::unstated) << t.evidence;
  ASSERT_EQ(t.worst["uses"].size(), 1u);
  EXPECT_EQ(t.worst["uses"][0]["line"], 394);
  // Stated, they are found.
  Edited dd("where $1/2 < p", "where ${\\bar d}_1 = \\sup |d_1|$, $1/2 < p");
  EXPECT_EQ(check_dbar1_defined(dd.chunks).verdict, Verdict::holds);
  Edited tt("Then when $t > {t_1}$",
            "Let ${t_1}$ denote the differentiator's settling time. "
            "Then when $t > {t_1}$");
  EXPECT_EQ(check_t1_defined(tt.chunks).verdict, Verdict::holds);
}

TEST(Theorem1Statement, OmegaHatReadingIsChecked) {
  const ClaimResult r = check_omega_hat_d(theorem1_excerpt());
  EXPECT_EQ(r.verdict, Verdict::misprint) << r.evidence;
  ASSERT_EQ(r.worst["Omega_hat"].size(), 1u);
  EXPECT_EQ(r.worst["Omega_hat"][0]["equation"], 37);
  Edited fixed("{\\dot {\\hat \\Omega} }", "{\\dot {\\hat \\Omega}_d }");
  EXPECT_EQ(check_omega_hat_d(fixed.chunks).verdict, Verdict::holds);
}

TEST(Theorem1Statement, SmoothingConstraintsAreFound) {
  const ClaimResult r = check_smoothing_constants(theorem1_excerpt());
  EXPECT_EQ(r.verdict, Verdict::unstated) << r.evidence;
  Edited stated("where ${\\hat \\Omega _d}$",
                "where $\\delta_1 > 0, \\varepsilon_1 > 0, \\delta_2 > 0, \\varepsilon_2 > 0$ and "
                "${\\hat \\Omega _d}$");
  EXPECT_EQ(check_smoothing_constants(stated.chunks).verdict, Verdict::holds);
}

TEST(Theorem1Statement, GainConditionIsChecked) {
  const ClaimResult r = check_gain_condition(theorem1_excerpt(), 1, 0.6, 1.5, 5.0 / 3);
  EXPECT_EQ(r.verdict, Verdict::unstated) << r.evidence;
  EXPECT_NEAR(r.worst["k11_over_1p_minus_half"].get<double>(), 0.125, 1e-15);
  EXPECT_NEAR(r.worst["k12_over_1q_minus_half"].get<double>(), 0.0625, 1e-15);
  Edited stated("${k_{11}} > 0,{k_{12}} > 0", "${k_{11}} > (1+p)/2,{k_{12}} > (1+q)/2");
  EXPECT_EQ(check_gain_condition(stated.chunks, 1, 0.6, 1.5, 5.0 / 3).verdict, Verdict::holds);
}

}  // namespace
}  // namespace ppfxt::numeric
