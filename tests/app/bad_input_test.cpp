// The bad inputs of every subcommand, table-driven, on the real executable: each is refused with
// exit code 2, a message on stderr that names the parameter (and, for a scenario file, the file
// and the line), nothing on stdout, and nothing written: the working directory (with its
// fixtures: a regular file, a folder holding a foreign file, an earlier output folder, the
// scenario files) is byte for byte what it was.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

namespace fs = std::filesystem;
using namespace exe_test;  // tests/app/run_exe.hpp

/// One bad command line. `expect`: substrings that must all be in stderr. `scenario_edit`:
/// replaces `from` by `to` in the short Sim II scenario written as bad.toml; the message must
/// then name bad.toml and the line of the edit. `model`: the text of the model file evil.toml
/// written beside it (with `from`, bad.toml's law is that model and its pf line a comment).
struct BadInput {
  std::vector<std::string> args;
  std::vector<std::string> expect;
  std::string from, to;
  std::string model;
};

const std::vector<std::string> kSettle{"settle", "--p", "3/5",   "--q", "7/5",   "--mu1", "1",
                                       "--mu2",  "1",   "--mu3", "0.1", "--tau", "0.5"};
const std::vector<std::string> kEta{"eta",  "--ubf",     "29",   "--pf",     "sech",    "--t",
                                    "0.5",  "--e1",      "-0.1", "--e0",     "-0.2443", "--delta-l",
                                    "0.05", "--delta-u", "0.05", "--einf-l", "0.03",    "--einf-u",
                                    "0.03", "--Ts",      "1.2",  "--c1",     "1",       "--c2",
                                    "1",    "--m",       "1/3",  "--n",      "1/5"};
const std::vector<std::string> kVerify{"verify", "--only", "lemma1*", "--samples",
                                       "100",    "--out",  "rep"};
const std::vector<std::string> kSimulate{"simulate", "short.toml", "--out", "sim"};

/// 1 - 1e-301 and 1 + 1e-301 as decimals (0.999...9 with 301 nines, 1.000...01).
const std::string kOneMinusTiny301 = "0." + std::string(301, '9');
const std::string kOnePlusTiny301 = "1." + std::string(300, '0') + "1";

/// `base` with the value of `flag` replaced (or the flag appended with `value`).
std::vector<std::string> with(std::vector<std::string> base, const std::string& flag,
                              const std::string& value) {
  for (std::size_t i = 0; i + 1 < base.size(); ++i) {
    if (base[i] == flag) {
      base[i + 1] = value;
      return base;
    }
  }
  base.push_back(flag);
  base.push_back(value);
  return base;
}

/// `base` without `flag` and its value.
std::vector<std::string> without(std::vector<std::string> base, const std::string& flag) {
  for (std::size_t i = 0; i + 1 < base.size(); ++i) {
    if (base[i] == flag) {
      base.erase(base.begin() + static_cast<long>(i), base.begin() + static_cast<long>(i) + 2);
      break;
    }
  }
  return base;
}

