// numeric/engine/claim.hpp: the registry refuses claims without a test or with a duplicate id, runs
// the claims --only selects, and writes the docs/design.md section 7 fields.
#include "numeric/engine/claim.hpp"

#include <gtest/gtest.h>

namespace ppfxt::numeric {
namespace {

ClaimSpec spec(std::string id, Verdict v) {
  return {std::move(id), "Lemma 9", "statement", "tests/numeric/engine/claim_test.cpp:Claim.X",
          [v](const RunContext&) {
            ClaimResult r;
            r.verdict = v;
            r.samples = 3;
            return r;
          }};
}

TEST(Claim, RegistryRefusesDuplicatesAndMissingTests) {
  Registry r;
  r.add(spec("a.b", Verdict::holds));
  EXPECT_THROW(r.add(spec("a.b", Verdict::holds)), std::invalid_argument);
  ClaimSpec untested = spec("c.d", Verdict::holds);
  untested.test.clear();
  EXPECT_THROW(r.add(untested), std::invalid_argument);
  EXPECT_EQ(r.specs().size(), 1u);
}

TEST(Claim, RunSelectsByGlobAndRecordsVerdicts) {
  Registry r;
  r.add(spec("lemma8.x", Verdict::holds));
  r.add(spec("lemma7.y", Verdict::fails));
  const auto only8 = r.run(RunContext{}, "lemma8.*");
  ASSERT_EQ(only8.size(), 1u);
  EXPECT_EQ(only8[0].spec->id, "lemma8.x");
  const auto all = r.run(RunContext{});
  ASSERT_EQ(all.size(), 2u);
  const nlohmann::json j = to_json(all[1]);
  EXPECT_EQ(j["id"], "lemma7.y");
  EXPECT_EQ(j["verdict"], "fails");
  EXPECT_EQ(j["samples"], 3);
  for (const char* key : {"id", "source", "statement", "verdict", "samples", "worst", "witness",
                          "tight", "seconds"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

TEST(Claim, ACheckerThatDecidesNothingIsAnInternalError) {
  // No default verdict: a checker path that forgets to decide must not pass as `holds`.
  Registry r;
  r.add({"lemma9.forgetful", "Lemma 9", "statement", "tests/numeric/engine/claim_test.cpp:Claim.X",
         [](const RunContext&) {
           ClaimResult res;
           res.samples = 7;  // evidence gathered, verdict never set
           return res;
         }});
  EXPECT_THROW(r.run(RunContext{}), std::logic_error);
  EXPECT_THROW(Registry::run_one(r.specs().front(), RunContext{}), std::logic_error);
  EXPECT_FALSE(ClaimResult{}.verdict.has_value());
}

TEST(Claim, UndecidedIsAVerdictOfItsOwn) {
  Registry r;
  r.add(spec("lemma9.open", Verdict::undecided));
  const auto rec = r.run(RunContext{});
  ASSERT_EQ(rec.size(), 1u);
  EXPECT_EQ(to_json(rec[0])["verdict"], "undecided");
  EXPECT_EQ(verdict_name(Verdict::undecided), "undecided");
}

TEST(Claim, ShardOwnership) {
  const Shard s{1, 3};
  EXPECT_FALSE(s.owns(0));
  EXPECT_TRUE(s.owns(1));
  EXPECT_TRUE(s.owns(4));
  EXPECT_EQ(RunContext{}.samples_or(42), 42u);
  RunContext c;
  c.samples = 5;
  EXPECT_EQ(c.samples_or(42), 5u);
}

}  // namespace
}  // namespace ppfxt::numeric
