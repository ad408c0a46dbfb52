// Ratio (Lemma 4, (29)): reduced form, odd-ratio test, exact value, errors naming the constraint.
#include "lemmas/rational.hpp"

#include <gtest/gtest.h>

#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {
namespace {

TEST(Ratio, MakeReduces) {
  EXPECT_EQ(Ratio::make(6, 10), (Ratio{3, 5}));
  EXPECT_EQ(Ratio::make(7, 7), (Ratio{1, 1}));
  EXPECT_EQ(Ratio::make(3, 5).str(), "3/5");
}

TEST(Ratio, OddRatio) {
  EXPECT_TRUE(Ratio::make(1, 7).is_odd_ratio());
  EXPECT_TRUE(Ratio::make(5, 3).is_odd_ratio());
  EXPECT_FALSE(Ratio::make(1, 2).is_odd_ratio());
  EXPECT_FALSE(Ratio::make(2, 3).is_odd_ratio());
  EXPECT_TRUE(Ratio::make(6, 18).is_odd_ratio());  // reduces to 1/3
}

TEST(Ratio, ValueIsExactInMp50) {
  const mp50 v = Ratio::make(3, 5).value<mp50>();
  EXPECT_EQ(v * 5, mp50(3));
  EXPECT_EQ(Ratio::make(3, 5).value<double>(), 0.6);
}

TEST(Ratio, RejectsNonNaturals) {
  EXPECT_THROW(Ratio::make(1, 0), std::invalid_argument);
  EXPECT_THROW(Ratio::make(0, 3), std::invalid_argument);
  EXPECT_THROW(Ratio::make(-1, 3), std::invalid_argument);
  try {
    Ratio::make(3, -5);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("num > 0 and den > 0; got 3/-5"), std::string::npos);
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
