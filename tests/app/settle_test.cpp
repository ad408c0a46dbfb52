// Tests of `ppfxt settle` (app/cmd_settle.cpp over studies/settle.hpp), running the real
// executable: known values tabulated with mpmath at 50 digits (tests/app/data/
// settle_reference.inc, made by tests/app/make_settle_reference.py), pure 17-digit JSON, the
// exact preconditions of Lemmas 2-4, --require, and every kind of bad input (exit 2, the
// parameter and the paper's constraint named, nothing written).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <limits>
#include <optional>
#include <regex>

#include <fmt/core.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "studies/settle.hpp"
#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

using namespace exe_test;  // tests/app/run_exe.hpp
using namespace studies;   // the settling bounds (studies/settle.hpp)

constexpr double kNull = std::numeric_limits<double>::quiet_NaN();

struct Reference {
  const char *label, *p, *q, *mu1, *mu2, *mu3, *tau, *V0;
  double T1, T2, lemma2;
  long lemma3_a;
  double lemma3, lemma4, lemma4_tight, residual_V, T_exact;
};

const Reference kReference[] = {
#include "tests/app/data/settle_reference.inc"
};

/// Closed forms (Gamma, pow, atan, I_a) in double: the rounding of p, q, mu3 ("0.1") and a few
/// ulps of each elementary function, amplified by the condition of the formula (< 1e3 for the
/// cases tabulated).
constexpr double kClosedFormRelTol = 1e-13;
/// Quadratures (Lemma 4, the tight bound, T_exact): T_exact is specified to 1e-10 relative
/// (numeric/proof/settling_truth.hpp); the Lemma 4 quadratures are tighter. Ten times that.
constexpr double kQuadratureRelTol = 1e-9;

std::vector<std::string> settle_args(const Reference& r) {
  std::vector<std::string> a{"settle", "--p", r.p,     "--q", r.q,     "--mu1", r.mu1,
                             "--mu2",  r.mu2, "--mu3", r.mu3, "--tau", r.tau,   "--json"};
  if (*r.V0) {
    a.push_back("--V0");
    a.push_back(r.V0);
  }
  return a;
}

void expect_value(const nlohmann::json& j, double expected, double tol, const std::string& what) {
  if (std::isnan(expected)) {
    EXPECT_TRUE(j.is_null()) << what << " should be null, is " << j;
    return;
  }
  ASSERT_TRUE(j.is_number()) << what << " = " << j;
  EXPECT_NEAR(j.get<double>(), expected, tol * std::abs(expected)) << what;
}

TEST(Settle, KnownValuesFromMpmath) {
  for (const auto& r : kReference) {
    SCOPED_TRACE(r.label);
    TempDir dir;
    const auto res = run_ppfxt(settle_args(r), dir.path);
    ASSERT_EQ(res.exit_code, 0) << res.err;
    const auto j = nlohmann::json::parse(res.out);
    expect_value(j["T1"], r.T1, kClosedFormRelTol, "T1");
    expect_value(j["T2"], r.T2, kClosedFormRelTol, "T2");
    expect_value(j["residual_V"], r.residual_V, kClosedFormRelTol, "residual_V");
    expect_value(j["lemma2"], r.lemma2, kClosedFormRelTol, "lemma2");
    if (r.lemma3_a == 0) {
      EXPECT_TRUE(j["lemma3"].is_null()) << j["lemma3"];
    } else {
      ASSERT_TRUE(j["lemma3"].is_object()) << j["lemma3"];
      EXPECT_EQ(j["lemma3"]["a"], r.lemma3_a);
      expect_value(j["lemma3"]["bound"], r.lemma3, kClosedFormRelTol, "lemma3");
    }
    expect_value(j["lemma4"], r.lemma4, kQuadratureRelTol, "lemma4");
    expect_value(j["lemma4_tight"], r.lemma4_tight, kQuadratureRelTol, "lemma4_tight");
    expect_value(j["T_exact"], r.T_exact, kQuadratureRelTol, "T_exact");
  }
}

