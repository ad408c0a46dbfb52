// Tests of app/cli.cpp: the exact number parser (fractions, decimals, irrational forms) and the
// 17-digit JSON output.
#include "app/cli.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

#include <gtest/gtest.h>

namespace ppfxt::app {
namespace {

using lemmas::Ratio;

TEST(ParseNumber, FractionsAndDecimalsAreExact) {
  EXPECT_EQ(parse_number("p", "3/5").exact, (Ratio{3, 5}));
  EXPECT_EQ(parse_number("p", "0.6").exact, (Ratio{3, 5}));
  EXPECT_EQ(parse_number("p", "6e-1").exact, (Ratio{3, 5}));
  EXPECT_EQ(parse_number("p", " 6/10 ").exact, (Ratio{3, 5}));
  EXPECT_EQ(parse_number("q", "1.4").exact, (Ratio{7, 5}));
  // leading zeros are decimal, not an octal prefix
  EXPECT_EQ(parse_number("tau", "0.08").exact, (Ratio{2, 25}));
  EXPECT_EQ(parse_number("tau", "09/010").exact, (Ratio{9, 10}));
  EXPECT_EQ(parse_number("q", "5/3").value, 5.0 / 3.0);
  EXPECT_FALSE(parse_number("p", "3/5").irrational);
}

TEST(ParseNumber, SignIsKeptApart) {
  const Number n = parse_number("mu1", "-3/5");
  EXPECT_TRUE(n.negative);
  EXPECT_EQ(n.value, -0.6);
  EXPECT_EQ(n.exact, (Ratio{3, 5}));
  EXPECT_FALSE(parse_number("mu1", "-0").negative);
  EXPECT_FALSE(parse_number("mu1", "0").exact.has_value());  // a Ratio is positive
}

TEST(ParseNumber, TooManyDigitsForARatioStillGivesTheValue) {
  const Number n = parse_number("p", "0.12345678901234567890123");
  EXPECT_FALSE(n.exact.has_value());
  EXPECT_FALSE(n.irrational);
  EXPECT_DOUBLE_EQ(n.value, 0.12345678901234567890123);
}

TEST(ParseNumber, IrrationalFormsAreNotExact) {
  const Number r = parse_number("p", "sqrt(2)/2");
  EXPECT_TRUE(r.irrational);
  EXPECT_FALSE(r.exact.has_value());
  EXPECT_EQ(r.value, std::numbers::sqrt2 / 2);  // correctly rounded from 50 digits
  EXPECT_EQ(parse_number("p", "pi/4").value, std::numbers::pi / 4);
  EXPECT_EQ(parse_number("q", "e").value, std::numbers::e);
  EXPECT_EQ(parse_number("q", "2*pi").value, 2 * std::numbers::pi);
  EXPECT_EQ(parse_number("q", "1/2*sqrt(3)").value, std::numbers::sqrt3 / 2);
  EXPECT_EQ(parse_number("q", "sqrt(3)*0.5").value, std::numbers::sqrt3 / 2);
  EXPECT_EQ(parse_number("p", "-pi/4").value, -std::numbers::pi / 4);
  EXPECT_TRUE(parse_number("p", "-pi/4").negative);
  EXPECT_TRUE(parse_number("p", "sqrt(1/2)").irrational);
}

TEST(ParseNumber, SquareRootOfASquareIsExact) {
  const Number n = parse_number("q", "sqrt(9/4)");
  EXPECT_FALSE(n.irrational);
  EXPECT_EQ(n.exact, (Ratio{3, 2}));
  EXPECT_EQ(parse_number("p", "sqrt(4)/4").exact, (Ratio{1, 2}));
}

TEST(ParseNumber, TextIsRejectedNamingTheParameter) {
  for (const char* bad : {"", "abc", "0.6x", "3/", "/5", "1..2", "sqrt(2", "sqrt(-2)", "pi/3/4",
                          "pie", "2pi", "1e999", "--3", "inf", "nan"}) {
    try {
      parse_number("tau", bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("--tau"), std::string::npos) << e.what();
    }
  }
}

TEST(ParseNumber, ZeroDenominatorIsRejected) {
  EXPECT_THROW(parse_number("p", "3/0"), UsageError);
  EXPECT_THROW(parse_number("p", "pi/0"), UsageError);
}

TEST(ParseCount, DigitsAndExponentsInRange) {
  EXPECT_EQ(parse_count("samples", "20000", 1, 100000, "samples"), 20000u);
  EXPECT_EQ(parse_count("samples", "2e4", 1, 100000, "samples"), 20000u);
  EXPECT_EQ(parse_count("samples", " 7 ", 1, 100000, "samples"), 7u);
  EXPECT_EQ(parse_count("seed", "18446744073709551615", 0, UINT64_MAX, "seed"), UINT64_MAX);
  EXPECT_EQ(parse_count("seed", "0", 0, UINT64_MAX, "seed"), 0u);
  EXPECT_EQ(parse_count("seed", "0e999", 0, UINT64_MAX, "seed"), 0u);
}

TEST(ParseCount, SignsFractionsAndOutOfRangeAreRefusedNamingFlagAndRange) {
  // -1 used to wrap to 2^64 - 1 and 0 to mean "the default".
  for (const char* bad : {"-1", "0", "-0", "+-1", "1.5", "1e-3", "abc", "0x10", "", " ", "1e",
                          "100001", "1e6", "1e999", "18446744073709551616"}) {
    try {
      parse_count("samples", bad, 1, 100000, "samples per claim");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("--samples: '"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("1..100000 (samples per claim)"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(parse_count("seed", "18446744073709551616", 0, UINT64_MAX, "seed"), UsageError);
  EXPECT_THROW(parse_count("seed", "-1", 0, UINT64_MAX, "seed"), UsageError);
}

TEST(DumpJson, SeventeenSignificantDigits) {
  EXPECT_EQ(dump_json(nlohmann::json{{"x", 0.6}}, -1), R"({"x":0.59999999999999998})");
  EXPECT_EQ(nlohmann::json::parse(dump_json(nlohmann::json{{"x", 1.0 / 3}}))["x"].get<double>(),
            1.0 / 3);
}

}  // namespace
}  // namespace ppfxt::app
