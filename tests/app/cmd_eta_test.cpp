// Tests of app/cmd_eta.cpp and app/cmd_codegen.cpp, in process: every printed value, in the table
// and in --json, is mpmath's correctly rounded 17-digit decimal (tests/app/data/eta_digits.inc,
// tools/tabulate_eta_digits.py), digit for digit, also where the two barrier terms of z1 cancel
// (z1 = 1.57e-11 and 1.57e-16 at t = Ts, 266.88 at 1e-17 from K_u(0); the double kernels printed
// 5 right digits, -0 and 230.476 there); known values at t >= Ts (K = K_inf exactly, dK/dt = 0,
// z1 of (29) in closed form, 0 exactly where it is 0) and at t = 0 (K = e0 -+ Delta, dK/dt of sech
// in closed form, at Ts = 1e-300), bad input, points outside the funnel (also on the exact
// rationals at the edge) and results beyond double are UsageError (exit 2, no output) naming the
// parameter; a point inside the funnel whose nearest double is on its edge is evaluated from its
// exact value; a t below zero is refused even when it rounds to -0.0; exp ignores a_l..b_u and
// --ubf ubf29 is 29, as the help says (also through the real executable); every flag of the
// parameter lists (lemmas/parameter_list.hpp) is an option whose help gives its equation and
// whose bad value is refused by name; codegen writes the generated header.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "lemmas/parameter_list.hpp"
#include "ppfxt/generated/eta_kernels.hpp"
#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

int run_cmd(Command (*add)(CLI::App&), const char* name, std::vector<std::string> args) {
  CLI::App root{"ppfxt"};
  root.require_subcommand(1);
  Command c = add(root);
  args.insert(args.begin(), name);
  std::vector<const char*> argv{"ppfxt"};
  for (const auto& a : args) argv.push_back(a.c_str());
  root.parse(static_cast<int>(argv.size()), argv.data());
  return c.run();
}

std::vector<std::string> base_args(const std::string& t, const std::string& e1) {
  return {"--ubf",    "29",      "--pf",      "sech", "--t",       t,      "--e1",     e1,
          "--e0",     "-0.2443", "--delta-l", "0.05", "--delta-u", "0.05", "--einf-l", "0.03",
          "--einf-u", "0.03",    "--Ts",      "1.2",  "--c1",      "1",    "--c2",     "1",
          "--m",      "1/3",     "--n",       "1/5",  "--json"};
}

TEST(CmdEta, AfterTsTheFunnelIsConstantAndZ1IsClosedForm) {
  testing::internal::CaptureStdout();
  const int rc = run_cmd(add_eta_command, "eta", base_args("2", "0.01"));
  const auto j = nlohmann::json::parse(testing::internal::GetCapturedStdout());
  EXPECT_EQ(rc, kDone);
  EXPECT_EQ(j["Kl"].get<double>(), -0.03);
  EXPECT_EQ(j["Ku"].get<double>(), 0.03);
  EXPECT_EQ(j["dKl"].get<double>(), 0.0);
  EXPECT_EQ(j["eta2"].get<double>(), 0.0);
  // (29) on the positive distances: z1 = -c1 s_l^-m + c2 s_u^-n, s_l = 0.04, s_u = 0.02.
  const double z1 = -std::pow(0.04, -1.0 / 3) + std::pow(0.02, -1.0 / 5);
  EXPECT_NEAR(j["z1"].get<double>(), z1, 1e-14 * std::fabs(z1));
  const double eta1 = (1.0 / 3) * std::pow(0.04, -4.0 / 3) + (1.0 / 5) * std::pow(0.02, -6.0 / 5);
  EXPECT_NEAR(j["eta1"].get<double>(), eta1, 1e-13 * eta1);
}

TEST(CmdEta, OutsideTheFunnelIsBadInputWithNoNumbers) {
  testing::internal::CaptureStdout();
  EXPECT_THROW(run_cmd(add_eta_command, "eta", base_args("2", "0.05")), UsageError);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

TEST(CmdEta, EvenExponentNumeratorIsBadInput) {
  auto a = base_args("0.3", "-0.23");
  for (std::size_t i = 0; i + 1 < a.size(); ++i)
    if (a[i] == "--m") a[i + 1] = "2/3";
  EXPECT_THROW(run_cmd(add_eta_command, "eta", a), UsageError);
}

std::vector<std::string> with(std::vector<std::string> a, const std::string& flag,
                              const std::string& value) {
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    if (a[i] == flag) {
      a[i + 1] = value;
      return a;
    }
  }
  a.push_back(flag);
  a.push_back(value);
  return a;
}

