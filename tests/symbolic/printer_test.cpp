// symbolic/printer.hpp: golden output of the CSE printer on small expressions.
#include "symbolic/printer.hpp"

#include <gtest/gtest.h>

namespace ppfxt::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::pow;

struct Fixture {
  GiNaC::realsymbol x{"x"}, y{"y"}, m{"m"};
  CsePrinter printer{{{"x", "x"}, {"y", "p->y"}, {"m", "m"}}, ""};
};

TEST(Printer, Literals) {
  EXPECT_EQ(c_double_literal(2), "2.0");
  EXPECT_EQ(c_double_literal(0.1), "0.10000000000000001");
  EXPECT_EQ(c_double_literal(-1.0 / 3), "-0.33333333333333331");
  EXPECT_EQ(c_double_literal(1e-20), "9.9999999999999995e-21");
}

TEST(Printer, SharedSubexpressionIsComputedOnce) {
  Fixture f;
  const ex e = GiNaC::exp(f.x * f.y);
  f.printer.add_output("a", e + 1);
  f.printer.add_output("b", 2 * e);
  EXPECT_EQ(f.printer.str(""),
            "const double v0 = p->y * x;\n"
            "const double v1 = exp(v0);\n"
            "const double v2 = v1 + 1.0;\n"
            "const double v3 = v1 * 2.0;\n"
            "a = v2;\n"
            "b = v3;\n");
}

TEST(Printer, LongDoubleFlavourTypesTemporariesAndSuffixesFunctions) {
  GiNaC::realsymbol x{"x"}, y{"y"};
  CsePrinter p{{{"x", "((long double)x)"}, {"y", "y"}}, "", "long double", "l"};
  p.add_output("a", GiNaC::exp(x) * pow(x, y) + GiNaC::sqrt(y));
  EXPECT_EQ(p.str(""),
            "const long double v0 = powl(((long double)x), y);\n"
            "const long double v1 = expl(((long double)x));\n"
            "const long double v2 = v0 * v1;\n"
            "const long double v3 = sqrtl(y);\n"
            "const long double v4 = v2 + v3;\n"
            "a = v4;\n");
}

TEST(Printer, PowersDivisionAndSubtraction) {
  Fixture f;
  f.printer.add_output("a", pow(f.x, 3) / pow(f.y, 2) - f.x);
  f.printer.add_output("b", pow(f.x, GiNaC::numeric(1, 2)) + pow(f.x, -1));
  EXPECT_EQ(f.printer.str(""),
            "const double v0 = x * x * x;\n"
            "const double v1 = p->y * p->y;\n"
            "const double v2 = v0 / v1;\n"
            "const double v3 = v2 - x;\n"
            "const double v4 = 1.0 / x;\n"
            "const double v5 = sqrt(x);\n"
            "const double v6 = v4 + v5;\n"
            "a = v3;\n"
            "b = v6;\n");
}

TEST(Printer, SymbolicExponentSharesPow) {
  // x^(-m) and x^(-m-1) share pow(x, -m): the second is pow(x, -m) / x.
  Fixture f;
  CsePrinter p{{{"x", "x"}, {"m", "m"}}, "std::"};
  p.add_output("z", pow(f.x, -f.m));
  p.add_output("d", pow(f.x, -f.m - 1));
  EXPECT_EQ(p.str("  "),
            "  const double v0 = std::pow(x, (-m));\n"
            "  const double v1 = v0 / x;\n"
            "  z = v0;\n"
            "  d = v1;\n");
}

TEST(Printer, RepeatedDivisorIsInvertedOnce) {
  // x / y and y^-1 share one 1.0 / y; the single division by x stays a division.
  Fixture f;
  f.printer.add_output("a", f.x / f.y);
  f.printer.add_output("b", pow(f.y, -1) + GiNaC::exp(f.x) / f.y);
  f.printer.add_output("c", f.y / f.x);
  EXPECT_EQ(f.printer.str(""),
            "const double v0 = 1.0 / p->y;\n"
            "const double v1 = x * v0;\n"
            "const double v2 = exp(x);\n"
            "const double v3 = v2 * v0;\n"
            "const double v4 = v3 + v0;\n"
            "const double v5 = p->y / x;\n"
            "a = v1;\n"
            "b = v4;\n"
            "c = v5;\n");
}

