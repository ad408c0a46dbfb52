// numeric/claims/all_claims.cpp: the six sampled inequality claims of Section II.C, registered in
// the paper's order (numeric/claims/all_claims.hpp, register_inequality_claims).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "numeric/claims/all_claims.hpp"

namespace {

using namespace ppfxt::numeric;

TEST(Registry, RegistersTheSixClaims) {
  Registry reg;
  register_inequality_claims(reg);
  std::vector<std::string> ids;
  for (const auto& s : reg.specs()) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"lemma5.young", "lemma6.power_sum_lower",
                                           "lemma6.power_sum_upper", "lemma7.bound",
                                           "lemma8.sqrt_bound", "lemma8.atan_bound"}));
}

}  // namespace