nlohmann::json eta_json(const std::vector<std::string>& args) {
  testing::internal::CaptureStdout();
  const int rc = run_cmd(add_eta_command, "eta", args);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, kDone);
  return nlohmann::json::parse(out);
}

/// The UsageError message of a refused run (and that it printed nothing).
std::string refusal(const std::vector<std::string>& args) {
  testing::internal::CaptureStdout();
  std::string msg = "(accepted)";
  try {
    run_cmd(add_eta_command, "eta", args);
  } catch (const UsageError& e) {
    msg = e.what();
  } catch (const std::exception& e) {
    msg = std::string("(not a UsageError) ") + e.what();
  }
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  return msg;
}

TEST(CmdEta, TinyTsAtTimeZeroGivesTheClosedFormNotInfinity) {
  // t = 0: K_l = e0 - Delta, K_u = e0 + Delta_bar; sech (23): dK/dt(0) = -A tanh(b) a / Ts.
  const double e0 = -0.25, dl = 0.0625, du = 0.0625, einf = 0.03125, Ts = 1e-300, e1 = -0.2;
  auto a = with(with(with(base_args("0", "-0.2"), "--e0", "-0.25"), "--delta-l", "0.0625"),
                "--delta-u", "0.0625");
  a = with(with(with(a, "--einf-l", "0.03125"), "--einf-u", "0.03125"), "--Ts", "1e-300");
  const auto j = eta_json(a);
  const double Al = e0 - dl + einf, Au = e0 + du - einf, tb = std::tanh(1.0);
  const double dKl = -Al * tb / Ts, dKu = -Au * tb / Ts;
  EXPECT_NEAR(j["dKl"].get<double>(), dKl, 1e-13 * std::fabs(dKl));
  EXPECT_NEAR(j["dKu"].get<double>(), dKu, 1e-13 * std::fabs(dKu));
  const double sl = e1 - (e0 - dl), su = e0 + du - e1, m = 1.0 / 3, n = 1.0 / 5;
  const double gl = m * std::pow(sl, -m - 1), gu = n * std::pow(su, -n - 1);
  const double eta2 = -gl * dKl - gu * dKu;
  ASSERT_TRUE(j["eta2"].is_number()) << j.dump();
  EXPECT_NEAR(j["eta2"].get<double>(), eta2, 1e-12 * std::fabs(eta2));
  EXPECT_NEAR(j["eta1"].get<double>(), gl + gu, 1e-13 * (gl + gu));
}

TEST(CmdEta, TinyEinfWithLargeExponentsIsRefusedOrExact) {
  // t >= Ts, e1 = 0, e_inf = 1e-110: (29) z1 = -s^-m + s^-m = 0 exactly, eta1 = 2 m s^(-m-1).
  auto a = with(with(base_args("2", "0"), "--einf-l", "1e-110"), "--einf-u", "1e-110");
  a = with(with(a, "--m", "3"), "--n", "3");
  // m = n = 3: eta1 = 6e440 does not fit a double.
  EXPECT_NE(refusal(a).find("does not fit a double"), std::string::npos) << refusal(a);
  a = with(with(a, "--m", "1/3"), "--n", "1/3");
  const auto j = eta_json(a);
  ASSERT_TRUE(j["z1"].is_number()) << j.dump();
  EXPECT_EQ(j["z1"].get<double>(), 0.0);
  const double eta1 = 2.0 / 3 * std::pow(1e-110, -4.0 / 3);
  EXPECT_NEAR(j["eta1"].get<double>(), eta1, 1e-13 * eta1);
}

TEST(CmdEta, ExpIgnoresTheShapeParametersAndUbf29IsAnAlias) {
  const auto plain = eta_json(base_args("0.3", "-0.2"));
  auto a = with(with(base_args("2", "0.01"), "--pf", "exp"), "--a-l", "-1");
  const auto exp_neg = eta_json(a);
  const auto exp_ok = eta_json(with(a, "--a-l", "1"));
  EXPECT_EQ(exp_neg.dump(), exp_ok.dump());
  EXPECT_NE(refusal(with(base_args("0.3", "-0.2"), "--a-l", "-1")).find("--a-l"),
            std::string::npos);
  EXPECT_EQ(eta_json(with(base_args("0.3", "-0.2"), "--ubf", "ubf29")).dump(), plain.dump());
  const auto u30 = eta_json(with(base_args("0.3", "-0.2"), "--ubf", "30"));
  EXPECT_EQ(eta_json(with(base_args("0.3", "-0.2"), "--ubf", "ubf30")).dump(), u30.dump());
  EXPECT_NE(refusal(with(base_args("0.3", "-0.2"), "--ubf", "ubf31")).find("--ubf"),
            std::string::npos);
}