TEST(Settle, TightestIsTheSmallestValidBound) {
  for (const auto& r : kReference) {
    SCOPED_TRACE(r.label);
    TempDir dir;
    const auto j = nlohmann::json::parse(run_ppfxt(settle_args(r), dir.path).out);
    const std::string tightest = j["tightest"];
    const double t =
        tightest == "lemma3" ? j["lemma3"]["bound"].get<double>() : j[tightest].get<double>();
    EXPECT_GE(t, j["T_exact"].get<double>());
    for (const char* key : {"T1", "T2", "lemma2", "lemma4", "lemma4_tight"}) {
      if (j[key].is_number()) {
        EXPECT_LE(t, j[key].get<double>() * (1 + kBoundTieRelTol)) << key;
      }
    }
    if (j["lemma3"].is_object()) {
      EXPECT_LE(t, j["lemma3"]["bound"].get<double>() * (1 + kBoundTieRelTol));
    }
    EXPECT_TRUE(j["below_T_exact"].empty()) << j["below_T_exact"];
  }
}

TEST(Settle, JsonIsPureWithSeventeenDigits) {
  TempDir dir;
  const auto res = run_ppfxt(settle_args(kReference[0]), dir.path);
  ASSERT_EQ(res.exit_code, 0);
  EXPECT_TRUE(res.err.empty()) << res.err;
  EXPECT_TRUE(nlohmann::json::accept(res.out));  // the whole stdout is one JSON value
  // Every number is written as {:.17g} writes it, i.e. with 17 significant digits (trailing
  // zeros dropped), so that it reads back as the same double.
  static const std::regex number(R"((?:^|[\[:,\s])(-?\d[\d.eE+-]*))");
  std::size_t checked = 0;
  for (std::sregex_iterator it(res.out.begin(), res.out.end(), number), end; it != end; ++it) {
    const std::string tok = (*it)[1];
    EXPECT_EQ(fmt::format("{:.17g}", std::stod(tok)), tok);
    ++checked;
  }
  EXPECT_GE(checked, 10u);
  // residual_V = 0.2^(5/3) = 0.068399037867067879574... (mpmath): its nearest double, 17 digits.
  EXPECT_NE(res.out.find("0.068399037867067886"), std::string::npos) << res.out;
}

TEST(Settle, HumanTableNamesTheTightestBound) {
  TempDir dir;
  auto args = settle_args(kReference[0]);
  args.erase(std::find(args.begin(), args.end(), "--json"));
  const auto res = run_ppfxt(args, dir.path);
  ASSERT_EQ(res.exit_code, 0) << res.err;
  EXPECT_NE(res.out.find("tightest valid bound: lemma2"), std::string::npos) << res.out;
  EXPECT_NE(res.out.find("T_exact"), std::string::npos);
}

TEST(Settle, PreconditionsAreExact) {
  TempDir dir;
  // 0.6 + 1.4 = 2 exactly (decimals are exact rationals), so Lemma 2 applies;
  // 0.6 + 1.4000000000000001 does not.
  auto j = nlohmann::json::parse(run_ppfxt({"settle", "--p", "0.6", "--q", "1.4", "--mu1", "1",
                                            "--mu2", "1", "--mu3", "0.1", "--tau", "0.5", "--json"},
                                           dir.path)
                                     .out);
  EXPECT_TRUE(j["lemma2"].is_number());
  j = nlohmann::json::parse(run_ppfxt({"settle", "--p", "0.6", "--q", "1.4000000000000001", "--mu1",
                                       "1", "--mu2", "1", "--mu3", "0.1", "--tau", "0.5", "--json"},
                                      dir.path)
                                .out);
  EXPECT_TRUE(j["lemma2"].is_null());
  EXPECT_TRUE(j["lemma3"].is_null());  // a = (q-p)/(1-p) is then not an integer
  EXPECT_TRUE(j["lemma4"].is_number());
}

struct RequireCase {
  std::vector<std::string> args;
  std::string message;
};