TEST(Printer, ConstantTimesProductSharesTheProduct) {
  // 2 x y reuses the x y of the first output.
  Fixture f;
  f.printer.add_output("a", GiNaC::exp(f.x * f.y));
  f.printer.add_output("b", GiNaC::exp(2 * f.x * f.y));
  EXPECT_EQ(f.printer.str(""),
            "const double v0 = p->y * x;\n"
            "const double v1 = exp(v0);\n"
            "const double v2 = v0 * 2.0;\n"
            "const double v3 = exp(v2);\n"
            "a = v1;\n"
            "b = v3;\n");
}

TEST(Printer, PowerOfSymbolicPowerIsOnePow) {
  // y / x^m is y * pow(x, -m): no division.
  Fixture f;
  f.printer.add_output("a", f.y / pow(f.x, f.m));
  EXPECT_EQ(f.printer.str(""),
            "const double v0 = pow(x, (-m));\n"
            "const double v1 = v0 * p->y;\n"
            "a = v1;\n");
}

TEST(Printer, OuterFactorMultipliesTheSharedRest) {
  // With y outer, y m exp(x) / x is y times the m exp(x) / x of the first output.
  Fixture f;
  f.printer.set_outer_factors({"y"});
  f.printer.add_output("a", f.m * GiNaC::exp(f.x) / f.x);
  f.printer.add_output("b", f.y * f.m * GiNaC::exp(f.x) / f.x);
  EXPECT_EQ(f.printer.str(""),
            "const double v0 = exp(x);\n"
            "const double v1 = v0 * m;\n"
            "const double v2 = v1 / x;\n"
            "const double v3 = v2 * p->y;\n"
            "a = v2;\n"
            "b = v3;\n");
  EXPECT_THROW(f.printer.set_outer_factors({"w"}), std::invalid_argument);
}

TEST(Printer, RejectsUnmappedSymbolAndUnsupportedFunction) {
  Fixture f;
  GiNaC::realsymbol w{"w"};
  EXPECT_THROW(f.printer.add_output("a", w + 1), std::invalid_argument);
  EXPECT_THROW(f.printer.add_output("a", GiNaC::sin(f.x)), std::invalid_argument);
}

TEST(Printer, OrderDoesNotDependOnConstructionOrder) {
  // The same sum built in two orders prints the same.
  GiNaC::realsymbol a{"a"}, b{"b"}, c{"c"};
  const std::map<std::string, std::string> names{{"a", "a"}, {"b", "b"}, {"c", "c"}};
  CsePrinter p1{names, ""}, p2{names, ""};
  p1.add_output("r", GiNaC::exp(a) * b + c * a);
  p2.add_output("r", a * c + b * GiNaC::exp(a));
  EXPECT_EQ(p1.str(""), p2.str(""));
}

}  // namespace
}  // namespace ppfxt::symbolic

namespace ppfxt::symbolic {
namespace {
TEST(Printer, SignsAreCanonical) {
  // a - b and -(b - a) are one value: they print identically whatever GiNaC's term order.
  GiNaC::realsymbol a{"a"}, b{"b"};
  const std::map<std::string, std::string> names{{"a", "a"}, {"b", "b"}};
  CsePrinter p1{names, ""}, p2{names, ""};
  p1.add_output("r", GiNaC::exp(a) * (a - b));
  p2.add_output("r", -GiNaC::exp(a) * GiNaC::ex(GiNaC::mul(GiNaC::ex(b - a), GiNaC::ex(1))));
  EXPECT_EQ(p1.str(""), p2.str(""));
}
}  // namespace
}  // namespace ppfxt::symbolic