TEST(CmdEta, TheUpperEdgeAtTimeZeroIsRefusedOnTheExactValues) {
  // e1 = e0 + Delta_bar exactly (-0.2443 + 0.05 = -0.1943); in doubles the sum is 2^-56 above.
  auto a = with(base_args("0", "-0.1943"), "--pf", "exp");
  EXPECT_NE(refusal(a).find("outside the funnel"), std::string::npos) << refusal(a);
  EXPECT_NE(refusal(with(a, "--e1", "-0.2943")).find("outside the funnel"), std::string::npos);
  // One part in 10^4 inside is accepted.
  EXPECT_TRUE(eta_json(with(a, "--e1", "-0.19432")).contains("z1"));
  // At t >= Ts the edges are -e_inf and ebar_inf.
  EXPECT_NE(refusal(base_args("1.2", "0.03")).find("outside the funnel"), std::string::npos);
}

TEST(CmdEta, AnInvalidParameterIsNamed) {
  EXPECT_NE(refusal(with(base_args("0.3", "-0.2"), "--Ts", "1e400")).find("--Ts"),
            std::string::npos);
  EXPECT_NE(refusal(with(base_args("0.3", "-0.2"), "--c1", "1e400")).find("--c1"),
            std::string::npos);
  EXPECT_NE(refusal(with(base_args("0.3", "-0.2"), "--t", "-1")).find("--t"), std::string::npos);
}

TEST(CmdEta, ANegativeTimeIsRefusedEvenWhenItRoundsToZero) {
  // -1e-400 is below 0 but its nearest double is -0.0: the sign of the exact value decides.
  for (const char* t : {"-1e-400", "-pi/1e400", "-1e-320", "-1"}) {
    const std::string r = refusal(with(base_args("0", "-0.2"), "--t", t));
    EXPECT_NE(r.find("--t"), std::string::npos) << t << ": " << r;
    EXPECT_NE(r.find("t >= 0"), std::string::npos) << t << ": " << r;
  }
  // -0 is 0: the funnel at t = 0.
  EXPECT_EQ(eta_json(with(base_args("0", "-0.2"), "--t", "-0")).dump(),
            eta_json(base_args("0", "-0.2")).dump());
}

TEST(CmdEta, AnEdgeValueBeyondDoubleIsDecidedOnItsExactValue) {
  // K_l(0) = e0 - Delta = 0 exactly. 1e-400 is above it though its nearest double, 0, is on it:
  // inside, evaluated from the exact value, and refused only because eta1 = s_l^(-4/3)/3 is
  // about 10^533, beyond double.
  const auto at_zero = [](const std::string& e1) {
    auto a = with(base_args("0", e1), "--e0", "0.05");
    return refusal(a);
  };
  const std::string inside = at_zero("1e-400");
  EXPECT_NE(inside.find("eta1 does not fit a double"), std::string::npos) << inside;
  EXPECT_NE(inside.find("--e1"), std::string::npos) << inside;
  const std::string below = at_zero("-1e-400");
  EXPECT_NE(below.find("outside the funnel"), std::string::npos) << below;
  EXPECT_NE(below.find("exact values"), std::string::npos) << below;
  // After Ts: K_u = ebar_inf = 0.03; 0.03 + 1e-35 is outside, 0.03 - 1e-35 inside, where
  // z1 = -(0.06 - 1e-35)^(-1/3) + (1e-35)^(-1/5) = 10^7 - 2.554 (the double kernels could not
  // evaluate it: the nearest double of e1 is on the edge).
  const std::string above = refusal(base_args("2", "0.03000000000000000000000000000000001"));
  EXPECT_NE(above.find("outside the funnel"), std::string::npos) << above;
  const auto under = eta_json(base_args("2", "0.02999999999999999999999999999999999"));
  const double z1 = 1e7 - std::pow(0.06, -1.0 / 3);
  EXPECT_NEAR(under["z1"].get<double>(), z1, 1e-9 * z1) << under.dump();
}

struct EtaCase {
  const char* label;
  std::vector<std::string> args;
  std::array<const char*, 7> values;
};

/// mpmath's values at 100 and 120 digits (tools/tabulate_eta_digits.py), correctly rounded to 17
/// significant digits as `ppfxt eta` prints them.
const std::vector<EtaCase> kDigitCases{
#include "tests/app/data/eta_digits.inc"
};