TEST(Settle, RequireNamesTheLemmaAndItsPrecondition) {
  const std::vector<std::string> base{"--mu1", "1", "--mu2", "2", "--mu3", "0.1", "--tau", "0.4"};
  const std::vector<RequireCase> cases{
      {{"--p", "sqrt(2)/2", "--q", "3/2", "--require", "lemma4"},
       "Lemma 4 needs p = p2/p1 with naturals p1, p2 per (14); got p = sqrt(2)/2 (irrational)"},
      {{"--p", "1/2", "--q", "pi", "--require", "lemma4"},
       "Lemma 4 needs q = q2/q1 with naturals q1, q2 per (14); got q = pi (irrational)"},
      {{"--p", "3/5", "--q", "5/3", "--require", "lemma2"},
       "Lemma 2 needs p + q = 2 exactly per (10); got p = 3/5, q = 5/3 (p + q = 34/15)"},
      {{"--p", "3/5", "--q", "5/3", "--require", "lemma4,lemma3"},
       "Lemma 3 needs (a - 1) p + q = a for an integer a >= 2 per (11); got p = 3/5, q = 5/3 "
       "(a = (q - p)/(1 - p) = 8/3 is not an integer)"},
  };
  for (const auto& c : cases) {
    TempDir dir;
    std::vector<std::string> args{"settle"};
    args.insert(args.end(), base.begin(), base.end());
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto res = run_ppfxt(args, dir.path);
    EXPECT_EQ(res.exit_code, 2) << c.message;
    EXPECT_NE(res.err.find(c.message), std::string::npos) << res.err;
    EXPECT_TRUE(res.out.empty());
  }
  // When the preconditions hold, --require changes nothing.
  TempDir dir;
  const auto ok = run_ppfxt({"settle", "--p", "1/2", "--q", "2", "--mu1", "1", "--mu2", "1",
                             "--mu3", "0.1", "--tau", "0.5", "--require", "lemma3,lemma4"},
                            dir.path);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

struct BadInput {
  std::string flag;   ///< the flag whose value is replaced (or added)
  std::string value;  ///< "" for a flag without a value
  std::string named;  ///< what the message must contain
};

TEST(Settle, BadInputExitsTwoNamingTheParameterAndWritesNothing) {
  const std::vector<BadInput> cases{
      {"--p", "1.5", "--p must satisfy 0 < p < 1 per (3)"},
      {"--p", "0", "--p must satisfy 0 < p < 1 per (3)"},
      {"--p", "1", "--p must satisfy 0 < p < 1 per (3)"},
      {"--p", "-1/2", "--p must satisfy 0 < p < 1 per (3)"},
      {"--q", "1", "--q must satisfy q > 1 per (3)"},
      {"--q", "1/2", "--q must satisfy q > 1 per (3)"},
      {"--tau", "1", "--tau must satisfy 0 < tau < 1 per (4)"},
      {"--tau", "0", "--tau must satisfy 0 < tau < 1 per (4)"},
      {"--tau", "1.5", "--tau must satisfy 0 < tau < 1 per (4)"},
      {"--mu1", "0", "--mu1 must satisfy mu1 > 0 per (3)"},
      {"--mu2", "-2", "--mu2 must satisfy mu2 > 0 per (3)"},
      {"--mu3", "0", "--mu3 must satisfy 0 < mu3 < inf per (3)"},
      {"--mu3", "-0.1", "--mu3 must satisfy 0 < mu3 < inf per (3)"},
      {"--V0", "0", "--V0 must satisfy V0 > 0"},
      {"--p", "abc", "--p: 'abc' is not a number"},
      {"--q", "5/3x", "--q: '5/3x' is not a number"},
      {"--tau", "1/0", "--tau: '1/0' has a zero denominator"},
      {"--mu1", "sqrt(x)", "--mu1: 'sqrt(x)' is not a number"},
      {"--require", "lemma9", "--require: unknown lemma 'lemma9'"},
      {"--bogus", "", "--bogus"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.flag + " " + c.value);
    std::vector<std::string> args{"settle", "--p", "3/5",   "--q", "7/5",   "--mu1", "1",
                                  "--mu2",  "1",   "--mu3", "0.1", "--tau", "0.5",   "--json"};
    const auto it = std::find(args.begin(), args.end(), c.flag);
    if (it != args.end()) {
      *(it + 1) = c.value;
    } else {
      args.push_back(c.flag);
      if (!c.value.empty()) args.push_back(c.value);
    }
    TempDir dir;
    const auto res = run_ppfxt(args, dir.path);
    EXPECT_EQ(res.exit_code, 2) << res.err;
    EXPECT_NE(res.err.find(c.named), std::string::npos) << res.err;
    EXPECT_TRUE(res.out.empty()) << res.out;
    EXPECT_EQ(dir.entries(), 0u);
  }
  TempDir dir;
  const auto missing = run_ppfxt({"settle", "--p", "3/5", "--q", "7/5"}, dir.path);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("--mu1"), std::string::npos) << missing.err;
}

