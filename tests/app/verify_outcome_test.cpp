// Tests of app/verify_outcome.hpp: --strict gives exit code 1 exactly when a claim fails.
#include "app/verify_outcome.hpp"

#include <gtest/gtest.h>

namespace ppfxt::app {
namespace {

using numeric::ClaimRecord;
using numeric::ClaimSpec;
using numeric::Verdict;

std::vector<ClaimRecord> records_with(std::initializer_list<Verdict> verdicts, const ClaimSpec& s) {
  std::vector<ClaimRecord> out;
  for (Verdict v : verdicts) {
    ClaimRecord r{&s, {}, 0};
    r.result.verdict = v;
    out.push_back(r);
  }
  return out;
}

TEST(VerifyOutcome, StrictFailsOnlyOnAFailsVerdict) {
  const ClaimSpec spec{"synthetic", "Lemma 1", "s", "t", nullptr};
  const auto clean =
      records_with({Verdict::holds, Verdict::certified, Verdict::misprint, Verdict::loose}, spec);
  const auto failing = records_with({Verdict::holds, Verdict::fails, Verdict::loose}, spec);
  EXPECT_EQ(verify_exit_code(clean, true), kDone);
  EXPECT_EQ(verify_exit_code(clean, false), kDone);
  EXPECT_EQ(verify_exit_code(failing, true), kStrictFailure);
  EXPECT_EQ(verify_exit_code(failing, false), kDone);
  EXPECT_EQ(verify_exit_code({}, true), kDone);
}

}  // namespace
}  // namespace ppfxt::app