constexpr std::array<const char*, 7> kNames{"z1", "eta1", "eta2", "Kl", "Ku", "dKl", "dKu"};

/// The printed text of one run, in process.
std::string printed(const std::vector<std::string>& args) {
  testing::internal::CaptureStdout();
  const int rc = run_cmd(add_eta_command, "eta", args);
  EXPECT_EQ(rc, kDone);
  return testing::internal::GetCapturedStdout();
}

/// The text after `key` up to the end of its line or a comma ("name value" in the table,
/// "\"name\": value," in JSON).
std::string field(const std::string& out, const std::string& key) {
  const auto pos = out.find(key);
  if (pos == std::string::npos) return "(no " + key + ")";
  const auto start = pos + key.size();
  return out.substr(start, out.find_first_of(",\n", start) - start);
}

TEST(CmdEta, EveryPrintedDigitIsRightInTheTableAndInJson) {
  ASSERT_GE(kDigitCases.size(), 4u);
  for (const EtaCase& c : kDigitCases) {
    const std::string table = printed(c.args);
    auto json_args = c.args;
    json_args.push_back("--json");
    const std::string json = printed(json_args);
    const auto j = nlohmann::json::parse(json);
    for (std::size_t i = 0; i < kNames.size(); ++i) {
      const std::string name = kNames[i];
      const std::string row = name + std::string(6 - name.size(), ' ');
      EXPECT_EQ(field("\n" + table, "\n" + row), c.values[i]) << c.label << " " << name << "\n"
                                                              << table;
      EXPECT_EQ(field(json, "\"" + name + "\": "), c.values[i]) << c.label << "\n" << json;
      EXPECT_EQ(j["digits"][name].get<int>(), 17) << c.label << " " << name;
    }
  }
}

TEST(CmdEta, ZOneBelowTheKernelsErrorIsItsRightPositiveValueNotMinusZero) {
  // (29) at t = Ts, e1 = 1e-17: -s_l^(-1/7) + s_u^(-1/7) = +1.57e-16, where the two terms are
  // about 1.65 each; the double kernel's error there is larger than z1 (it printed -0).
  const std::string out =
      printed({"--ubf",    "29",   "--pf",     "exp",       "--t",  "1.2",       "--e1",
               "1e-17",    "--e0", "-0.2443",  "--delta-l", "0.05", "--delta-u", "0.05",
               "--einf-l", "0.03", "--einf-u", "0.03",      "--Ts", "1.2",       "--c1",
               "1",        "--c2", "1",        "--m",       "1/7",  "--n",       "1/7"});
  EXPECT_EQ(field("\n" + out, "\nz1    "), "1.5716824633909691e-16") << out;
  EXPECT_EQ(out.find("-0\n"), std::string::npos) << out;
}

TEST(CmdEta, DigitsAsksForFewerAndKernelPrintsTheDoubleKernelsOwnOutput) {
  const EtaCase& c = kDigitCases[1];  // cancel_1e-12
  ASSERT_EQ(std::string(c.label), "cancel_1e-12");
  auto a = c.args;
  a.insert(a.end(), {"--digits", "5", "--json"});
  const std::string five = printed(a);
  EXPECT_EQ(field(five, "\"z1\": "), "1.5717e-11") << five;
  EXPECT_EQ(nlohmann::json::parse(five)["digits"]["z1"].get<int>(), 5) << five;
  // --kernel: the generated double kernel's z1, each bit (not the exact value).
  ppfxt_pf_params pf{-0.2443, 0.05, 0.05, 0.03, 0.03, 1.2, 1, 1, 1, 1};
  ppfxt_ubf_params ubf{1, 1, 1.0 / 7, 1.0 / 7};
  generated::EtaOut out{};
  ASSERT_EQ(generated::eta(lemmas::UbfVariant::ubf29, lemmas::PfVariant::exp, pf, ubf, 1.2, 1e-12,
                           out, false),
            generated::kOk);
  auto k = c.args;
  k.insert(k.end(), {"--kernel", "--json"});
  EXPECT_EQ(eta_json(k)["z1"].get<double>(), out.z1);
  EXPECT_NE(out.z1, std::strtod(c.values[0], nullptr));  // the kernel's 5 right digits
}

