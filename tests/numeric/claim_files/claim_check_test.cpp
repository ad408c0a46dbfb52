// The generic checkers of claim files (numeric/claim_files/claim_check.hpp) on claims whose truth
// is known by hand: a wrong constant, a loose one, a wrong coefficient, a true inequality.
#include "numeric/claim_files/claim_check.hpp"

#include <gtest/gtest.h>

#include <list>
#include <string>
#include <vector>

#include "numeric/claim_files/claim_file.hpp"

namespace ppfxt::claim_files {
namespace {

using numeric::Verdict;

numeric::ClaimResult run_one(const std::string& text, numeric::RunContext ctx = {}) {
  static std::list<std::vector<ClaimFile>> keep;  // the registry's checks point into the files
  keep.emplace_back();
  keep.back().push_back(parse_claim_file(text, "t.toml"));
  const numeric::Registry reg = claim_registry(keep.back());
  return numeric::Registry::run_one(reg.specs().at(0), ctx).result;
}

TEST(ClaimCheck, WrongInequalityFailsWithRecheckedWitness) {
  // x^2 >= x is false on (0, 1): the witness is a point of (0, 2) whose 200-digit ball of
  // rhs - lhs = x^2 - x lies below 0.
  const auto r = run_one(R"toml([variables]
x = { domain = "(0, 2)" }
[[claim]]
id = "wrong"
source = "test"
inequality = "x^2 >= x"
)toml");
  ASSERT_EQ(r.verdict, Verdict::fails) << r.evidence;
  ASSERT_TRUE(r.witness.contains("rhs_minus_lhs_ball_200_digits")) << r.witness.dump();
  const double x = r.witness["point"]["x"].get<double>();
  EXPECT_GT(x, 0);
  EXPECT_LT(x, 1);
  EXPECT_LT(r.witness["margin_mp50"].get<double>(), 0);
  EXPECT_GT(r.rechecks, 0u);
}

TEST(ClaimCheck, TrueInequalityOnBoundedBoxIsCertified) {
  const auto r = run_one(R"toml([variables]
x = { domain = "[1/2, 3]" }
y = { domain = "[0, 1]" }
[[claim]]
id = "exp"
source = "test"
inequality = "1 + x + y < exp(x + y)"
)toml");
  EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
  EXPECT_FALSE(r.certificate.is_null());
}

TEST(ClaimCheck, UnboundedDomainIsSampledOnlyAndHolds) {
  const auto r = run_one(R"toml([variables]
x = { domain = "(0, inf)" }
[[claim]]
id = "log"
source = "test"
inequality = "log(x) <= x - 1"
)toml");
  EXPECT_EQ(r.verdict, Verdict::holds) << r.evidence;
  EXPECT_NE(r.evidence.find("unbounded"), std::string::npos) << r.evidence;
}

TEST(ClaimCheck, ChainFailsOnItsSecondLink) {
  const auto r = run_one(R"toml([variables]
x = { domain = "[0, 1]" }
[[claim]]
id = "chain"
source = "test"
inequality = "0 <= x < 1"
)toml");
  ASSERT_EQ(r.verdict, Verdict::fails) << r.evidence;
  EXPECT_EQ(r.witness["point"]["x"].get<double>(), 1.0);
}

TEST(ClaimCheck, LooseConstantGivesTightValue) {
  // sup x (1 - x) on [0, 1] is 1/4 at x = 1/2; 0.4 is loose by more than one unit of 0.1 (0.3
  // would be the tight value rounded up to its one digit).
  const auto r = run_one(R"toml([variables]
x = { domain = "[0, 1]" }
[[claim]]
id = "loose"
source = "test"
sup = "x*(1 - x)"
constant = "0.4"
)toml");
  ASSERT_EQ(r.verdict, Verdict::loose) << r.evidence;
  const double lo = r.tight["sup"][0].get<double>(), hi = r.tight["sup"][1].get<double>();
  EXPECT_LE(lo, 0.25);
  EXPECT_GE(hi, 0.25);
  EXPECT_LT(hi - lo, 1e-10);
  EXPECT_NEAR(r.tight["at"]["x"].get<double>(), 0.5, 1e-4);
  ASSERT_EQ(r.findings.size(), 1u);
}

TEST(ClaimCheck, WrongConstantFailsWithRecheckedWitness) {
  const auto r = run_one(R"toml([variables]
y = { domain = "(-inf, inf)" }
[[claim]]
id = "kappa"
source = "test"
sup = "abs(y) - y*tanh(y)"
constant = "0.27"
)toml");
  ASSERT_EQ(r.verdict, Verdict::fails) << r.evidence;
  ASSERT_TRUE(r.witness.contains("constant_minus_value_ball_200_digits")) << r.witness.dump();
  EXPECT_EQ(r.witness["constant_minus_value_ball_200_digits"].get<std::string>().rfind("[-", 0), 0u)
      << r.witness.dump();
}

TEST(ClaimCheck, RoundedUpConstantIsCertified) {
  // Polycarpou and Ioannou's kappa: sup |y| - y tanh(y) = 0.2784645... <= 0.2785, within one
  // unit of its last digit.
  const auto r = run_one(R"toml([variables]
y = { domain = "[-40, 40]" }
[[claim]]
id = "kappa"
source = "test"
sup = "abs(y) - y*tanh(y)"
constant = "0.2785"
)toml");
  ASSERT_EQ(r.verdict, Verdict::certified) << r.evidence;
  const double lo = r.certificate["enclosure"]["sup"][0].get<double>();
  EXPECT_NEAR(lo, 0.27846454276, 1e-10);
}

TEST(ClaimCheck, InfQuestionIsTheMirror) {
  const auto r = run_one(R"toml([variables]
x = { domain = "[0, 2]" }
[[claim]]
id = "inf"
source = "test"
inf = "(x - 1)^2 + 1/2"
constant = "0"
)toml");
  ASSERT_EQ(r.verdict, Verdict::loose) << r.evidence;
  EXPECT_NEAR(r.tight["inf"][0].get<double>(), 0.5, 1e-10);
}

TEST(ClaimCheck, WrongCoefficientIdentityFailsWithWitness) {
  const auto r = run_one(R"toml([variables]
x = { domain = "(0, inf)" }
[[claim]]
id = "square"
source = "test"
identity = "(x + 1)^2 == x^2 + 3*x + 1"
)toml");
  ASSERT_EQ(r.verdict, Verdict::fails) << r.evidence;
  EXPECT_FALSE(r.witness.is_null());
}

TEST(ClaimCheck, TrueIdentityIsCertifiedByGinac) {
  const auto r = run_one(R"toml([variables]
x = { domain = "(0, inf)" }
[[claim]]
id = "partial_fractions"
source = "test"
identity = "1/(x + 1) - 1/(x + 2) == 1/((x + 1)*(x + 2))"
)toml");
  EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
}

TEST(ClaimCheck, SamplesAreSeeded) {
  const std::string text = R"toml([variables]
x = { domain = "(0, 2)" }
[[claim]]
id = "wrong"
source = "test"
inequality = "x^2 >= x"
)toml";
  numeric::RunContext a, b;
  a.seed = b.seed = 7;
  EXPECT_EQ(run_one(text, a).witness, run_one(text, b).witness);
}

TEST(ClaimCheck, OnlyTheVariablesAClaimReadsAreItsDomain) {
  // y is unbounded but 1 + x < exp(x) + 1/2 reads only x in [1/2, 3]: certified, and the
  // evidence's points name x alone.
  const auto r = run_one(R"toml([variables]
y = { domain = "(-inf, inf)" }
x = { domain = "[1/2, 3]" }
[[claim]]
id = "exp"
source = "test"
inequality = "1 + x < exp(x) + 1/2"
)toml");
  EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
  EXPECT_FALSE(r.worst["point"].contains("y")) << r.worst.dump();
}

}  // namespace
}  // namespace ppfxt::claim_files