// ---------------------------------------------------------------------------------------------
// The whole domain: the corner table of tools/make_settle_corners.py (mpmath, independent
// methods: loggamma, betainc, acot, hyp2f1, quad in ln V), evaluated in-process at the
// precision `settle` prints.

struct Corner {
  const char *p, *q, *mu1, *mu2, *mu3, *tau, *V0;
  const char *T1, *T2, *residual_V, *lemma2;
  long lemma3_a;
  const char *lemma3, *lemma4, *lemma4_tight, *T_exact;
};

const Corner kCorners[] = {
#include "tests/app/data/settle_corners.inc"
};

/// The number of corners the issue asks for at least.
constexpr std::size_t kMinCorners = 200;

/// The 50-digit closed forms and Beta-form integrals against mpmath's 30 tabulated digits: the
/// table's own rounding (1e-30) and a few hundred 50-digit roundings amplified by the exponents
/// (|ln| up to ~2e3) and the 1e-25 tolerance of the 50-digit tanh-sinh: 1e-22 leaves that margin
/// and is still five digits below what the 17 printed digits need.
constexpr double kCornerLogTol = 1e-22;
/// Corners refused (exit 2) for a quadrature that does not converge: none.
constexpr std::size_t kMaxCornersRefused = 0;
/// Corners where T_exact and the table disagree beyond both error estimates (listed on
/// stderr), and the same for the bounds: none.
constexpr std::size_t kMaxTExactDisagree = 0;
constexpr std::size_t kMaxBoundDisagree = 0;
/// T_exact is tabulated only where the tool's two quadratures (in ln V and in the Beta variable)
/// agree to 30 digits: 207 of the 217 corners (the 10 others are "?", listed on the tool's
/// stderr: its bisection budget runs out there). Fewer checked corners means a changed table.
constexpr std::size_t kMinTExactCorners = 207;
/// The generator tabulates Lemma 3 only for a <= 50 (I_a sums a/2 terms at 80 digits).
constexpr long kTableMaxLemma3A = 50;
/// Beyond this magnitude a logarithm is printed itself ("exp(L)"), so it is compared relatively.
constexpr double kPrintedAsLog = 1e9;
/// T_exact against mpmath's quadrature: within its own stated error estimate plus the table's
/// 30 digits.
constexpr double kCornerTableRel = 1e-29;

SettleInput corner_input(const Corner& c) {
  SettleInput in;
  in.p = parse_number("p", c.p);
  in.q = parse_number("q", c.q);
  in.mu1 = parse_number("mu1", c.mu1);
  in.mu2 = parse_number("mu2", c.mu2);
  in.mu3 = parse_number("mu3", c.mu3);
  in.tau = parse_number("tau", c.tau);
  if (*c.V0) in.V0 = parse_number("V0", c.V0);
  return in;
}

/// Bounds that disagree with the table (counted, listed on stderr; see kMaxBoundDisagree).
std::size_t g_bound_disagree = 0;

/// "?" in the table: mpmath could not confirm the value at two precisions (not checked).
bool tabulated(const char* v) { return std::string(v) != "?"; }