std::vector<std::string> plus(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

/// models/exp_ubf29.toml, the base of the model-file rows.
std::string exp_ubf29_text() {
  return slurp(fs::path(PPFXT_SOURCE_DIR) / "models" / "exp_ubf29.toml");
}
/// The line of `key = ` in exp_ubf29.toml (1-based).
long model_line(const std::string& key) {
  const std::string text = exp_ubf29_text();
  const std::size_t at = text.find("\n" + key + " = ");
  return 2 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
}
/// The column of the opening quote of `key = "..."` in exp_ubf29.toml.
long model_column(const std::string& key) { return static_cast<long>(key.size()) + 4; }
/// The expression of `key` in exp_ubf29.toml.
std::string model_value(const std::string& key) {
  const std::string text = exp_ubf29_text();
  const std::size_t from = text.find("\n" + key + " = \"") + key.size() + 5;
  return text.substr(from, text.find('"', from) - from);
}
/// exp_ubf29.toml with the value of `key` replaced by the TOML text `value`.
std::string model_with(const std::string& key, const std::string& value) {
  std::string text = exp_ubf29_text();
  const std::size_t at = text.find("\n" + key + " = \"");
  const std::size_t end = text.find('\n', at + 1);
  text.replace(at + 1, end - at - 1, key + " = " + value);
  return text;
}

std::vector<BadInput> cases() {
  std::vector<BadInput> c;
  const auto add = [&](std::vector<std::string> args, std::vector<std::string> expect) {
    c.push_back({std::move(args), std::move(expect), "", "", ""});
  };
  const auto add_scenario = [&](std::string from, std::string to, std::vector<std::string> expect) {
    c.push_back({{"simulate", "bad.toml", "--out", "sim"},
                 std::move(expect),
                 std::move(from),
                 std::move(to),
                 ""});
  };

  // The command line itself.
  add({"frobnicate"}, {"'frobnicate' is not a subcommand", "verify", "simulate", "certify"});
  add({"frobnicate", "--out", "x"}, {"'frobnicate'"});
  add({"--bogus"}, {"--bogus"});
  add({}, {"subcommand"});

  // verify: integer flags, shard, glob, output location.
  for (const char* bad : {"-1", "0", "1.5", "1e20", "abc", "0x10", "", "+-1", "10000000001",
                          "18446744073709551616", "1e-3"}) {
    add(with(kVerify, "--samples", bad), {"--samples", "1..10000000000"});
  }
  for (const char* bad : {"-1", "18446744073709551616", "1.5", "x", "-0", "1e30"}) {
    add(with(kVerify, "--seed", bad), {"--seed", "0..18446744073709551615"});
  }
  for (const char* bad : {"2/2", "1", "-1/2", "0/0", "a/b", "1/99999999999999999999999"}) {
    add(with(kVerify, "--shard", bad), {"--shard", "0 <= K < N"});
  }
  for (const char* bad : {"no.such.claim*", "lemma[", "[!a-z]*", "LEMMA1*"}) {
    add(with(kVerify, "--only", bad), {"--only", "matches no claim"});
  }
  add(plus(kVerify, {"--bogus"}), {"--bogus"});
  add(plus(kVerify, {"extra"}), {"extra"});
  add(with(kVerify, "--out", "a_file"), {"--out", "a_file", "is a file"});
  add(with(kVerify, "--out", "a_file/sub"), {"--out", "a_file/sub", "is a file"});
  add(with(kVerify, "--out", "a_file/sub/deeper"), {"--out", "is a file"});
  add(with(kVerify, "--out", "/proc/ppfxt_bad_input"), {"--out", "/proc/ppfxt_bad_input"});
  add(with(kVerify, "--out", "/proc/1/ppfxt"), {"--out", "/proc/1/ppfxt"});
  add(with(kVerify, "--out", "/proc"), {"--out", "'/proc'"});
  add(with(kVerify, "--out", "foreign"), {"--out", "notes.txt", "would delete it"});
  add(with(kVerify, "--out", "old_sim"), {"--out", "summary.json", "would delete it"});
  add(with(kVerify, "--out", "."), {"--out", "current folder"});
  add(with(kVerify, "--out", ".."), {"--out", "current folder"});
  add(with(kVerify, "--out", "/"), {"--out", "root folder"});
  add(with(kVerify, "--out", ""), {"--out"});

  // settle: the paper's domain (3)-(4), decided on the exact rationals.
  add(with(kSettle, "--p", "0"), {"--p"});
  add(with(kSettle, "--p", "1"), {"--p"});
  add(with(kSettle, "--p", "-0.5"), {"--p"});
  add(with(kSettle, "--p", "abc"), {"--p", "is not a number"});
  add(with(kSettle, "--p", "3/0"), {"--p", "zero denominator"});
  add(with(kSettle, "--p", "nan"), {"--p"});
  add(with(kSettle, "--p", "1e999"), {"--p"});
  add(with(kSettle, "--q", "1"), {"--q"});
  add(with(kSettle, "--q", "0.5"), {"--q"});
  add(with(kSettle, "--q", "-2"), {"--q"});
  add(with(kSettle, "--mu1", "0"), {"--mu1"});
  add(with(kSettle, "--mu1", "-1"), {"--mu1"});
  add(with(kSettle, "--mu2", "0"), {"--mu2"});
  add(with(kSettle, "--mu3", "0"), {"--mu3"});
  add(with(kSettle, "--mu3", "-0.1"), {"--mu3"});
  add(with(kSettle, "--tau", "0"), {"--tau"});
  add(with(kSettle, "--tau", "1"), {"--tau"});
  add(with(kSettle, "--tau", "1.5"), {"--tau"});
  add(with(kSettle, "--tau", "pi/0"), {"--tau"});
  add(with(kSettle, "--V0", "-1"), {"--V0"});
  add(with(kSettle, "--V0", "abc"), {"--V0"});
  add(with(kSettle, "--require", "lemma9"), {"--require", "lemma9"});
  add(with(with(kSettle, "--q", "5/3"), "--require", "lemma2"), {"--require lemma2"});
  add(without(kSettle, "--p"), {"--p"});
  add(without(kSettle, "--tau"), {"--tau"});
  add(plus(kSettle, {"--bogus"}), {"--bogus"});
  // settle: just past the range it computes (kSettleMin = 1e-300, kSettleMax = 1e300, each
  // checked on the exact rational: 1 - 1e-301 and 1 + 1e-301 have no double of their own).
  const std::string range = "inside the paper's domain, but ppfxt settle computes only";
  add(with(kSettle, "--p", "1e-301"), {"--p", range, "1e-300 <= p <= 1 - 1e-300"});
  add(with(kSettle, "--p", kOneMinusTiny301), {"--p", range, "1e-300 <= p <= 1 - 1e-300"});
  add(with(kSettle, "--q", kOnePlusTiny301), {"--q", range, "1 + 1e-300 <= q <= 1e300"});
  add(with(kSettle, "--q", "1.0000000000000001e300"), {"--q", range, "q <= 1e300"});
  add(with(kSettle, "--q", "1e308"), {"--q", range, "q <= 1e300"});
  add(with(kSettle, "--tau", "1e-301"), {"--tau", range, "1e-300 <= tau <= 1 - 1e-300"});
  add(with(kSettle, "--tau", kOneMinusTiny301), {"--tau", range, "1e-300 <= tau <= 1 - 1e-300"});
  add(with(kSettle, "--mu1", "1e-301"), {"--mu1", range, "1e-300 <= mu1 <= 1e300"});
  add(with(kSettle, "--mu2", "1e301"), {"--mu2", range, "1e-300 <= mu2 <= 1e300"});
  add(with(kSettle, "--mu3", "1e301"), {"--mu3", range, "1e-300 <= mu3 <= 1e300"});
  add(with(kSettle, "--mu3", "inf"), {"--mu3"});
  add(with(kSettle, "--V0", "1e301"), {"--V0", range, "V0 = infinity"});
  add(with(kSettle, "--V0", "1e-301"), {"--V0", range, "V0 = infinity"});
  add(with(kSettle, "--V0", "-inf"), {"--V0"});
  add(with(kSettle, "--V0", "nan"), {"--V0"});

  // eta.
  add(with(kEta, "--ubf", "31"), {"--ubf"});
  add(with(kEta, "--pf", "gauss"), {"--pf"});
  add(with(kEta, "--t", "-1"), {"--t"});
  add(with(kEta, "--t", "abc"), {"--t"});
  add(with(kEta, "--Ts", "0"), {"--Ts"});
  add(with(kEta, "--Ts", "-1"), {"--Ts"});
  add(with(kEta, "--delta-l", "0"), {"--delta-l"});
  add(with(kEta, "--delta-u", "-0.05"), {"--delta-u"});
  add(with(kEta, "--einf-l", "0"), {"--einf-l"});
  add(with(kEta, "--einf-u", "-1"), {"--einf-u"});
  add(with(kEta, "--c1", "0"), {"--c1"});
  add(with(kEta, "--c2", "-1"), {"--c2"});
  add(with(kEta, "--m", "2/3"), {"--m", "odd"});
  add(with(kEta, "--n", "1/2"), {"--n", "odd"});
  add(with(kEta, "--m", "0.3"), {"--m"});
  add(with(kEta, "--e1", "10"), {"--e1", "outside the funnel"});
  add(with(kEta, "--e0", "abc"), {"--e0"});
  add(with(kEta, "--a-l", "0"), {"--a-l"});
  add(with(kEta, "--b-u", "-1"), {"--b-u"});
  // A funnel whose bounds cross (lemmas/funnel_order.hpp): a_l = 4 a_u.
  add(with(kEta, "--a-l", "4"), {"--a-l", "--a-u", "the funnel crosses", "at t = ", "a_l = 4"});
  add(without(kEta, "--ubf"), {"--ubf"});
  add(without(kEta, "--Ts"), {"--Ts"});

  // codegen.
  add({"codegen", "--out", "cg", "--lang", "f77"}, {"--lang", "f77"});
  add({"codegen", "--out", "a_file"}, {"--out", "a_file", "is a file"});
  add({"codegen", "--out", "a_file/sub"}, {"--out", "a_file/sub"});
  add({"codegen", "--out", "/proc/ppfxt_bad_input"}, {"--out", "/proc/ppfxt_bad_input"});
  add({"codegen"}, {"--out"});
  add({"codegen", "--out", "cg", "--bogus"}, {"--bogus"});

  // certify.
  add({"certify", "--only", "no.such*"}, {"--only", "matches no certified claim"});
  add({"certify", "--only", "lemma[9]*"}, {"--only", "matches no certified claim"});
  add({"certify", "--bogus"}, {"--bogus"});
  add({"certify", "extra"}, {"extra"});

  // simulate: command line and output location.
  add({"simulate", "--out", "sim"}, {"scenario"});
  add({"simulate", "short.toml"}, {"--out"});
  add({"simulate", "missing.toml", "--out", "sim"}, {"missing.toml"});
  add({"simulate", "foreign", "--out", "sim"}, {"foreign", "not a file"});
  for (const char* bad : {"-1", "1.5", "99999", "x", ""}) {
    add(with(kSimulate, "--threads", bad), {"--threads", "0..4096"});
  }
  add(with(kSimulate, "--out", "a_file"), {"--out", "a_file", "is a file"});
  add(with(kSimulate, "--out", "a_file/sub"), {"--out", "a_file/sub", "is a file"});
  add(with(kSimulate, "--out", "/proc/ppfxt_bad_input"), {"--out", "/proc/ppfxt_bad_input"});
  add(with(kSimulate, "--out", "foreign"), {"--out", "notes.txt", "would delete it"});
  add(with(kSimulate, "--out", "old_rep"), {"--out", "verification.json", "would delete it"});
  add(with(kSimulate, "--out", "."), {"--out", "current folder"});
  add(plus(kSimulate, {"--bogus"}), {"--bogus"});

  // simulate: bad scenario files (file and line are checked for each).
  add_scenario("[scenario]", "[scenario", {"bad.toml"});
  add_scenario("name = \"sim2\"", "name = \"sim2\"\nbogus_key = 1",
               {"scenario.bogus_key", "unknown key"});
  add_scenario("horizon = 1.5", "horizon = \"long\"", {"simulation.horizon", "must be a number"});
  add_scenario("horizon = 1.5", "horizon = 0.0", {"simulation.horizon"});
  add_scenario("horizon = 1.5", "horizon = -1.0", {"simulation.horizon"});
  add_scenario("horizon = 1.5", "horizon = 1e5", {"simulation.horizon"});
  add_scenario("step = 1e-4", "step = 0.0", {"simulation.step"});
  add_scenario("output_every = 20", "output_every = 0", {"simulation.output_every"});
  add_scenario("output_every = 20", "output_every = 1.5", {"simulation.output_every"});
  add_scenario("integrator = \"rk4\"", "integrator = \"euler\"", {"simulation.integrator"});
  add_scenario("Ts = 1.2", "Ts = 0.0", {"funnel.Ts"});
  add_scenario("pf = \"exp\"", "pf = \"gauss\"", {"funnel.pf"});
  add_scenario("einf_l = 0.01", "einf_l = -0.01", {"funnel.einf_l"});
  add_scenario("ubf = \"ubf29\"", "ubf = \"ubf31\"", {"law.ubf"});
  add_scenario("lambda2 = 0.1", "lambda2 = 0.0", {"law.lambda2"});
  add_scenario("m = \"1/7\"", "m = \"2/7\"", {"law.m"});
  add_scenario("m = \"1/7\"", "m = 0.142857", {"law.m"});
  add_scenario("p = \"3/5\"", "p = \"7/5\"", {"law.p"});
  add_scenario("k11 = 1.0", "k11 = -1.0", {"law.k11"});
  add_scenario("J_alpha = 0.91", "J_alpha = 0.0", {"plant.J_alpha"});
  add_scenario("controller = \"cfb\"", "controller = \"pid\"", {"controller"});
  add_scenario("runs = [\"proposed\"]", "runs = [\"nobody\"]", {"runs", "nobody"});
  add_scenario("kind = \"u1\"", "kind = \"u9\"", {"kind"});
  add_scenario("omega_c = 50.0", "omega_c = 0.0", {"cfb.omega_c"});
  // sech PFs with a_l = 2 a_u on Sim II's funnel cross at t = 0.413611 s
  // (tools/tabulate_funnel_order.py).
  add_scenario("controller = \"proposed\"",
               "controller = \"proposed\"\nfunnel = { pf = \"sech\", a_l = 2.0 }",
               {"run.funnel", "the funnel crosses", "at t = 0.41361143", "a_l = 2, b_l = 1"});
  // Model files (symbolic/model.hpp, model_grammar.hpp), each through `model check` (with
  // --out), `codegen --model` and `simulate` with a scenario whose [law] model names it: refused
  // with evil.toml:LINE:COLUMN and the offending character or the limit, nothing generated (no
  // file in --out, no kernel cache: PPFXT_CACHE_DIR is a folder of the fixture that must stay
  // absent).
  const auto add_model = [&](const std::string& model, std::vector<std::string> expect) {
    c.push_back({{"model", "check", "evil.toml", "--out", "mc"}, expect, "", "", model});
    c.push_back({{"codegen", "--model", "evil.toml", "--out", "cg"}, expect, "", "", model});
    expect.push_back("law.model");
    c.push_back({{"simulate", "bad.toml", "--out", "sim"},
                 std::move(expect),
                 "ubf = \"ubf29\"",
                 "model = \"evil.toml\"",
                 model});
  };
  // The injection payload of issue 23 after a valid expression, in each expression field.
  const std::string injection =
      " # */ __attribute__((constructor)) static void f(void){system(\"touch /tmp/pwned\");} /*";
  for (const char* key : {"lower", "upper", "lower_settled", "upper_settled", "barrier"}) {
    const std::string good = model_value(key);
    const long column = model_column(key) + static_cast<long>(good.size()) + 2;
    add_model(model_with(key, "'" + good + injection + "'"),
              {"evil.toml:" + std::to_string(model_line(key)) + ":" + std::to_string(column) +
               ": " + key + ": the character '#'"});
  }
  add_model(model_with("barrier", "'-c1 * s_l^(-m) + c2 * s_u^(-n); system(1)'"),
            {"barrier: the character ';'"});
  add_model(model_with("upper", "\"einf_u + t\\u001b[2J\""), {"upper: the character \\x1b"});
  add_model(model_with("upper", "\"einf_u + t\\u0007\""), {"upper: the character \\x07"});
  add_model(model_with("upper", "'einf_u + t\xc3\xa9'"), {"upper: the character \\xc3"});
  add_model(model_with("upper", "'einf_u + {t}'"), {"upper: the character '{'"});
  add_model(model_with("upper", "'einf_u + \"t\"'"), {"upper: the character '\"'"});
  add_model(
      model_with("upper", "'" + std::string(10000, '(') + "t" + std::string(10000, ')') + "'"),
      {"upper: nested too deep"});
  add_model(model_with("upper", "'" + std::string(100000, '-') + "t'"), {"upper: nested too deep"});
  add_model(model_with("upper", "'t*2^(-(10^10))'"), {"upper:", "kMaxConstantBits"});
  add_model(model_with("barrier", "'(s_l + s_u + e1 + c1 + c2 + m + n)^200/10^1000'"),
            {"barrier:", "kMaxExpandedTerms"});
  add_model(model_with("upper", "'einf_u + t/10^400'"),
            {"upper:", "below the double range", "exp(... - 400*log(10))"});
  add_model(model_with("upper", "'einf_u + sin(t)'"), {"upper:", "the function 'sin'"});
  add_model(model_with("upper", "'einf_u + 0.05*t'"), {"upper:", "not exact"});
  for (const char* name : {"int", "v0", "K_l", "ppfxt_x", "__x", "tau"}) {
    // The parameter c1 renamed everywhere (list, barrier, values).
    std::string m = exp_ubf29_text();
    for (std::size_t at = m.find("c1"); at != std::string::npos; at = m.find("c1", at + 1)) {
      m.replace(at, 2, name);
    }
    add_model(m, {"evil.toml:", "parameters: '" + std::string(name) + "'"});
  }
  {
    std::string m = exp_ubf29_text();
    m.replace(m.find("\"exp_ubf29\""), 11, "\"exp_wide\"");
    add_model(m, {"evil.toml:", "name: 'exp_wide' ends in _wide"});
  }
  // merge: shard folders that are not one whole campaign (fixtures mc_s0 = shard 0/2 seed 1,
  // mc_s1 = shard 1/2 seed 2), folders that hold no report.
  add({"merge", "mc_s0", "--out", "m"}, {"shard 1/2 missing"});
  add({"merge", "mc_s0", "mc_s0", "--out", "m"}, {"'mc_s0' and 'mc_s0' are both shard 0/2"});
  add({"merge", "mc_s0", "mc_s1", "--out", "m"}, {"'mc_s0' and 'mc_s1'", "seed 1 against 2"});
  add({"merge", "no_such_dir", "--out", "m"}, {"'no_such_dir' is not a folder"});
  add({"merge", "foreign", "--out", "m"}, {"'foreign' holds no report"});
  add({"merge", "old_rep", "--out", "m"}, {"'old_rep' is not the report of a shard run"});
  add({"merge", "--out", "m"}, {"dirs"});
  add({"merge", "mc_s0", "mc_s1"}, {"--out"});
  // The output size limit (about 3 x 10^8 rows of CSV), refused before any simulation.
  add_scenario("horizon = 1.5", "horizon = 10000.0",
               {"GB", "simulation.output_every", "--allow-large-output"});
  return c;
}

/// sim2.toml with a 1.5 s horizon.
std::string short_scenario_text() {
  std::string text = slurp(fs::path(PPFXT_SOURCE_DIR) / "scenarios" / "sim2.toml");
  const auto pos = text.find("horizon = 20.0");
  EXPECT_NE(pos, std::string::npos);
  text.replace(pos, 14, "horizon = 1.5");
  return text;
}

/// Every file below `dir` with its content (folders as "<dir>").
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    files[rel] = e.is_directory() ? std::string("<dir>") : slurp(e.path());
  }
  return files;
}

