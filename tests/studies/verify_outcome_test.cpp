// Tests of studies/verify.hpp strict_failure (exit code 1 of verify and certify): --strict fails
// exactly when a claim fails, --strict-undecided also when a proof did not finish.
#include "studies/verify.hpp"

#include <gtest/gtest.h>

namespace ppfxt::studies {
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
  EXPECT_FALSE(strict_failure(clean, strict));
  EXPECT_FALSE(strict_failure(clean, strict_undecided));
  EXPECT_FALSE(strict_failure(clean, none));
  EXPECT_TRUE(strict_failure(failing, strict));
  EXPECT_TRUE(strict_failure(failing, strict_undecided));
  EXPECT_FALSE(strict_failure(failing, none));
  EXPECT_FALSE(strict_failure({}, strict));
  // An unfinished proof is not a failure, unless asked for.
  EXPECT_FALSE(strict_failure(open, strict));
  EXPECT_TRUE(strict_failure(open, strict_undecided));
}

TEST(VerifyOutcome, ARecordWithoutAVerdictIsAnInternalError) {
  const ClaimSpec spec{"synthetic.undecided_checker", "Lemma 1", "s", "t", nullptr};
  const ClaimRecord r{&spec, {}, 0};
  EXPECT_THROW(r.verdict(), std::logic_error);
  EXPECT_THROW(strict_failure({r}, Strictness{true, false}), std::logic_error);
}

}  // namespace
}  // namespace ppfxt::studies
