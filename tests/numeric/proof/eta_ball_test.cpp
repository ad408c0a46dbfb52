// Tests of numeric/proof/eta_ball: at the points of tests/app/data/eta_digits.inc (mpmath at 100
// and 120 digits, tools/tabulate_eta_digits.py) every value is the tabulated correctly rounded
// decimal, digit for digit, among them z1 where its two barrier terms cancel to 1e-11 and
// 1e-16 of their size and at 1e-17 from the funnel's edge; an exact zero is "0"; a point outside
// the funnel, decided on the exact rationals, gives no values; fewer digits are asked and given.
#include "numeric/proof/eta_ball.hpp"

#include <gtest/gtest.h>

#include <array>
#include <boost/multiprecision/cpp_int.hpp>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace ppfxt::numeric {
namespace {

using boost::multiprecision::cpp_int;
using boost::multiprecision::cpp_rational;

struct EtaCase {
  const char* label;
  std::vector<std::string> args;
  std::array<const char*, 7> values;
};

const std::vector<EtaCase> kCases{
#include "tests/app/data/eta_digits.inc"
};

/// A fraction "n/d" or a decimal "-1.25e-3", exactly (the test's own reading of the table).
cpp_rational exact(const std::string& text) {
  if (const auto slash = text.find('/'); slash != std::string::npos) {
    return cpp_rational(cpp_int(text.substr(0, slash)), cpp_int(text.substr(slash + 1)));
  }
  std::string mantissa = text;
  long exponent = 0;
  if (const auto e = text.find_first_of("eE"); e != std::string::npos) {
    mantissa = text.substr(0, e);
    exponent = std::stol(text.substr(e + 1));
  }
  const bool negative = !mantissa.empty() && mantissa[0] == '-';
  if (negative) mantissa.erase(0, 1);
  if (const auto dot = mantissa.find('.'); dot != std::string::npos) {
    exponent -= static_cast<long>(mantissa.size() - dot - 1);
    mantissa.erase(dot, 1);
  }
  const auto first = mantissa.find_first_not_of('0');
  cpp_rational r = first == std::string::npos ? cpp_int(0) : cpp_int(mantissa.substr(first));
  for (; exponent > 0; --exponent) r *= 10;
  for (; exponent < 0; ++exponent) r /= 10;
  return negative ? cpp_rational(-r) : r;
}

ExactInput input(const std::string& text) { return ExactInput{exact(text), 0}; }

EtaInputs inputs(const EtaCase& c) {
  std::map<std::string, std::string> a;
  for (std::size_t i = 0; i + 1 < c.args.size(); i += 2) a[c.args[i]] = c.args[i + 1];
  EtaInputs in;
  const std::string u = a["--ubf"], pf = a["--pf"];
  in.ubf = u == "29"   ? lemmas::UbfVariant::ubf29
           : u == "30" ? lemmas::UbfVariant::ubf30
                       : lemmas::UbfVariant::ppc;
  in.pf = pf == "exp"    ? lemmas::PfVariant::exp
          : pf == "sech" ? lemmas::PfVariant::sech
          : pf == "csch" ? lemmas::PfVariant::csch
                         : lemmas::PfVariant::coth;
  const auto get = [&](const char* flag) { return input(a.count(flag) ? a[flag] : "1"); };
  auto& p = in.pf_params;
  p = {get("--e0"), get("--delta-l"), get("--delta-u"), get("--einf-l"), get("--einf-u"),
       get("--Ts"), get("--a-l"),     get("--b-l"),     get("--a-u"),    get("--b-u")};
  in.ubf_params = {get("--c1"), get("--c2"), get("--m"), get("--n")};
  in.t = get("--t");
  in.e1 = get("--e1");
  return in;
}

const EtaCase& by_label(const std::string& label) {
  for (const EtaCase& c : kCases)
    if (c.label == label) return c;
  throw std::invalid_argument("no case " + label);
}

TEST(EtaBall, EveryValueIsTheCorrectlyRoundedDecimalOfMpmath) {
  ASSERT_GE(kCases.size(), 4u);
  for (const EtaCase& c : kCases) {
    const EtaBallResult r = eta_ball(inputs(c), 17);
    ASSERT_EQ(r.status, EtaBallStatus::ok) << c.label;
    for (std::size_t i = 0; i < r.values.size(); ++i) {
      EXPECT_EQ(r.values[i].text, c.values[i]) << c.label << " " << kEtaValueNames[i];
      EXPECT_EQ(r.values[i].digits, 17) << c.label << " " << kEtaValueNames[i];
    }
  }
}

TEST(EtaBall, TheCancellingPointsOfTheIssueAreRight) {
  // Before: the double kernel printed 1.5716761225803566e-11 (5 digits right), -0 for 1.57e-16
  // and 230.476 for 266.88.
  std::map<std::string, std::string> z1;
  for (const EtaCase& c : kCases) z1[c.label] = eta_ball(inputs(c), 17).values[0].text;
  EXPECT_EQ(z1["cancel_1e-12"], "1.5716824633909691e-11");
  EXPECT_EQ(z1["cancel_1e-17"], "1.5716824633909691e-16");
  EXPECT_EQ(z1["upper_edge_1e-17"], "266.88008403359944");
}

TEST(EtaBall, AnExactZeroIsZeroAndFewerDigitsAreGivenWhenAsked) {
  EtaInputs in = inputs(by_label("cancel_1e-12"));  // t = Ts: K = -+0.03 exactly
  in.e1 = input("0");                               // s_l = s_u: z1 = 0 exactly
  const EtaBallResult r = eta_ball(in, 17);
  ASSERT_EQ(r.status, EtaBallStatus::ok);
  EXPECT_EQ(r.values[0].text, "0");
  EXPECT_TRUE(r.values[0].exact_zero);
  EXPECT_EQ(r.values[5].text, "0");  // dK_l/dt
  const EtaBallResult five = eta_ball(inputs(by_label("cancel_1e-12")), 5);
  EXPECT_EQ(five.values[0].text, "1.5717e-11");
  EXPECT_EQ(five.values[0].digits, 5);
}

TEST(EtaBall, OutsideTheFunnelOnTheExactValuesGivesNoValues) {
  EtaInputs in = inputs(by_label("upper_edge_1e-17"));  // t = 0: K_u(0) = e0 + Delta_bar = -0.1943
  in.e1 = input("-0.1943");
  EXPECT_EQ(eta_ball(in, 17).status, EtaBallStatus::outside_funnel);
  in.e1 = input("-0.19430000000000000000000000000000000000001");
  EXPECT_EQ(eta_ball(in, 17).status, EtaBallStatus::ok);
  EXPECT_THROW(eta_ball(in, 0), std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::numeric
