// Tests of app/verify_outcome.hpp: --strict gives exit code 1 exactly when a claim fails,
// --strict-undecided also when a proof did not finish.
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
  const auto open = records_with({Verdict::certified, Verdict::undecided}, spec);
  const Strictness none{}, strict{true, false}, strict_undecided{false, true};
  EXPECT_EQ(verify_exit_code(clean, strict), kDone);
  EXPECT_EQ(verify_exit_code(clean, strict_undecided), kDone);
  EXPECT_EQ(verify_exit_code(clean, none), kDone);
  EXPECT_EQ(verify_exit_code(failing, strict), kStrictFailure);
  EXPECT_EQ(verify_exit_code(failing, strict_undecided), kStrictFailure);
  EXPECT_EQ(verify_exit_code(failing, none), kDone);
  EXPECT_EQ(verify_exit_code({}, strict), kDone);
  // An unfinished proof is not a failure, unless asked for.
  EXPECT_EQ(verify_exit_code(open, strict), kDone);
  EXPECT_EQ(verify_exit_code(open, strict_undecided), kStrictFailure);
}

TEST(VerifyOutcome, ARecordWithoutAVerdictIsAnInternalError) {
  const ClaimSpec spec{"synthetic.undecided_checker", "Lemma 1", "s", "t", nullptr};
  const ClaimRecord r{&spec, {}, 0};
  EXPECT_THROW(r.verdict(), std::logic_error);
  EXPECT_THROW(verify_exit_code({r}, Strictness{true, false}), std::logic_error);
}

}  // namespace
}  // namespace ppfxt::app