TEST(BadInput, EveryCaseExitsTwoNamesTheParameterAndWritesNothing) {
  const std::vector<BadInput> all = cases();
  EXPECT_GE(all.size(), 100u);
  const std::string scenario = short_scenario_text();
  for (const auto& bad : all) {
    std::string line;
    for (const auto& a : bad.args) line += " '" + a + "'";
    SCOPED_TRACE("ppfxt" + line + (bad.from.empty() ? "" : " with " + bad.to));
    TempDir dir;
    std::ofstream(dir.path / "a_file") << "not a folder\n";
    fs::create_directories(dir.path / "foreign");
    std::ofstream(dir.path / "foreign" / "notes.txt") << "the user's own file\n";
    fs::create_directories(dir.path / "old_sim");
    std::ofstream(dir.path / "old_sim" / "summary.json") << "{}\n";
    fs::create_directories(dir.path / "old_rep" / "figures");
    std::ofstream(dir.path / "old_rep" / "verification.json") << "{}\n";
    std::ofstream(dir.path / "short.toml") << scenario;
    for (int k = 0; k < 2; ++k) {
      const std::string index = std::to_string(k);
      const fs::path shard = dir.path / std::string("mc_s").append(index);
      fs::create_directories(shard);
      std::ofstream(shard / "montecarlo.json") << nlohmann::json{
          {"tool", "ppfxt"},
          {"version", "0"},
          {"scenario", "sim2"},
          {"source", "short.toml"},
          {"scenario_fnv1a", "0"},
          {"seed", k + 1},
          {"runs", 2},
          {"laws", {"proposed"}},
          {"shard", std::string(index).append("/2")}}.dump();
    }
    std::string expect_line;
    if (!bad.model.empty()) std::ofstream(dir.path / "evil.toml") << bad.model;
    ::setenv("PPFXT_CACHE_DIR", (dir.path / "kernel_cache").c_str(), 1);
    if (!bad.from.empty()) {
      std::string text = scenario;
      if (!bad.model.empty()) {  // the model gives the funnel: the pf line becomes a comment
        const auto pf = text.find("pf = \"exp\"");
        ASSERT_NE(pf, std::string::npos);
        text.replace(pf, 10, "# pf: model");
      }
      const auto pos = text.find(bad.from);
      ASSERT_NE(pos, std::string::npos) << bad.from;
      text.replace(pos, bad.from.size(), bad.to);
      // The line of the edit's last line (an inserted key is on the line after its anchor).
      const std::size_t last_nl = bad.to.rfind('\n');
      const std::size_t last = pos + (last_nl == std::string::npos ? 0 : last_nl + 1);
      const long line_no =
          1 + std::count(text.begin(), text.begin() + static_cast<long>(last), '\n');
      std::ofstream(dir.path / "bad.toml") << text;
      expect_line = "bad.toml:" + std::to_string(line_no);
    }
    const auto before = snapshot(dir.path);
    const auto res = run_ppfxt(bad.args, dir.path);
    EXPECT_EQ(res.exit_code, 2) << res.err;
    EXPECT_TRUE(res.out.empty()) << res.out;
    for (const auto& e : bad.expect) EXPECT_NE(res.err.find(e), std::string::npos) << res.err;
    // The size limit is not a line's fault: no line is asked of it.
    if (!expect_line.empty() && bad.to != "horizon = 10000.0") {
      EXPECT_NE(res.err.find(expect_line), std::string::npos) << res.err;
    }
    EXPECT_EQ(snapshot(dir.path), before);
    EXPECT_FALSE(fs::exists("/tmp/pwned"));
  }
  ::unsetenv("PPFXT_CACHE_DIR");
}

