// Tests of app/exit_status.hpp: only a UsageError is bad input (exit 2); an invalid_argument or a
// logic_error thrown by a broken invariant inside ppfxt is an internal error (exit 3).
#include <stdexcept>

#include <gtest/gtest.h>

#include "app/exit_status.hpp"

namespace ppfxt::app {
namespace {

TEST(ExitStatus, OnlyAUsageErrorIsBadInput) {
  EXPECT_EQ(exit_code_of(UsageError("--p: must satisfy 0 < p < 1")), kBadInput);
  EXPECT_EQ(exit_code_of(std::invalid_argument("duplicate claim id lemma8.sqrt_bound")),
            kInternalError);
  EXPECT_EQ(exit_code_of(std::logic_error("checker decided nothing")), kInternalError);
  EXPECT_EQ(exit_code_of(std::runtime_error("quadrature did not converge")), kInternalError);
  EXPECT_EQ(exit_code_of(std::domain_error("outside the domain")), kInternalError);
}

}  // namespace
}  // namespace ppfxt::app
