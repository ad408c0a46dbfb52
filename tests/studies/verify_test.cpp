// Tests of studies/verify.hpp: verify() returns the typed report (records, findings, run) that
// numeric/report writes, a shard run carries its campaign states, --only matching nothing is an
// InputError naming the option, certify() checks its budgets, and check_model() hands back a
// report whose records still point at their claims after it is moved.
#include "studies/verify.hpp"

#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "symbolic/model.hpp"

namespace ppfxt::studies {
namespace {

/// A fast sampled selection: Lemma 2's two claims at a small sample count.
VerifyOptions lemma2_options() {
  VerifyOptions o;
  o.only = "lemma2.*";
  o.samples = 200;
  o.threads = 1;
  o.version = "test";
  return o;
}

TEST(VerifyStudy, ReturnsTheRecordsTheirFindingsAndTheRun) {
  const numeric::Registry registry = verify_registry();
  const VerifyOptions o = lemma2_options();
  const numeric::VerifyReport report = verify(registry, o);
  ASSERT_EQ(report.records.size(), select_claims(registry, o.only).size());
  for (const auto& r : report.records) {
    EXPECT_EQ(r.spec->id.rfind("lemma2.", 0), 0u) << r.spec->id;
  }
  EXPECT_EQ(report.findings.size(), numeric::gather_findings(report.records).size());
  EXPECT_EQ(report.run.version, "test");
  EXPECT_EQ(report.run.seed, o.seed);
  EXPECT_EQ(report.run.samples, 200u);
  EXPECT_EQ(report.run.only, "lemma2.*");
  EXPECT_TRUE(report.run.shard_state.is_null());  // a whole run keeps no states
  EXPECT_GE(report.run.wall_seconds, 0);
  // The one serialiser: the report as a value and as its records and run give the same JSON.
  EXPECT_EQ(numeric::report_json(report), numeric::report_json(report.records, report.run));
}

TEST(VerifyStudy, AShardRunCarriesItsCampaignStates) {
  const numeric::Registry registry = verify_registry();
  VerifyOptions o = lemma2_options();
  o.shard = numeric::Shard{1, 3};
  const numeric::VerifyReport report = verify(registry, o);
  ASSERT_TRUE(report.run.shard_state.is_object());
  for (const auto& r : report.records) {
    EXPECT_TRUE(report.run.shard_state.contains(r.spec->id)) << r.spec->id;
  }
  EXPECT_EQ(report.run.shard.index, 1u);
  EXPECT_EQ(report.run.shard.count, 3u);
}

TEST(VerifyStudy, OnlyMatchingNoClaimNamesTheOption) {
  const numeric::Registry registry = verify_registry();
  VerifyOptions o = lemma2_options();
  o.only = "no.such.claim*";
  try {
    verify(registry, o);
    FAIL() << "an empty selection ran";
  } catch (const InputError& e) {
    EXPECT_EQ(e.parameter, "only");
    EXPECT_EQ(std::string(e.what()), "only: 'no.such.claim*' matches no claim id");
  }
}

TEST(CertifyStudy, BudgetsAndSelectionAreChecked) {
  const numeric::Registry registry = certify_registry();
  CertifyOptions o;
  o.max_seconds = -1;
  try {
    certify(registry, o);
    FAIL() << "a negative time budget accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.parameter, "max-seconds");
  }
  o.max_seconds = 0;
  o.only = "lemma2.*";
  try {
    certify(registry, o);
    FAIL() << "a selection without certificates ran";
  } catch (const InputError& e) {
    EXPECT_EQ(e.parameter, "only");
    EXPECT_NE(std::string(e.what()).find("remark1.t1_lt_t2.certified"), std::string::npos)
        << e.what();
  }
}

TEST(ModelCheckStudy, RecordsPointAtTheirClaimsAfterAMove) {
  const symbolic::Model m =
      symbolic::read_model_file(std::string(PPFXT_SOURCE_DIR) + "/models/exp_ubf29.toml");
  ModelCheck first = check_model(m, "test");
  const ModelCheck check = std::move(first);
  ASSERT_EQ(check.report.records.size(), check.specs.size());
  ASSERT_FALSE(check.specs.empty());
  for (std::size_t i = 0; i < check.specs.size(); ++i) {
    EXPECT_EQ(check.report.records[i].spec, &check.specs[i]);
  }
  EXPECT_EQ(check.report.run.only, "model.exp_ubf29");
  EXPECT_TRUE(check.all_hold);
}

}  // namespace
}  // namespace ppfxt::studies
