// SettlingParams (3)-(4): validate() names the parameter and the paper's constraint; convert()
// from double to mp50 is exact.
#include "lemmas/settling_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {
namespace {

const SettlingParams<double> kOk{0.6, 5.0 / 3.0, 2.0, 3.0, 0.1, 0.5};

template <class F>
std::string message_with(F change) {
  SettlingParams<double> s = kOk;
  change(s);
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no throw";
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(SettlingParams, ValidAcceptsTheLemmaDomainIncludingMu3Zero) {
  EXPECT_NO_THROW(validate(kOk));
  SettlingParams<double> s = kOk;
  s.mu3 = 0;
  EXPECT_NO_THROW(validate(s));
}

TEST(SettlingParams, ValidateNamesTheParameterAndConstraint) {
  EXPECT_TRUE(starts_with(message_with([](auto& s) { s.p = 1.0; }),
                          "p must satisfy 0 < p < 1 per (3); got 1"));
  EXPECT_TRUE(starts_with(message_with([](auto& s) { s.p = 0.0; }), "p must satisfy"));
  EXPECT_TRUE(
      starts_with(message_with([](auto& s) { s.q = 1.0; }), "q must satisfy q > 1 per (3)"));
  EXPECT_TRUE(
      starts_with(message_with([](auto& s) { s.mu1 = 0.0; }), "mu1 must satisfy mu1 > 0 per (3)"));
  EXPECT_TRUE(
      starts_with(message_with([](auto& s) { s.mu2 = -1.0; }), "mu2 must satisfy mu2 > 0 per (3)"));
  EXPECT_TRUE(starts_with(message_with([](auto& s) { s.mu3 = -1e-9; }),
                          "mu3 must satisfy 0 <= mu3 < inf per (3)"));
  EXPECT_TRUE(starts_with(message_with([](auto& s) { s.tau = 1.0; }),
                          "tau must satisfy 0 < tau < 1 per (4)"));
  EXPECT_TRUE(starts_with(message_with([](auto& s) { s.tau = std::nan(""); }), "tau must"));
  EXPECT_TRUE(starts_with(message_with([](auto& s) { s.q = std::nan(""); }), "q must"));
}

TEST(SettlingParams, ConvertToMp50IsExact) {
  const auto m = convert<mp50>(kOk);
  EXPECT_EQ(static_cast<double>(m.q), kOk.q);
  EXPECT_EQ(m.q, mp50(kOk.q));
  EXPECT_NE(m.q, mp50(5) / 3);  // the double 5/3, not the rational
  EXPECT_EQ(static_cast<double>(m.mu3), 0.1);
}

}  // namespace
}  // namespace ppfxt::lemmas