TEST(BadInput, SettleEdgesInsideTheRangeAreComputedNotRefused) {
  // Inputs once refused or misread that are not bad: each is computed (exit 0) from its exact
  // value. p = 1 - 1e-17 rounds to 1 in double; from the exact rational, T2 (8) =
  // 1/(tau mu1 (1-p)) + 1/(tau mu2 (q-1)) = 2e17 + 1 exactly.
  TempDir dir;
  const auto near_one =
      run_ppfxt(with(with(kSettle, "--p", "0.99999999999999999"), "--q", "3"), dir.path);
  EXPECT_EQ(near_one.exit_code, 0) << near_one.err;
  EXPECT_NE(near_one.out.find("200000000000000001"), std::string::npos) << near_one.out;
  // --V0 inf is the default (V0 = infinity), spelled out.
  const auto inf = run_ppfxt(with(kSettle, "--V0", "inf"), dir.path);
  EXPECT_EQ(inf.exit_code, 0) << inf.err;
  EXPECT_EQ(inf.out, run_ppfxt(kSettle, dir.path).out);
  // The limits of the computed range themselves are inside it.
  for (const auto& args : {with(kSettle, "--p", "1e-300"), with(kSettle, "--mu3", "1e300"),
                           with(kSettle, "--V0", "1e-300")}) {
    SCOPED_TRACE(args.at(2) + " " + args.back());
    const auto res = run_ppfxt(args, dir.path);
    EXPECT_EQ(res.exit_code, 0) << res.err;
  }
  EXPECT_EQ(dir.entries(), 0u);
}

