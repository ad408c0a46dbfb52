// Tests of numeric/control/scenario.hpp: the shipped scenarios parse; errors name file, line and
// key; every TOML key of the PF and UBF parameter lists (lemmas/parameter_list.hpp) is read,
// required and checked against the list's constraint and equation.
#include "numeric/control/scenario.hpp"

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "lemmas/parameter_list.hpp"

namespace ppfxt::numeric {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string sim1_text() {
  return read_text(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim1.toml");
}

/// The message of the invalid_argument that parsing `text` throws ("" if none).
std::string parse_error(const std::string& text) {
  try {
    parse_scenario(text, "test.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// The 1-based line of the first line of `text` that starts with `prefix`.
int line_of(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.rfind(prefix, 0) == 0) return n;
  }
  return -1;
}

std::string replace_line(std::string text, const std::string& prefix, const std::string& with) {
  const auto pos = text.find("\n" + prefix);
  EXPECT_NE(pos, std::string::npos) << prefix;
  const auto end = text.find('\n', pos + 1);
  return text.replace(pos + 1, end - pos - 1, with);
}

TEST(Scenario, ShippedScenariosParse) {
  const Scenario s1 = load_scenario(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim1.toml");
  ASSERT_EQ(s1.runs.size(), 5u);
  EXPECT_EQ(s1.runs[3].m, lemmas::Ratio::make(1, 7));
  EXPECT_DOUBLE_EQ(s1.runs[3].proposed.ubf_params.n, 1.0 / 7);
  EXPECT_EQ(s1.runs[4].proposed.ubf, lemmas::UbfVariant::ppc);
  // e1(0) = -2 pi/15 + pi/18 = -7 pi/90 (PAPER.md)
  EXPECT_NEAR(s1.runs[0].funnel.params.e0, -7 * std::acos(-1.0) / 90, 1e-15);
  EXPECT_NEAR(s1.plant.m_e, -0.18057692307692308, 1e-15);
  const Scenario s2 = load_scenario(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim2.toml");
  ASSERT_EQ(s2.runs.size(), 3u);
  EXPECT_EQ(s2.runs[1].kind, LawKind::proposed_no_pf);
  EXPECT_FALSE(s2.runs[1].proposed.funnel);
  EXPECT_EQ(s2.runs[2].kind, LawKind::cfb);
  EXPECT_DOUBLE_EQ(s2.runs[0].funnel.params.einf_l, 0.01);
  EXPECT_DOUBLE_EQ(s2.runs[0].proposed.ubf_params.c1, 0.2);
}

TEST(Scenario, UnknownKeyNamesKeyAndLine) {
  std::string text = sim1_text();
  text = replace_line(text, "k12 = 1.5", "k12 = 1.5\nk13 = 2.0");
  const int line = line_of(text, "k13");
  const std::string msg = parse_error(text);
  EXPECT_NE(msg.find("test.toml:" + std::to_string(line) + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find("law.k13"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
}

TEST(Scenario, OutOfRangeValueNamesKeyLineAndEquation) {
  std::string text = replace_line(sim1_text(), "k21 = 2.0", "k21 = -2.0");
  const std::string msg = parse_error(text);
  EXPECT_NE(msg.find("test.toml:" + std::to_string(line_of(text, "k21")) + ":"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("law.k21"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(35)"), std::string::npos) << msg;
}

TEST(Scenario, ExponentMustBeAnOddRatio) {
  std::string text = replace_line(sim1_text(), "p = \"3/5\"", "p = \"2/3\"");
  const std::string msg = parse_error(text);
  EXPECT_NE(msg.find("law.p"), std::string::npos) << msg;
  EXPECT_NE(msg.find("odd"), std::string::npos) << msg;
  text = replace_line(sim1_text(), "q = \"5/3\"", "q = 1.6667");
  EXPECT_NE(parse_error(text).find("exact ratio"), std::string::npos);
}

TEST(Scenario, AnExponentTooLargeForA64BitIntegerIsAnErrorNotACrash) {
  // Found by the scenario fuzzer: the digits of "a/b" went to std::stoll, whose out_of_range
  // escaped the parser (a crash under the fuzzer, exit 3 from ppfxt simulate).
  for (const char* p : {"p = \"3/50000000000000000000\"", "p = \"30000000000000000000/5\""}) {
    const std::string msg = parse_error(replace_line(sim1_text(), "p = \"3/5\"", p));
    EXPECT_NE(msg.find("law.p"), std::string::npos) << p << ": " << msg;
    EXPECT_NE(msg.find("below 2^63"), std::string::npos) << p << ": " << msg;
  }
}

TEST(Scenario, RunOverrideErrorsNameTheRun) {
  std::string text = sim1_text();
  const auto pos = text.find("m = \"1/5\"");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 9, "mm = \"1/5\"");
  const std::string msg = parse_error(text);
  EXPECT_NE(msg.find("run.ubf_m1_5.law.mm"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
}

TEST(Scenario, MissingKeyIsAnError) {
  std::string text = replace_line(sim1_text(), "lambda3 = 0.1", "");
  const std::string msg = parse_error(text);
  EXPECT_NE(msg.find("law.lambda3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
}

TEST(Scenario, EveryListedKeyIsRequiredAndCheckedWithItsEquation) {
  auto check = [](const lemmas::Parameter& q, const std::string& section) {
    const std::string key(q.toml_key), where = section + "." + key;
    const std::string text = sim1_text();
    const std::string missing = parse_error(replace_line(text, key + " = ", ""));
    EXPECT_NE(missing.find(where + ": is missing"), std::string::npos) << missing;
    const std::string bad = q.rule == lemmas::Rule::odd_ratio ? "\"2/3\"" : "0.0";
    const std::string msg = parse_error(replace_line(text, key + " = ", key + " = " + bad));
    EXPECT_NE(msg.find(where), std::string::npos) << msg;
    EXPECT_NE(msg.find(lemmas::requirement(q)), std::string::npos) << msg;
  };
  int keys = 0;
  for (const lemmas::Parameter& q : lemmas::kPfParameters) {
    if (q.toml_key.empty()) continue;
    check(q, "funnel");
    ++keys;
  }
  for (const lemmas::Parameter& q : lemmas::kUbfParameters) {
    check(q, "law");
    ++keys;
  }
  EXPECT_EQ(keys, 13);  // 9 [funnel] keys (all but e0) and 4 [law] keys
}

TEST(Scenario, LawModelReplacesThePairAndIsResolvedAgainstTheScenarioFolder) {
  std::string text = replace_line(sim1_text(), "ubf = \"ubf29\"", "model = \"../m/x.toml\"");
  text = replace_line(text, "pf = \"exp\"", "# pf: the model's");
  // The classical run returns to the built-in pair, with a pf of its own.
  text = replace_line(text, "ubf = \"ppc\"", "ubf = \"ppc\"\n[run.funnel]\npf = \"exp\"");
  const Scenario sc = parse_scenario(text, "/a/scenarios/s.toml");
  ASSERT_EQ(sc.runs.size(), 5u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(sc.runs[i].model_file, "/a/m/x.toml") << i;
    EXPECT_EQ(sc.runs[i].model_line, line_of(text, "model = "));
    // Unbound (no compiled kernel): refused, not run with a default PF.
    EXPECT_THROW((void)make_law(sc.runs[i]), std::invalid_argument);
  }
  EXPECT_TRUE(sc.runs[4].model_file.empty());
  EXPECT_EQ(sc.runs[4].proposed.ubf, lemmas::UbfVariant::ppc);
  EXPECT_NO_THROW((void)make_law(sc.runs[4]));
  // Without its [run.funnel] pf, the classical run has no PF at all.
  std::string no_pf = replace_line(sim1_text(), "ubf = \"ubf29\"", "model = \"x.toml\"");
  no_pf = replace_line(no_pf, "pf = \"exp\"", "# pf: the model's");
  EXPECT_NE(parse_error(no_pf).find("funnel.pf: is missing"), std::string::npos)
      << parse_error(no_pf);
  // model beside ubf, and pf beside a model, are conflicts naming the line.
  const std::string both =
      replace_line(sim1_text(), "ubf = \"ubf29\"", "ubf = \"ubf29\"\nmodel = \"x.toml\"");
  EXPECT_NE(parse_error(both).find("test.toml:" + std::to_string(line_of(both, "ubf = ")) +
                                   ": law.ubf: conflicts with model"),
            std::string::npos)
      << parse_error(both);
  const std::string pf = replace_line(sim1_text(), "ubf = \"ubf29\"", "model = \"x.toml\"");
  EXPECT_NE(parse_error(pf).find("test.toml:" + std::to_string(line_of(pf, "pf = ")) +
                                 ": funnel.pf: conflicts with law.model"),
            std::string::npos)
      << parse_error(pf);
}

TEST(Scenario, FigureMustNameExistingRuns) {
  std::string text = sim1_text();
  const auto pos = text.find("runs = [\"ubf_m1_7\"]");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 19, "runs = [\"nope\"]");
  EXPECT_NE(parse_error(text).find("'nope' is not the name of a [[run]]"), std::string::npos);
}

std::string sim2_text() {
  return read_text(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim2.toml");
}

/// Sim II with the sech funnel (23)-(24) of a slow lower and a fast upper shape (a_l = 0.1,
/// a_u = 50): ordered at the scenario's e1(0) = -0.244 rad (A_l, A_u < 0 and g_u <= g_l), but at
/// e1(0) > Delta + ebar_inf (A_l, A_u > 0) K_u - K_l ~ -e1(0) + Delta + ebar_inf < 0 in mid-funnel.
std::string sim2_sech_text(const std::string& x1_range) {
  std::string t = replace_line(sim2_text(), "pf = ", "pf = \"sech\"");
  t = replace_line(t, "a_l = ", "a_l = 0.1");
  t = replace_line(t, "a_u = ", "a_u = 50.0");
  return replace_line(t, "x1 = { dist", "x1 = " + x1_range);
}

TEST(Scenario, MonteCarloX1RangeWhoseFunnelCrossesIsRefused) {
  const std::string inside = sim2_sech_text("{ dist = \"uniform\", lo = -0.52, hi = -0.32 }");
  EXPECT_EQ(parse_error(inside), "");
  // x1(0) = 0: e1(0) = pi/18 = 0.1745 rad, where this funnel crosses.
  const std::string text = sim2_sech_text("{ dist = \"uniform\", lo = -0.52, hi = 0.0 }");
  const std::string msg = parse_error(text);
  EXPECT_NE(msg.find(fmt::format("test.toml:{}: montecarlo.x1:", line_of(text, "x1 = { dist"))),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("[-0.52, 0]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("the funnel crosses"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(21)-(28)"), std::string::npos) << msg;
  // The normal distribution is truncated to [lo, hi]: the same range is refused.
  EXPECT_NE(parse_error(sim2_sech_text(
                "{ dist = \"normal\", mean = -0.4, sd = 0.01, lo = -0.52, hi = 0.0 }")),
            "");
}

TEST(Scenario, MonteCarloX1RangeOutsideTheFunnelAtZeroIsRefused) {
  // Delta = e_inf = 1e-300, below the rounding of e1(0) ~ -0.2 rad: K_l(0) = e1(0) - Delta
  // rounds to e1(0), which is then not inside the open funnel. The nominal funnel is ordered
  // (A_l, A_u < 0, exp shapes equal), so only the range check can refuse it.
  std::string text = replace_line(sim2_text(), "delta_l = ", "delta_l = 1e-300");
  text = replace_line(text, "einf_l = ", "einf_l = 1e-300");
  const std::string msg = parse_error(text);
  EXPECT_NE(msg.find(fmt::format("test.toml:{}: montecarlo.x1:", line_of(text, "x1 = { dist"))),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("[-0.52, -0.32]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("outside the open funnel (K_l(0), K_u(0))"), std::string::npos) << msg;
  EXPECT_NE(msg.find("K_l(0) < e1(0) < K_u(0)"), std::string::npos) << msg;
  // Without the [montecarlo] x1 range the scenario parses (the check is on the drawn range).
  EXPECT_EQ(parse_error(replace_line(text, "x1 = { dist", "")), "");
}

TEST(Scenario, TomlSyntaxErrorHasLine) {
  const std::string msg = parse_error("[plant\nJ_alpha = 1\n");
  EXPECT_NE(msg.find("test.toml:1:"), std::string::npos) << msg;
}

}  // namespace
}  // namespace ppfxt::numeric