void expect_log(const std::optional<mp50>& got, const char* expected, const std::string& what) {
  if (!tabulated(expected)) return;
  if (!*expected) {
    EXPECT_FALSE(got.has_value()) << what << " should be null";
    return;
  }
  ASSERT_TRUE(got.has_value()) << what << " is null";
  const mp50 ref(expected);
  // The table keeps 30 significant digits of the logarithm: its own rounding is 1e-30 |ln|.
  const mp50 table = kCornerTableRel * abs(ref);
  const mp50 tol = abs(ref) > kPrintedAsLog ? mp50(kCornerLogTol * abs(ref))
                                            : (table > kCornerLogTol ? table : mp50(kCornerLogTol));
  if (!(abs(*got - ref) <= tol)) {
    ++g_bound_disagree;
    std::cerr << what << " disagrees: ln = " << got->str(30) << ", mpmath " << expected << "\n";
  }
}

TEST(SettleCorners, EveryBoundMatchesMpmathOverTheWholeDomain) {
  ASSERT_GE(std::size(kCorners), kMinCorners);
  std::size_t t_exact_checked = 0, refused = 0, t_exact_disagree = 0;
  for (const Corner& c : kCorners) {
    SCOPED_TRACE(fmt::format("p={} q={} mu1={} mu2={} mu3={} tau={} V0={}", c.p, c.q, c.mu1, c.mu2,
                             c.mu3, c.tau, c.V0));
    SettleBounds b;
    try {
      b = compute_settle_bounds(corner_input(c), SettlePrecision::kPrinted);
    } catch (const std::domain_error& e) {
      // `settle` refuses these with exit 2 and the reason (app/cmd_settle.cpp): no number.
      ++refused;
      std::cerr << "refused: " << e.what() << "\n";
      continue;
    }
    const PreciseBounds& x = b.precise;
    expect_log(x.T1, c.T1, "T1");
    expect_log(x.T2, c.T2, "T2");
    expect_log(x.residual_V, c.residual_V, "residual_V");
    expect_log(x.lemma2, c.lemma2, "lemma2");
    if (c.lemma3_a != 0 || !b.lemma3 || b.lemma3->a <= kTableMaxLemma3A) {
      EXPECT_EQ(b.lemma3 ? b.lemma3->a : 0, c.lemma3_a);
      expect_log(x.lemma3, c.lemma3, "lemma3");
    }
    expect_log(x.lemma4, c.lemma4, "lemma4");
    expect_log(x.lemma4_tight, c.lemma4_tight, "lemma4_tight");
    if (*c.T_exact && tabulated(c.T_exact)) {
      const mp50 ref(c.T_exact);
      if (!(abs(x.T_exact - ref) <= x.T_exact_error + kCornerTableRel * ref)) {
        ++t_exact_disagree;
        std::cerr << fmt::format("T_exact disagrees: p={} q={} mu1={} mu2={} mu3={} tau={} V0={}: ",
                                 c.p, c.q, c.mu1, c.mu2, c.mu3, c.tau, c.V0)
                  << x.T_exact.str(20) << " against mpmath " << c.T_exact << "\n";
      }
      if (ref > 0) {
        EXPECT_GT(x.T_exact_error, 0);
      }
      ++t_exact_checked;
    }
    EXPECT_TRUE(b.invalid.empty()) << b.invalid.front();
  }
  // A few are left untabulated by mpmath or refused by ppfxt (kMaxCornersRefused).
  EXPECT_LE(refused, kMaxCornersRefused);
  EXPECT_LE(t_exact_disagree, kMaxTExactDisagree);
  EXPECT_LE(g_bound_disagree, kMaxBoundDisagree);
  EXPECT_GE(t_exact_checked, kMinTExactCorners);
}

std::vector<std::string> with(std::vector<std::string> args, const std::string& flag,
                              const std::string& value) {
  const auto it = std::find(args.begin(), args.end(), flag);
  if (it != args.end()) {
    *(it + 1) = value;
  } else {
    args.push_back(flag);
    args.push_back(value);
  }
  return args;
}

const std::vector<std::string> kBase{"settle", "--p", "3/5",   "--q", "7/5",   "--mu1", "1",
                                     "--mu2",  "1",   "--mu3", "0.1", "--tau", "0.5"};