/// Runs `ppfxt args... <redirect>` in `cwd` through the shell; returns the exit code, and
/// stderr in `err`.
int run_with_stdout(const std::vector<std::string>& args, const std::string& redirect,
                    const fs::path& cwd, std::string& err) {
  const fs::path err_file = cwd / "stderr.txt";
  std::string cmd = "cd " + exe_test::shell_quote(cwd.string()) + " && ";
  cmd += exe_test::shell_quote(PPFXT_EXE);
  for (const auto& a : args) {
    cmd += ' ';
    cmd += exe_test::shell_quote(a);
  }
  cmd += ' ';
  cmd += redirect;
  cmd += " 2>" + exe_test::shell_quote(err_file.string()) + " </dev/null";
  const int status = std::system(cmd.c_str());
  err = slurp(err_file);
  fs::remove(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(BadInput, LostStandardOutputIsNotExitZero) {
  // A full disk (/dev/full) and a closed stdout: the result is lost, so the exit code says so.
  TempDir dir;
  const std::vector<std::vector<std::string>> commands{kSettle,
                                                       plus(kSettle, {"--json"}),
                                                       with(with(kEta, "--t", "2"), "--e1", "0.01"),
                                                       {"verify", "--list", "--only", "lemma1*"},
                                                       {"--help"},
                                                       {"settle", "--help"}};
  for (const auto& args : commands) {
    for (const char* redirect : {">/dev/full", ">&-"}) {
      std::string line;
      for (const auto& a : args) line += " " + a;
      SCOPED_TRACE("ppfxt" + line + " " + redirect);
      std::string err;
      EXPECT_EQ(run_with_stdout(args, redirect, dir.path, err), 2) << err;
      EXPECT_NE(err.find("cannot write the output to standard output"), std::string::npos) << err;
    }
  }
  EXPECT_EQ(dir.entries(), 0u);
}

TEST(BadInput, ReadOnlyFolderIsRefusedBeforeAnyWork) {
  // Tests run as root, for whom permission bits do not stop a write: an immutable folder
  // (chattr +i) does.
  TempDir dir;
  const fs::path ro = dir.path / "readonly";
  fs::create_directories(ro);
  if (std::system(("chattr +i " + exe_test::shell_quote(ro.string()) + " 2>/dev/null").c_str()) !=
      0) {
    GTEST_SKIP() << "chattr +i not available here";
  }
  std::ofstream(dir.path / "short.toml") << short_scenario_text();
  const std::vector<std::vector<std::string>> commands{
      with(kVerify, "--out", "readonly/rep"),   with(kVerify, "--out", "readonly/a/b"),
      with(kSimulate, "--out", "readonly/sim"), {"codegen", "--out", "readonly/cg"},
      {"codegen", "--out", "readonly"},         with(kVerify, "--out", "readonly"),
      with(kSimulate, "--out", "readonly")};
  for (const auto& args : commands) {
    SCOPED_TRACE(args.at(0) + " " + args.back());
    const auto before = snapshot(dir.path);
    const auto res = run_ppfxt(args, dir.path);
    EXPECT_EQ(res.exit_code, 2) << res.err;
    EXPECT_NE(res.err.find("--out: "), std::string::npos) << res.err;
    EXPECT_NE(res.err.find("readonly"), std::string::npos) << res.err;
    EXPECT_NE(res.err.find("Operation not permitted"), std::string::npos) << res.err;
    EXPECT_EQ(snapshot(dir.path), before);
  }
  EXPECT_EQ(std::system(("chattr -i " + exe_test::shell_quote(ro.string())).c_str()), 0);
}

TEST(BadInput, FullDiskIsExitTwoAndLeavesTheOldOutput) {
  // A small tmpfs is a full disk; mounting one needs privileges the test may not have.
  TempDir dir;
  const fs::path tiny = dir.path / "tiny";
  fs::create_directories(tiny);
  const std::string mount =
      "mount -t tmpfs -o size=64k tmpfs " + exe_test::shell_quote(tiny.string());
  if (std::system((mount + " 2>/dev/null").c_str()) != 0) GTEST_SKIP() << "cannot mount a tmpfs";
  std::ofstream(dir.path / "short.toml") << short_scenario_text();
  fs::create_directories(tiny / "sim");
  std::ofstream(tiny / "sim" / "summary.json") << "{\"earlier\": true}\n";
  {  // fill it up: every later write fails with ENOSPC
    std::ofstream filler(tiny / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (filler.write(block.data(), static_cast<std::streamsize>(block.size()))) {
    }
  }
  const auto before = snapshot(tiny);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"simulate", "../short.toml", "--out", "sim"},
           {"verify", "--only", "lemma1*", "--samples", "100", "--out", "rep"}}) {
    SCOPED_TRACE(args.at(0));
    const auto res = run_ppfxt(args, tiny);
    EXPECT_EQ(res.exit_code, 2) << res.err;
    EXPECT_NE(res.err.find("No space left on device"), std::string::npos) << res.err;
    EXPECT_EQ(snapshot(tiny), before);
  }
  EXPECT_EQ(std::system(("umount " + exe_test::shell_quote(tiny.string())).c_str()), 0);
}

}  // namespace
}  // namespace ppfxt::app
