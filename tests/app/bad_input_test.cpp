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

#include "numeric/report/report_digest.hpp"
#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

namespace fs = std::filesystem;
using namespace exe_test;  // tests/app/run_exe.hpp

/// One bad command line. `expect`: substrings that must all be in stderr. `scenario_edit`:
/// replaces `from` by `to` in the short Sim II scenario written as bad.toml; the message must
/// then name bad.toml and the line of the edit.
struct BadInput {
  std::vector<std::string> args;
  std::vector<std::string> expect;
  std::string from, to;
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

std::vector<BadInput> cases() {
  std::vector<BadInput> c;
  const auto add = [&](std::vector<std::string> args, std::vector<std::string> expect) {
    c.push_back({std::move(args), std::move(expect), "", ""});
  };
  const auto add_scenario = [&](std::string from, std::string to, std::vector<std::string> expect) {
    c.push_back({{"simulate", "bad.toml", "--out", "sim"},
                 std::move(expect),
                 std::move(from),
                 std::move(to)});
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
  // ---- issue 23, paths and shards: names from files, --out of every command, merge. ----
  // A figure name from a scenario is the file <name>.png in --out: one plain name or exit 2
  // (FILE:LINE): "../../../../etc/x" would be /etc/x.png, an absolute name or ".." escapes too.
  const std::string fig = "name = \"sim2_control_inputs\"";
  for (const char* bad : {"../../../../etc/x", "/etc/x", "..", ".", "a/b", "sub/../x", "./x"}) {
    add_scenario(fig, std::string("name = \"") + bad + "\"", {"figure.name", "--out"});
  }
  add_scenario(fig, "name = \"\"", {"figure.name", "is empty"});
  add_scenario(fig, "name = \".hidden\"", {"figure.name", "starts with '.'"});
  add_scenario(fig, "name = \"x\\u001b[31m\"", {"figure.name", "\\x1b"});
  add_scenario(fig, "name = \"x y\"", {"figure.name", "letters, digits"});
  add_scenario(fig, "name = \"" + std::string(4000, 'f') + "\"",
               {"figure.name", "4000 bytes long"});
  add_scenario(fig, "name = \"lyapunov_40\"", {"figure.name", "simulate draws itself"});
  add_scenario(fig, "name = \"fig3_tracking_errors\"",
               {"figure.name", "another [[figure]]", "unique"});
  // Run names are file names too (<run>.csv, worst_<run>.csv, envelope_<run>.png).
  add_scenario("name = \"no_pf\"", "name = \".no_pf\"", {"run.name", "starts with '.'"});
  add_scenario("name = \"no_pf\"", "name = \"" + std::string(4000, 'r') + "\"",
               {"run.name", "4000 bytes long"});
  add_scenario("name = \"no_pf\"", "name = \"proposed\"", {"run.name", "another [[run]]"});
  // --out a symbolic link (fixture link_out -> victim/): refused by every command, nothing written
  // where it points.
  const std::string model = std::string(PPFXT_SOURCE_DIR) + "/models/exp_ubf29.toml";
  for (const auto& args :
       std::vector<std::vector<std::string>>{with(kVerify, "--out", "link_out"),
                                             with(kSimulate, "--out", "link_out"),
                                             {"codegen", "--out", "link_out"},
                                             {"codegen", "--model", model, "--out", "link_out"},
                                             {"model", "check", model, "--out", "link_out"}}) {
    add(args, {"--out", "link_out", "is a symbolic link"});
  }
  // codegen and model check refuse a folder holding a file they do not write, as the others do.
  add({"codegen", "--out", "foreign"}, {"--out", "notes.txt", "would delete it"});
  add({"codegen", "--out", "old_sim"}, {"--out", "summary.json", "would delete it"});
  add({"model", "check", model, "--out", "foreign"}, {"--out", "notes.txt", "would delete it"});
  add({"model", "check", model, "--out", "old_sim"}, {"--out", "summary.json"});
  add({"model", "check", model, "--out", "a_file"}, {"--out", "a_file", "is a file"});
  add({"model", "check", model, "--out", "."}, {"--out", "current folder"});
  // A model whose name (a C identifier) makes a file name past NAME_MAX (fixture long_name.toml:
  // models/exp_ubf29.toml named with 300 letters): refused naming the model file.
  add({"codegen", "--model", "long_name.toml", "--out", "cg"},
      {"long_name.toml", "name", "300 bytes long"});
  // An --out too long for the staging folder and the files below it.
  const std::string deep = [] {
    std::string d;
    for (int i = 0; i < 40; ++i) d += std::string(99, 'd') + "/";
    return d + "out";
  }();
  for (const auto& out : {std::string(4000, 'o'), std::string(201, 'o'), deep}) {
    add(with(kVerify, "--out", out), {"--out", "bytes"});
    add(with(kSimulate, "--out", out), {"--out", "bytes"});
    add({"codegen", "--out", out}, {"--out", "bytes"});
    add({"model", "check", model, "--out", out}, {"--out", "bytes"});
  }
  // 33 folders to create on the way (more than the interrupt handler's 32 slots).
  std::string many;
  for (int i = 0; i < 33; ++i) many += "a/";
  add(with(kVerify, "--out", many + "rep"), {"--out", "33 folders created on the way"});
  add(with(kSimulate, "--out", many + "sim"), {"--out", "33 folders created on the way"});
  // montecarlo: a shard that would hold no run.
  add({"montecarlo", "short.toml", "--runs", "3", "--shard", "4/5", "--out", "mc"},
      {"--shard", "3 runs", "5 shards", "would hold no run"});
  add({"montecarlo", "short.toml", "--runs", "1", "--shard", "1/2", "--out", "mc"},
      {"--shard", "would hold no run"});
  // merge: a folder that is a symbolic link loop (fixture loop -> loop).
  add({"merge", "loop", "--out", "m"}, {"'loop' cannot be read", "symbolic links"});
  add({"merge", "mc_s0", "loop", "--out", "m"}, {"'loop' cannot be read"});
  // merge: shards whose digest does not match (mc_s1_edited: seed changed after sealing) or that
  // have none (mc_unsealed), each named.
  add({"merge", "mc_s0", "mc_s1_edited", "--out", "m"},
      {"'mc_s1_edited' does not match its digest"});
  add({"merge", "mc_unsealed", "mc_s1_ok", "--out", "m"}, {"'mc_unsealed' has no digest"});
  // ---- end of the issue 23 paths block ----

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
    const std::string rel = e.path().lexically_relative(dir).string();
    if (e.is_symlink()) {  // not followed (a link may loop)
      files[rel] = "<link " + fs::read_symlink(e.path()).string() + ">";
      continue;
    }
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
    // Shard reports of montecarlo (no records): mc_s0 = 0/2 seed 1, mc_s1 = 1/2 seed 2, each
    // sealed with its digest; mc_s1_ok = 1/2 seed 1; mc_s1_edited = mc_s1_ok with its seed
    // changed after sealing; mc_unsealed = mc_s0 without its digest.
    const auto shard_report = [&](const std::string& name, int k, int seed, bool seal,
                                  int edited_seed) {
      const fs::path shard = dir.path / name;
      fs::create_directories(shard);
      nlohmann::json j{{"tool", "ppfxt"},
                       {"version", "0"},
                       {"scenario", "sim2"},
                       {"source", "short.toml"},
                       {"scenario_fnv1a", "0"},
                       {"seed", seed},
                       {"runs", 2},
                       {"laws", {"proposed"}},
                       {"shard", std::to_string(k).append("/2")}};
      if (seal) numeric::seal_report(j);
      if (edited_seed != 0) j["seed"] = edited_seed;
      std::ofstream(shard / "montecarlo.json") << j.dump();
    };
    shard_report("mc_s0", 0, 1, true, 0);
    shard_report("mc_s1", 1, 2, true, 0);
    shard_report("mc_s1_ok", 1, 1, true, 0);
    shard_report("mc_s1_edited", 1, 1, true, 7);
    shard_report("mc_unsealed", 0, 1, false, 0);
    {
      std::string m = slurp(fs::path(PPFXT_SOURCE_DIR) / "models" / "exp_ubf29.toml");
      const std::string name = "name = \"exp_ubf29\"";
      m.replace(m.find(name), name.size(), "name = \"" + std::string(300, 'n') + "\"");
      std::ofstream(dir.path / "long_name.toml") << m;
    }
    fs::create_directories(dir.path / "victim");
    fs::create_directory_symlink("victim", dir.path / "link_out");
    fs::create_directory_symlink("loop", dir.path / "loop");
    std::string expect_line;
    if (!bad.from.empty()) {
      std::string text = scenario;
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
  }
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