TEST(SettleCorners, ExactValuesInsideTheRangeAreAccepted) {
  TempDir dir;
  // 1 - 1e-17 is below 1 exactly (its nearest double is 1).
  const auto res = run_ppfxt(with(with(kBase, "--p", "0.99999999999999999"), "--q", "3"), dir.path);
  ASSERT_EQ(res.exit_code, 0) << res.err;
  // T2 = 1/(tau mu1 (1 - p)) + 1/(tau mu2 (q - 1)) = 2e17 + 1 exactly.
  EXPECT_NE(res.out.find("200000000000000001"), std::string::npos) << res.out;
  // --V0 inf is the default, spelled out.
  const auto inf = run_ppfxt(with(kBase, "--V0", "inf"), dir.path);
  ASSERT_EQ(inf.exit_code, 0) << inf.err;
  EXPECT_EQ(inf.out, run_ppfxt(kBase, dir.path).out);
  EXPECT_NE(inf.out.find("from V0 = infinity"), std::string::npos);
  EXPECT_EQ(run_ppfxt(with(kBase, "--V0", "Infinity"), dir.path).exit_code, 0);
}

TEST(SettleCorners, ValuesOutsideTheDoubleRangeAreStringsNeverInfOrNull) {
  TempDir dir;
  // T2 = 1/(1e-15 1e-300 (1/2)) + 1/(1e-15 (1/2)) = 2e315 + 2e15: beyond the double range.
  auto args = with(with(with(kBase, "--mu1", "1e-300"), "--tau", "1e-15"), "--p", "1/2");
  args = with(args, "--q", "3/2");
  args.push_back("--json");
  const auto res = run_ppfxt(args, dir.path);
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const auto j = nlohmann::json::parse(res.out);
  ASSERT_TRUE(j["T2"].is_string()) << j["T2"];
  EXPECT_EQ(j["T2"].get<std::string>(), "2e+315");      // 2e315 + 2e15 to 17 digits
  EXPECT_TRUE(j["lemma2"].is_number()) << j["lemma2"];  // p + q = 2 holds: a value, not null
  for (const char* key : {"T1", "T2", "lemma2", "lemma4", "lemma4_tight", "T_exact"}) {
    EXPECT_FALSE(j[key].is_null()) << key;
  }
  // The residual level 0.2^(1e300) is printed by its logarithm.
  const auto tiny = run_ppfxt(with(with(kBase, "--p", "1e-300"), "--q", "7/5"), dir.path);
  ASSERT_EQ(tiny.exit_code, 0) << tiny.err;
  EXPECT_NE(tiny.out.find("exp(-1.6094379124341004e+300)"), std::string::npos) << tiny.out;
}

TEST(SettleCorners, BeyondTheComputedRangeExitsTwoNamingIt) {
  const std::vector<BadInput> cases{
      {"--q", "1e308",
       "--q is inside the paper's domain, but ppfxt settle computes only 1 + "
       "1e-300 <= q <= 1e300"},
      {"--p", "1e-301",
       "--p is inside the paper's domain, but ppfxt settle computes only 1e-300 "
       "<= p <= 1 - 1e-300"},
      {"--mu1", "1e-301",
       "--mu1 is inside the paper's domain, but ppfxt settle computes only "
       "1e-300 <= mu1 <= 1e300"},
      {"--tau", "1e-301", "--tau is inside the paper's domain"},
      {"--V0", "1e301", "--V0 is inside the paper's domain"},
      {"--p", "1", "--p must satisfy 0 < p < 1 per (3); got 1"},
      {"--p", "1.00000000000000001", "--p must satisfy 0 < p < 1 per (3); got 1.00000000000000001"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.flag + " " + c.value);
    TempDir dir;
    const auto res = run_ppfxt(with(kBase, c.flag, c.value), dir.path);
    EXPECT_EQ(res.exit_code, 2) << res.err;
    EXPECT_NE(res.err.find(c.named), std::string::npos) << res.err;
    EXPECT_TRUE(res.out.empty()) << res.out;
  }
}

}  // namespace
}  // namespace ppfxt::app
