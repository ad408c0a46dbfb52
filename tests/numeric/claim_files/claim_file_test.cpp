// Reading claim files (numeric/claim_files/claim_file.hpp): the schema, and every refusal names
// the file and the line.
#include "numeric/claim_files/claim_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace ppfxt::claim_files {
namespace {

using ::testing::HasSubstr;

const char* kGood = R"toml([variables]
x = { domain = "(0, inf)" }
n = { domain = "[1, 10]", kind = "integer" }
[parameters]
eps = "1/10"
[[claim]]
id = "a.b"
source = "Lemma 3, (12)"
inequality = "0 <= x*eps < x + 1"
[[claim]]
id = "c"
source = "(4)"
sup = "x*exp(-x)"
constant = "0.368"
)toml";

TEST(ClaimFile, ReadsVariablesParametersAndClaims) {
  const ClaimFile f = parse_claim_file(kGood, "good.toml");
  ASSERT_EQ(f.variables.size(), 2u);
  EXPECT_EQ(domain_text(f.variables[0]), "(0, inf)");
  EXPECT_EQ(f.variables[1].kind, VarKind::integer);
  ASSERT_EQ(f.claims.size(), 2u);
  EXPECT_EQ(f.claims[0].terms.size(), 3u);
  EXPECT_EQ(f.claims[0].relations[0], Relation::le);
  EXPECT_EQ(f.claims[0].relations[1], Relation::lt);
  EXPECT_EQ(f.claims[0].statement, "0 <= x * eps < x + 1");
  EXPECT_EQ(f.claims[1].kind, ClaimKind::sup);
  EXPECT_EQ(f.claims[1].constant, GiNaC::numeric(368, 1000));
  EXPECT_EQ(f.claims[1].constant_unit, GiNaC::numeric(1, 1000));
}

TEST(ClaimFile, GreaterChainsAreReversed) {
  const ClaimFile f = parse_claim_file(R"toml([variables]
x = { domain = "[0, 1]" }
[[claim]]
id = "g"
source = "s"
inequality = "x + 1 > x >= 0"
)toml",
                                       "g.toml");
  EXPECT_EQ(f.claims[0].statement, "0 <= x < x + 1");
}

struct Bad {
  std::string edit_from, edit_to;
  std::string expect;
  int line;
};

class ClaimFileBad : public ::testing::TestWithParam<Bad> {};

TEST_P(ClaimFileBad, IsRefusedWithFileAndLine) {
  std::string text = kGood;
  const Bad& b = GetParam();
  const auto at = text.find(b.edit_from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, b.edit_from.size(), b.edit_to);
  try {
    parse_claim_file(text, "bad.toml");
    FAIL() << "accepted: " << text;
  } catch (const ClaimFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.toml:" + std::to_string(b.line) + ":"));
    EXPECT_THAT(e.what(), HasSubstr(b.expect));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Refusals, ClaimFileBad,
    ::testing::Values(Bad{"x*eps < x", "x*eps < z", "unknown symbol 'z'", 9},
                      Bad{"\"(0, inf)\"", "\"(2, 1)\"", "is empty", 2},
                      Bad{"\"(0, inf)\"", "\"[1, 1)\"", "is empty", 2},
                      Bad{"\"(0, inf)\"", "\"(0; inf)\"", "malformed", 2},
                      Bad{"\"(0, inf)\"", "\"[0, inf]\"", "infinite end is open", 2},
                      Bad{"\"[1, 10]\"", "\"[1/3, 2/3]\"", "holds no integer", 3},
                      Bad{"x*eps < x", "gamma(x) < x", "not one of the grammar", 9},
                      Bad{"x*eps < x", "x*eps = x", "'=' alone", 9},
                      Bad{"x*eps < x", "x*eps > x", "mixes < and >", 9},
                      Bad{"x*eps < x", "x*0.5 < x", "is not exact", 9},
                      Bad{"\"1/10\"", "0.1", "not exact", 5},
                      Bad{"source = \"(4)\"", "source = \"(4)\"\nwhat = 1", "unknown key", 13},
                      Bad{"constant = \"0.368\"", "", "needs its printed constant", 10},
                      Bad{"id = \"c\"", "id = \"a.b\"", "used twice", 11},
                      Bad{"eps = ", "x = ", "declared twice", 2},
                      Bad{"[parameters]", "[parameter]", "unknown key", 4}));

TEST(ClaimFile, DeepNestingIsRefused) {
  try {
    parse_claim_file("variables = { x = { domain = { a = { b = 1 } } } }\n", "deep.toml");
    FAIL();
  } catch (const ClaimFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("deep.toml:1:"));
    EXPECT_THAT(e.what(), HasSubstr("nested deeper"));
  }
}

TEST(ClaimFile, OversizedFileIsRefused) {
  const std::string big(kMaxClaimFileBytes + 1, ' ');
  EXPECT_THROW(parse_claim_file(big, "big.toml"), ClaimFileError);
}

}  // namespace
}  // namespace ppfxt::claim_files