/// The `ppfxt eta --help` line of one flag.
std::string help_line(const std::string& help, const std::string& flag) {
  std::istringstream in(help);
  std::string line;
  while (std::getline(in, line)) {
    const auto pos = line.find(flag + " ");
    if (pos != std::string::npos && line.find_first_not_of(' ') == pos) return line;
  }
  return "(no line for " + flag + ")";
}

TEST(CmdEta, ExpAndUbf29BehaveAsTheHelpSaysThroughTheExecutable) {
  exe_test::TempDir dir;
  const auto help = exe_test::run_ppfxt({"eta", "--help"}, dir.path);
  ASSERT_EQ(help.exit_code, 0) << help.err;
  EXPECT_NE(help_line(help.out, "--a-l").find("ignored by exp"), std::string::npos) << help.out;
  EXPECT_NE(help_line(help.out, "--ubf").find("ubf29"), std::string::npos) << help.out;
  auto args = with(with(base_args("2", "0.01"), "--pf", "exp"), "--a-l", "1");
  args.insert(args.begin(), "eta");
  const auto plain = exe_test::run_ppfxt(args, dir.path);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  // --a-l -1: refused by sech (it reads a_l), ignored by exp.
  const auto neg = exe_test::run_ppfxt(with(args, "--a-l", "-1"), dir.path);
  EXPECT_EQ(neg.exit_code, 0) << neg.err;
  EXPECT_EQ(neg.out, plain.out);
  const auto sech = exe_test::run_ppfxt(with(with(args, "--a-l", "-1"), "--pf", "sech"), dir.path);
  EXPECT_EQ(sech.exit_code, 2);
  EXPECT_NE(sech.err.find("--a-l: must be > 0 per (23)-(28)"), std::string::npos) << sech.err;
  // --ubf ubf29, the scenario files' spelling, is (29).
  const auto u29 = exe_test::run_ppfxt(with(args, "--ubf", "ubf29"), dir.path);
  EXPECT_EQ(u29.exit_code, 0) << u29.err;
  EXPECT_EQ(u29.out, plain.out);
}

TEST(CmdEta, EveryListedParameterIsAFlagWithItsEquationAndIsCheckedByName) {
  CLI::App root{"ppfxt"};
  const Command c = add_eta_command(root);
  std::vector<lemmas::Parameter> rows(lemmas::kPfParameters.begin(), lemmas::kPfParameters.end());
  rows.insert(rows.end(), lemmas::kUbfParameters.begin(), lemmas::kUbfParameters.end());
  for (const lemmas::Parameter& q : rows) {
    const std::string flag(q.flag);
    const CLI::Option* opt = c.app->get_option_no_throw(flag);
    ASSERT_NE(opt, nullptr) << flag;
    EXPECT_NE(opt->get_description().find(std::string(q.equation)), std::string::npos)
        << flag << ": " << opt->get_description();
    // sech reads every PF parameter and (29) every UBF one: a bad value is refused by name.
    const char* bad = q.rule == lemmas::Rule::finite      ? "abc"
                      : q.rule == lemmas::Rule::odd_ratio ? "2/3"
                                                          : "0";
    const std::string r = refusal(with(base_args("0.3", "-0.2"), flag, bad));
    EXPECT_EQ(r.rfind(flag + ":", 0), 0u) << flag << ": " << r;
  }
}

TEST(CmdEta, AnExponentLongerThanALongIsBadInputNotACrash) {
  // Found by ppfxt_fuzz_parse_number: std::stol threw std::out_of_range (exit 3).
  for (const char* text : {"-e*0e11111111112211111111112444244", "1e99999999999999999999"}) {
    const std::string r = refusal(with(base_args("0.3", "-0.2"), "--e0", text));
    EXPECT_NE(r.find("--e0"), std::string::npos) << text << ": " << r;
  }
}

TEST(CmdCodegen, WritesTheGeneratedCHeader) {
  const auto dir = std::filesystem::path(PPFXT_BINARY_DIR) / "test-scratch" / "app-codegen";
  std::filesystem::remove_all(dir);
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_cmd(add_codegen_command, "codegen", {"--out", dir.string(), "--json"}), kDone);
  const auto j = nlohmann::json::parse(testing::internal::GetCapturedStdout());
  std::ifstream f(dir / "ppfxt_eta.h");
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(j["bytes"].get<std::size_t>(), ss.str().size());
  EXPECT_NE(ss.str().find("int ppfxt_eta_ubf29_sech("), std::string::npos);
  EXPECT_THROW(run_cmd(add_codegen_command, "codegen", {"--out", dir.string(), "--lang", "f77"}),
               UsageError);
}

}  // namespace
}  // namespace ppfxt::app
