// Tests of studies/settle.hpp in-process: the typed SettleResult carries every bound with the
// 17 digits `settle` prints, settle_json() writes exactly those values, and bad input and a
// required precondition that fails come out as InputError naming the parameter.
#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "studies/settle.hpp"

namespace ppfxt::studies {
namespace {

/// The first parameter set of tests/app/data/settle_reference.inc: p + q = 2, a = 2, naturals.
SettleOptions lemma2_set() {
  SettleOptions o;
  o.input.p = exact_number({3, 5});
  o.input.q = exact_number({7, 5});
  o.input.mu1 = exact_number({1, 1});
  o.input.mu2 = exact_number({1, 1});
  o.input.mu3 = exact_number({1, 10});
  o.input.tau = exact_number({1, 2});
  return o;
}

/// A printed value reads back to its nearest double (17 significant digits round-trip).
void expect_digits_are_the_double(const SettleValue& v, const char* what) {
  ASSERT_TRUE(v.in_double_range) << what;
  EXPECT_EQ(std::strtod(v.digits.c_str(), nullptr), v.nearest) << what << " " << v.digits;
}

TEST(SettleStudy, EveryBoundCarriesItsPrintedDigits) {
  const SettleResult r = settle(lemma2_set());
  expect_digits_are_the_double(r.T1, "T1");
  expect_digits_are_the_double(r.T2, "T2");
  ASSERT_TRUE(r.lemma2 && r.lemma3 && r.lemma4);
  expect_digits_are_the_double(*r.lemma2, "lemma2");
  expect_digits_are_the_double(r.lemma3->bound, "lemma3");
  EXPECT_EQ(r.lemma3->a, 2);  // a = (q - p)/(1 - p) = (4/5)/(2/5)
  expect_digits_are_the_double(*r.lemma4, "lemma4");
  expect_digits_are_the_double(r.lemma4_tight, "lemma4_tight");
  expect_digits_are_the_double(r.residual_V, "residual_V");
  expect_digits_are_the_double(r.T_exact, "T_exact");
  EXPECT_TRUE(r.lemma2_pre.holds && r.lemma3_pre.holds && r.lemma4_pre.holds);
  EXPECT_TRUE(r.below_T_exact.empty());
  EXPECT_FALSE(r.tightest.empty());
}

TEST(SettleStudy, JsonWritesTheResultsValues) {
  const SettleResult r = settle(lemma2_set());
  const nlohmann::json j = settle_json(r);
  EXPECT_EQ(j["T1"].get<double>(), r.T1.nearest);
  EXPECT_EQ(j["lemma3"]["a"].get<long>(), r.lemma3->a);
  EXPECT_EQ(j["lemma3"]["bound"].get<double>(), r.lemma3->bound.nearest);
  EXPECT_EQ(j["T_exact"].get<double>(), r.T_exact.nearest);
  EXPECT_EQ(j["tightest"].get<std::string>(), r.tightest);
  EXPECT_EQ(j["V0"].get<std::string>(), "infinity");
  EXPECT_EQ(j["parameters"]["mu3"].get<double>(), 0.1);
}

TEST(SettleStudy, AFailedPreconditionLeavesTheBoundEmptyAndSaysWhy) {
  SettleOptions o = lemma2_set();
  o.input.q = exact_number({5, 3});  // p + q = 34/15, a = 8/3
  const SettleResult r = settle(o);
  EXPECT_FALSE(r.lemma2.has_value());
  EXPECT_FALSE(r.lemma3.has_value());
  EXPECT_NE(r.lemma2_pre.failure.find("p + q = 34/15"), std::string::npos) << r.lemma2_pre.failure;
  EXPECT_NE(r.lemma3_pre.failure.find("8/3 is not an integer"), std::string::npos)
      << r.lemma3_pre.failure;
  const nlohmann::json j = settle_json(r);
  EXPECT_TRUE(j["lemma2"].is_null());
  EXPECT_TRUE(j["lemma3"].is_null());
}

TEST(SettleStudy, AValueBeyondTheDoubleRangeIsWrittenAsItsDigits) {
  SettleOptions o = lemma2_set();
  o.input.p = exact_number({1, 2});
  o.input.q = exact_number({3, 2});
  o.input.mu1 = double_number(1e-300);
  o.input.tau = double_number(1e-15);
  // T2 = 1/(1e-15 1e-300 (1/2)) + 1/(1e-15 (1/2)) = 2e315 + 2e15: beyond the double range.
  const SettleResult r = settle(o);
  EXPECT_FALSE(r.T2.in_double_range);
  // 1e-300 as a double is not the rational 1e-300 the command line reads ("2e+315" there).
  EXPECT_EQ(r.T2.digits.substr(r.T2.digits.size() - 5), "e+315") << r.T2.digits;
  EXPECT_EQ(settle_json(r)["T2"].get<std::string>(), r.T2.digits);
  ASSERT_TRUE(r.lemma2.has_value());
  EXPECT_TRUE(settle_json(r)["lemma2"].is_number());
}

TEST(SettleStudy, BadInputAndRequiredPreconditionsNameTheParameter) {
  SettleOptions o = lemma2_set();
  o.input.p = exact_number({1, 1});
  try {
    settle(o);
    FAIL() << "p = 1 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.parameter, "p");
    EXPECT_EQ(std::string(e.what()), "p must satisfy 0 < p < 1 per (3); got 1");
  }
  o = lemma2_set();
  o.input.q = exact_number({5, 3});
  o.require = {SettleLemma::kLemma4, SettleLemma::kLemma2};
  try {
    settle(o);
    FAIL() << "a failed required precondition accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.parameter, "require lemma2");
    EXPECT_EQ(std::string(e.what()).rfind("require lemma2: Lemma 2 needs p + q = 2", 0), 0u)
        << e.what();
  }
}

TEST(SettleStudy, LemmaNamesReadBack) {
  for (const SettleLemma l : {SettleLemma::kLemma2, SettleLemma::kLemma3, SettleLemma::kLemma4}) {
    EXPECT_EQ(settle_lemma(settle_lemma_name(l)), l);
  }
  EXPECT_FALSE(settle_lemma("lemma1").has_value());
}

}  // namespace
}  // namespace ppfxt::studies
