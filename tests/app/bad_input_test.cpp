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
#include <iterator>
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
/// then name bad.toml and the line of the edit. `model`: the text of the model file evil.toml
/// written beside it (with `from`, bad.toml's law is that model and its pf line a comment).
struct BadInput {
  std::vector<std::string> args;
  std::vector<std::string> expect;
  std::string from, to;
  std::string model{};
  /// The message names bad.toml and the line of the edit (false: a refusal that is no line's
  /// fault, such as a drawn run of a campaign or the output size).
  bool names_line = true;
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

/// The montecarlo command on bad.toml (the short Sim II scenario with its [montecarlo] section).
const std::vector<std::string> kMonteCarloBad{"montecarlo", "bad.toml", "--runs",
                                              "2",          "--out",    "mc"};
const std::vector<std::string> kMonteCarlo{"montecarlo", "short.toml", "--runs",
                                           "2",          "--out",      "mc"};

/// Hostile values (huge, tiny, negative, NaN, infinite, of the wrong type, very long, with
/// control bytes) in every section of a scenario file, on the command lines of every command,
/// and inputs that must not crash ppfxt (SIGSEGV), end it with an internal error (exit 3) or
/// be read as something else.
void add_hostile_numbers(std::vector<BadInput>& c) {
  const auto add = [&](std::vector<std::string> args, std::vector<std::string> expect) {
    c.push_back({std::move(args), std::move(expect), "", ""});
  };
  const auto sim = [&](std::string from, std::string to, std::vector<std::string> expect) {
    c.push_back({{"simulate", "bad.toml", "--out", "sim"},
                 std::move(expect),
                 std::move(from),
                 std::move(to)});
  };
  const auto mc = [&](std::string from, std::string to, std::vector<std::string> expect) {
    c.push_back({kMonteCarloBad, std::move(expect), std::move(from), std::move(to)});
  };

  // --- [simulation] sizes whose horizon / step rows cannot be reserved.
  sim("horizon = 1.5", "horizon = 1e-300", {"simulation.step", "simulation.horizon = 1e-300"});
  sim("step = 1e-4", "step = 1e-300", {"simulation.step", "steps", "1e+10"});
  sim("step = 1e-4", "step = 1e-12", {"simulation.step", "steps"});
  mc("step = 1e-4", "step = 1e-300", {"simulation.step", "steps"});
  mc("horizon = 1.5", "horizon = 1e-300", {"simulation.step", "simulation.horizon"});
  // --- A law not finite at t = 0: the input that makes it so is named.
  sim("Ts = 1.2", "Ts = 1e-300", {"funnel.Ts", "= 1e-300", "fail at t = 0", "run 'proposed'"});
  sim("c1 = 0.2", "c1 = 1e300", {"law.c1", "= 1e+300", "fail at t = 0"});
  sim("x2 = 0.0", "x2 = 1e300", {"initial.x2", "= 1e+300", "fail at t = 0"});
  sim("omega = 0.94247779607693797", "omega = 1e300", {"reference.omega", "fail at t = 0"});
  mc("Ts = 1.2", "Ts = 1e-300", {"funnel.Ts", "fail at t = 0"});
  mc("c1 = 0.2", "c1 = 1e300", {"law.c1", "fail at t = 0"});
  mc("x2 = 0.0", "x2 = 1e300", {"initial.x2", "fail at t = 0"});
  mc("omega = 0.94247779607693797", "omega = 1e300", {"reference.omega", "fail at t = 0"});
  // --- A normal whose mean is far outside [lo, hi] (beyond boost's erfc_inv).
  mc("mean = 0.3, sd = 0.05", "mean = 30.0, sd = 0.05",
     {"montecarlo.d_amp.mean", "cannot be drawn"});
  mc("mean = 0.3, sd = 0.05", "mean = -30.0, sd = 0.05",
     {"montecarlo.d_amp.mean", "cannot be drawn"});
  mc("mean = 0.3, sd = 0.05", "mean = 1e300, sd = 1e-300",
     {"montecarlo.d_amp.mean", "cannot be drawn"});

  // --- [simulation]: NaN, infinities, wrong types, integers out of range.
  sim("horizon = 1.5", "horizon = nan", {"simulation.horizon", "0 < horizon"});
  sim("horizon = 1.5", "horizon = inf", {"simulation.horizon"});
  sim("horizon = 1.5", "horizon = -inf", {"simulation.horizon"});
  sim("horizon = 1.5", "horizon = true", {"simulation.horizon", "must be a number"});
  sim("horizon = 1.5", "horizon = [1.5]", {"simulation.horizon", "must be a number"});
  sim("horizon = 1.5", "horizon = { t = 1.5 }", {"simulation.horizon", "must be a number"});
  sim("horizon = 1.5", "horizon = 1979-05-27", {"simulation.horizon", "must be a number"});
  sim("horizon = 1.5", "horizon = 1e400", {"bad.toml"});
  sim("step = 1e-4", "step = nan", {"simulation.step"});
  sim("step = 1e-4", "step = -1e-4", {"simulation.step"});
  sim("step = 1e-4", "step = 0.2", {"simulation.step", "0.1"});
  sim("step = 1e-4", "step = \"1e-4\"", {"simulation.step", "must be a number"});
  sim("step = 1e-4", "step = 5e-324", {"simulation.step"});
  sim("output_every = 20", "output_every = -1", {"simulation.output_every"});
  sim("output_every = 20", "output_every = 1000001", {"simulation.output_every"});
  sim("output_every = 20", "output_every = 9223372036854775807", {"simulation.output_every"});
  sim("output_every = 20", "output_every = 99999999999999999999", {"bad.toml"});
  sim("output_every = 20", "output_every = \"20\"", {"simulation.output_every", "integer"});
  sim("abs_tol = 1e-8", "abs_tol = 0.0", {"simulation.abs_tol"});
  sim("abs_tol = 1e-8", "abs_tol = nan", {"simulation.abs_tol"});
  sim("rel_tol = 1e-8", "rel_tol = -1e-8", {"simulation.rel_tol"});
  sim("rel_tol = 1e-8", "rel_tol = inf", {"simulation.rel_tol"});
  sim("max_halvings = 12", "max_halvings = 41", {"simulation.max_halvings"});
  sim("max_halvings = 12", "max_halvings = -1", {"simulation.max_halvings"});
  sim("max_halvings = 12", "max_halvings = 1.5", {"simulation.max_halvings", "integer"});
  sim("integrator = \"rk4\"", "integrator = \"\"", {"simulation.integrator"});
  sim("integrator = \"rk4\"", "integrator = 4", {"simulation.integrator"});
  sim("integrator = \"rk4\"", "integrator = \"RK4\"", {"simulation.integrator"});

  // --- [plant].
  for (const char* bad : {"0.0", "-0.91", "nan", "inf", "-inf", "\"0.91\"", "false"}) {
    sim("J_alpha = 0.91", std::string("J_alpha = ") + bad, {"plant.J_alpha"});
  }
  sim("L_a = 0.6604", "L_a = 0.0", {"plant.L_a"});
  sim("L_a = 0.6604", "L_a = inf", {"plant.L_a"});
  sim("m_body = 1.15", "m_body = -1.15", {"plant.m_body"});
  sim("m_counterweight = 1.87", "m_counterweight = -1.0", {"plant.m_counterweight"});
  sim("L_w = 0.4699", "L_w = nan", {"plant.L_w"});
  sim("g = 9.81", "g = 0.0", {"plant.g"});
  sim("g = 9.81", "g = -9.81", {"plant.g"});
  sim("d_amp = 0.3", "d_amp = -0.3", {"plant.d_amp"});
  sim("d_amp = 0.3", "d_amp = nan", {"plant.d_amp"});
  sim("d_freq = 2.0", "d_freq = -2.0", {"plant.d_freq"});
  sim("d_freq = 2.0", "d_freq = inf", {"plant.d_freq"});
  sim("saturate = false", "saturate = \"no\"", {"plant.saturate", "true or false"});
  sim("saturate = false", "saturate = 0", {"plant.saturate", "true or false"});
  sim("K_f = 0.22", "K_f = 0.0", {"plant.K_f"});
  sim("V_max = 24.0", "V_max = -24.0", {"plant.V_max"});
  sim("V_max = 24.0", "V_max = nan", {"plant.V_max"});

  // --- [initial], [reference].
  for (const char* bad : {"2.0", "-1.7", "nan", "inf", "1e300"}) {
    sim("x1 = -0.41887902047863906", std::string("x1 = ") + bad, {"initial.x1"});
  }
  sim("x2 = 0.0", "x2 = nan", {"initial.x2"});
  sim("x2 = 0.0", "x2 = -inf", {"initial.x2"});
  sim("x2 = 0.0", "x2 = -1e300", {"initial.x2", "fail at t = 0"});
  sim("amplitude = 0.17453292519943295", "amplitude = nan", {"reference.amplitude"});
  sim("amplitude = 0.17453292519943295", "amplitude = inf", {"reference.amplitude"});
  sim("omega = 0.94247779607693797", "omega = -inf", {"reference.omega"});
  sim("phase = -1.5707963267948966", "phase = nan", {"reference.phase"});

  // --- [funnel].
  for (const char* key : {"delta_l", "delta_u", "einf_l", "einf_u"}) {
    for (const char* bad : {"0.0", "nan", "inf"}) {
      const std::string from = std::string(key) + (key[0] == 'd' ? " = 0.05" : " = 0.01");
      sim(from, std::string(key) + " = " + bad, {std::string("funnel.") + key});
    }
  }
  sim("Ts = 1.2", "Ts = nan", {"funnel.Ts"});
  sim("Ts = 1.2", "Ts = inf", {"funnel.Ts"});
  sim("Ts = 1.2", "Ts = -1.2", {"funnel.Ts"});
  sim("pf = \"exp\"", "pf = \"\"", {"funnel.pf"});
  sim("pf = \"exp\"", "pf = 1", {"funnel.pf"});
  sim("a_l = 1.0", "a_l = -1.0", {"funnel.a_l"});
  sim("b_l = 1.0", "b_l = nan", {"funnel.b_l"});

  // --- [law]: the barrier, the exact ratios, the gains.
  sim("c1 = 0.2", "c1 = 0.0", {"law.c1"});
  sim("c1 = 0.2", "c1 = nan", {"law.c1"});
  sim("c2 = 0.2            #", "c2 = -0.2 #", {"law.c2"});
  sim("c2 = 0.2            #", "c2 = inf #", {"law.c2"});
  for (const char* bad : {"\"1/0\"", "\"0/1\"", "\"-1/7\"", "\"1/7/7\"", "\"\"", "\"0x1/7\"",
                          "\"99999999999999999999/7\"", "\"1 / 7e0\"", "0", "-7", "[1, 7]"}) {
    sim("m = \"1/7\"", std::string("m = ") + bad, {"law.m"});
  }
  sim("n = \"1/7\"", "n = \"2/7\"", {"law.n", "odd"});
  sim("p = \"3/5\"", "p = \"1/1\"", {"law.p"});
  sim("p = \"3/5\"", "p = \"1/3\"", {"law.p"});
  sim("q = \"5/3\"", "q = \"1/1\"", {"law.q"});
  sim("q = \"5/3\"", "q = \"3/5\"", {"law.q"});
  sim("q = \"5/3\"", "q = \"5/2\"", {"law.q", "odd"});
  for (const char* key : {"k11", "k12", "k21", "k22", "delta1", "epsilon1", "delta2", "epsilon2",
                          "lambda1", "lambda3", "k1f", "k2f", "mu_f"}) {
    // Each key's first occurrence in sim2.toml is its own line in [law].
    const std::string line = std::string("\n") + key + " = ";
    c.push_back({{"simulate", "bad.toml", "--out", "sim"},
                 {std::string("law.") + key},
                 line,
                 line + "-1.0 #"});
  }
  sim("omega_hat_0 = 0.0", "omega_hat_0 = nan", {"law.omega_hat_0"});
  sim("zeta1_0 = 0.0", "zeta1_0 = inf", {"law.zeta1_0"});
  sim("zeta2_0 = 0.0", "zeta2_0 = -inf", {"law.zeta2_0"});
  sim("z2_reading = \"z1\"", "z2_reading = \"z3\"", {"law.z2_reading"});
  sim("ubf = \"ubf29\"", "ubf = \"\"", {"law.ubf"});
  sim("ubf = \"ubf29\"", "ubf = \"ubf29\"\nmodel = \"\"", {"law.model"});
  sim("ubf = \"ubf29\"", "ubf = \"ubf29\"\nmodel = 5", {"law.model"});

  // --- [cfb].
  sim("k1 = 3.0", "k1 = 0.0", {"cfb.k1"});
  sim("k2 = 6.0", "k2 = nan", {"cfb.k2"});
  sim("zeta_c = 0.9", "zeta_c = -0.9", {"cfb.zeta_c"});
  sim("omega_c = 50.0", "omega_c = inf", {"cfb.omega_c"});

  // --- The structure of the file: TOML errors, missing or repeated sections and keys, wrong
  // types, very long and non-printable text.
  sim("[plant]", "[plant]\n[plant]", {"bad.toml"});
  sim("g = 9.81", "g = 9.81\ng = 9.81", {"bad.toml"});
  c.push_back({{"simulate", "bad.toml", "--out", "sim"},
               {"bad.toml:1: initial: is missing"},
               "[initial]",
               "[initial_state]",
               "",
               false});
  sim("omega = 0.94247779607693797", "omega = 0.94247779607693797\nomega = 1.0", {"bad.toml"});
  sim("[cfb]", "[[cfb]]", {"cfb"});
  sim("name = \"no_pf\"", "name = \"proposed\"", {"run.name", "unique"});
  sim("name = \"proposed\"", "name = \"\"", {"run.name"});
  sim("name = \"proposed\"", "name = \"../proposed\"", {"run.name"});
  sim("name = \"proposed\"", "name = \"pro\\u001b[31mposed\"", {"run.name", "pro\\x1b[31mposed"});
  sim("name = \"proposed\"", "name = \"pro\\u0007posed\"", {"run.name", "pro\\x07posed"});
  sim("name = \"proposed\"", "name = \"pro\\u009bposed\"", {"run.name", "pro\\xc2\\x9bposed"});
  // 10^5 characters crashed std::regex (SIGSEGV): refused by their length first.
  sim("name = \"proposed\"", "name = \"" + std::string(100000, 'p') + "\"",
      {"run.name", "100000 bytes"});
  sim("m = \"1/7\"", "m = \"" + std::string(100000, '1') + "/7\"", {"law.m", "characters"});
  sim("name = \"proposed\"", "name = 5", {"run.name", "must be a string"});
  sim("name = \"sim2\"", "name = \"sim2\"\n" + std::string(5000, 'k') + " = 1",
      {"scenario.kkkk", "unknown key"});
  sim("name = \"sim2\"", "name = \"sim2\"\nx = \"\xff\xfe\"", {"bad.toml"});
  sim("name = \"sim2\"", "name = \"sim2\"\nx = " + std::string(2000, '[') + std::string(2000, ']'),
      {"bad.toml"});
  sim("name = \"sim2\"",
      "name = \"sim2\"\nx = " +
          [] {
            std::string t;
            for (int i = 0; i < 2000; ++i) t += "{a=";
            t += "1";
            for (int i = 0; i < 2000; ++i) t += "}";
            return t;
          }(),
      {"bad.toml"});
  sim("controller = \"proposed\"", "controller = \"proposed\"\nfunnel = 5", {"funnel", "table"});
  sim("controller = \"proposed\"", "controller = \"proposed\"\nlaw = { c1 = -1.0 }",
      {"run.proposed.law.c1"});
  sim("controller = \"proposed\"", "controller = \"proposed\"\nlaw = { bogus = 1 }",
      {"run.proposed.law.bogus", "unknown key"});
  sim("controller = \"proposed\"", "controller = \"proposed\"\ncfb = { k1 = nan }",
      {"run.proposed.cfb.k1"});
  sim("controller = \"proposed\"", "controller = \"proposed\"\nfunnel = { Ts = 1e-300 }",
      {"run.proposed.funnel.Ts", "fail at t = 0"});
  sim("controller = \"proposed\"", "controller = \"proposed\"\nlaw = { c1 = 1e300 }",
      {"run.proposed.law.c1", "fail at t = 0"});
  sim("runs = [\"proposed\"]", "runs = []", {"runs"});
  sim("runs = [\"proposed\"]", "runs = \"proposed\"", {"runs"});
  sim("kind = \"u1\"", "kind = \"\"", {"kind"});
  sim("kind = \"u1\"", "kind = \"u1\"\nt_max = -1.0", {"figure.t_max"});
  sim("kind = \"u1\"", "kind = \"u1\"\nt_max = nan", {"figure.t_max"});

  // --- [montecarlo]: distributions, ranges, noise.
  mc("J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }",
     "J_alpha = { dist = \"cauchy\", lo = 0.82, hi = 1.0 }", {"montecarlo.J_alpha.dist"});
  mc("J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }",
     "J_alpha = { dist = \"uniform\", lo = 1.0, hi = 0.82 }", {"montecarlo.J_alpha.hi"});
  mc("J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }",
     "J_alpha = { dist = \"uniform\", lo = 0.82, hi = 0.82 }", {"montecarlo.J_alpha.hi"});
  mc("J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }",
     "J_alpha = { dist = \"uniform\", lo = 0.0, hi = 1.0 }", {"montecarlo.J_alpha.lo"});
  mc("J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }",
     "J_alpha = { dist = \"uniform\", lo = nan, hi = 1.0 }", {"montecarlo.J_alpha.lo"});
  mc("J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }",
     "J_alpha = { dist = \"uniform\", lo = 0.82, hi = inf }", {"montecarlo.J_alpha.hi"});
  mc("J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }",
     "J_alpha = { dist = \"uniform\", lo = 0.82 }", {"montecarlo.J_alpha.hi", "missing"});
  mc("J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }", "J_alpha = { lo = 0.82, hi = 1.0 }",
     {"montecarlo.J_alpha.dist", "missing"});
  mc("J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }",
     "J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0, sd = 1.0 }",
     {"montecarlo.J_alpha.sd", "unknown key"});
  mc("J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }", "J_alpha = 0.91",
     {"montecarlo.J_alpha", "must be a table"});
  mc("d_freq = { dist = \"log_uniform\", lo = 0.63, hi = 6.3 }",
     "d_freq = { dist = \"log_uniform\", lo = 0.0, hi = 6.3 }", {"montecarlo.d_freq.lo"});
  mc("mean = 0.3, sd = 0.05", "mean = 0.3, sd = 0.0", {"montecarlo.d_amp.sd"});
  mc("mean = 0.3, sd = 0.05", "mean = 0.3, sd = -0.05", {"montecarlo.d_amp.sd"});
  mc("mean = 0.3, sd = 0.05", "mean = nan, sd = 0.05", {"montecarlo.d_amp.mean"});
  mc("mean = 0.3, sd = 0.05", "mean = 0.3, sd = inf", {"montecarlo.d_amp.sd"});
  mc("mean = 0.3, sd = 0.05", "sd = 0.05", {"montecarlo.d_amp.mean", "missing"});
  mc("x1 = { dist = \"uniform\", lo = -0.52, hi = -0.32 }",
     "x1 = { dist = \"uniform\", lo = -2.0, hi = -0.32 }", {"montecarlo.x1.lo"});
  mc("x1 = { dist = \"uniform\", lo = -0.52, hi = -0.32 }",
     "x1 = { dist = \"uniform\", lo = -0.52, hi = 1e300 }", {"montecarlo.x1.hi"});
  mc("noise_x1 = 1e-4", "noise_x1 = -1e-4", {"montecarlo.noise_x1"});
  mc("noise_x1 = 1e-4", "noise_x1 = nan", {"montecarlo.noise_x1"});
  mc("noise_x1 = 1e-4", "noise_x1 = inf", {"montecarlo.noise_x1"});
  mc("noise_x2 = 1e-3", "noise_x2 = -inf", {"montecarlo.noise_x2"});
  mc("noise_period = 1e-3", "noise_period = 0.0", {"montecarlo.noise_period"});
  mc("noise_period = 1e-3", "noise_period = 1e-300",
     {"montecarlo.noise_period", "simulation.step"});
  mc("noise_period = 1e-3", "noise_period = 5e-5", {"montecarlo.noise_period", "simulation.step"});
  const std::string mc_runs = "quantisation).\nruns = [\"proposed\", \"no_pf\", \"cfb\"]";
  mc(mc_runs, "quantisation).\nruns = []", {"montecarlo.runs"});
  mc(mc_runs, "quantisation).\nruns = [\"nobody\"]", {"montecarlo.runs", "nobody"});
  mc(mc_runs, "quantisation).\nruns = [1]", {"montecarlo.runs"});
  mc(mc_runs, "quantisation).\nruns = \"proposed\"", {"montecarlo.runs"});
  mc("noise_x1 = 1e-4", "noise_x1 = 1e-4\nbogus = 1", {"montecarlo.bogus", "unknown key"});
  // A drawn start where the law fails at t = 0: the run, its draw and the range to narrow.
  c.push_back({kMonteCarloBad,
               {"montecarlo run 0", "x2(0) = 1", "fails at t = 0", "montecarlo.x2"},
               "noise_x1 = 1e-4",
               "noise_x1 = 1e-4\nx2 = { dist = \"uniform\", lo = 1e300, hi = 1.1e300 }",
               "",
               false});
  c.push_back({plus(with(kSimulate, "--out", "sim"), {"--montecarlo-run", "0"}),
               {"montecarlo run 0", "fails at t = 0", "montecarlo.x2"},
               "",
               "",
               "",
               false});
  c.back().args[1] = "bad.toml";
  c.back().from = "noise_x1 = 1e-4";
  c.back().to = "noise_x1 = 1e-4\nx2 = { dist = \"uniform\", lo = -1.1e300, hi = -1e300 }";

  // --- montecarlo: the command line.
  for (const char* bad : {"0", "-1", "1.5", "abc", "", "10000001", "0x10"}) {
    add(with(kMonteCarlo, "--runs", bad), {"--runs"});
  }
  for (const char* bad : {"-1", "x", "18446744073709551616"}) {
    add(with(kMonteCarlo, "--seed", bad), {"--seed"});
  }
  for (const char* bad : {"2/2", "0/0", "-1/2", "a/b", "1"}) {
    add(with(kMonteCarlo, "--shard", bad), {"--shard"});
  }
  for (const char* bad : {"-1", "99999", "x"}) {
    add(with(kMonteCarlo, "--threads", bad), {"--threads"});
  }
  for (const char* bad : {"sse", "", "AVX2"}) add(with(kMonteCarlo, "--lanes", bad), {"--lanes"});
  add(with(kMonteCarlo, "--out", "a_file"), {"--out", "a_file"});
  add(with(kMonteCarlo, "--out", "foreign"), {"--out", "notes.txt"});
  add(with(kMonteCarlo, "--out", "."), {"--out", "current folder"});
  add(with(kMonteCarlo, "--out", "/proc/ppfxt_bad_input"), {"--out", "/proc/ppfxt_bad_input"});
  add({"montecarlo", "missing.toml", "--runs", "2", "--out", "mc"}, {"missing.toml"});
  add({"montecarlo", "foreign", "--runs", "2", "--out", "mc"}, {"foreign"});
  add({"montecarlo", "short.toml", "--out", "mc"}, {"--runs"});
  add({"montecarlo", "short.toml", "--runs", "2"}, {"--out"});
  add(plus(kMonteCarlo, {"--bogus"}), {"--bogus"});
  add(plus(kMonteCarlo, {"extra"}), {"extra"});
  mc("[montecarlo]", "[montecarlo_off]", {"montecarlo_off", "unknown key"});

  // --- simulate --montecarlo-run and --lanes.
  for (const char* bad : {"-1", "x", "1.5", "18446744073709551616"}) {
    add(plus(kSimulate, {"--montecarlo-run", bad}), {"--montecarlo-run"});
  }
  add(plus(kSimulate, {"--montecarlo-run", "0", "--seed", "x"}), {"--seed"});
  add(plus(kSimulate, {"--lanes", "sse"}), {"--lanes"});

  // --- The command line of the other commands: NaN, infinities, empty and control bytes.
  add(with(kEta, "--t", "nan"), {"--t"});
  add(with(kEta, "--t", "inf"), {"--t"});
  add(with(kEta, "--e1", "nan"), {"--e1"});
  add(with(kEta, "--Ts", "inf"), {"--Ts"});
  add(with(kEta, "--Ts", "nan"), {"--Ts"});
  add(with(kEta, "--c1", "nan"), {"--c1"});
  add(with(kEta, "--c2", "1/0"), {"--c2"});
  add(with(kEta, "--ubf", ""), {"--ubf"});
  add(with(kEta, "--pf", ""), {"--pf"});
  add(with(kEta, "--delta-l", "inf"), {"--delta-l"});
  add(with(kSettle, "--p", ""), {"--p"});
  add(with(kSettle, "--q", "inf"), {"--q"});
  add(with(kSettle, "--mu1", "1/0"), {"--mu1"});
  add(with(kSettle, "--mu2", "nan"), {"--mu2"});
  add(with(kSettle, "--tau", "0x1p-1"), {"--tau"});
  add(with(kSettle, "--p", "3/5\x1b[2J"), {"--p", "\\e[2J"});
  add(with(kVerify, "--only", "lemma\x07*"), {"--only", "lemma\\a*"});
  add({"frobnicate\x1b]0;owned\x07"}, {"'frobnicate\\e]0;owned\\a' is not a subcommand"});
  add({"--bogus\x1b[31m"}, {"--bogus\\e[31m"});
  add(plus(kVerify, {"--bogus\x1b[31m"}), {"\\e[31m"});
  // 10^5 digits crashed std::regex (SIGSEGV) in every number flag: refused by their length.
  add(with(kSettle, "--p", "0." + std::string(100000, '3')), {"--p", "100002 characters"});
  add(with(kVerify, "--samples", std::string(100000, '1')), {"--samples", "characters"});
  add(with(kVerify, "--shard", std::string(100000, '1') + "/2"), {"--shard", "characters"});
  add(with(kEta, "--t", std::string(100000, '1')), {"--t", "characters"});
  add(with(kMonteCarlo, "--runs", std::string(100000, '1')), {"--runs", "characters"});
  add({"codegen", "--out", "cg", "--lang", ""}, {"--lang"});
  add({"codegen", "--out", ""}, {"--out"});
  add({"certify", "--only", ""}, {"--only"});
  add({"merge", "a_file", "--out", "m"}, {"a_file"});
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

/// Claim files (numeric/claim_files/claim_file.hpp) through `check`: each refused with
/// evil.toml:LINE (and the column for an expression), nothing written into --out.
void add_claim_files(std::vector<BadInput>& c) {
  const std::string good =
      "[variables]\n"
      "x = { domain = \"(0, inf)\" }\n"
      "[[claim]]\n"
      "id = \"a\"\n"
      "source = \"s\"\n"
      "inequality = \"log(x) <= x - 1\"\n";
  const auto add_claims = [&](const std::string& from, const std::string& to,
                              std::vector<std::string> expect) {
    std::string text = good;
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) text.replace(pos, from.size(), to);
    c.push_back({{"check", "evil.toml", "--out", "ck"}, std::move(expect), "", "", text});
  };
  add_claims("log(x)", "gamma(x)", {"evil.toml:6:15:", "'gamma' is not one of the grammar"});
  add_claims("log(x)", "log(z)", {"evil.toml:6:19:", "unknown symbol 'z'"});
  add_claims("log(x)", "log(x);", {"evil.toml:6:21:", "';' is not part of an expression"});
  add_claims("(0, inf)", "(1, 0)", {"evil.toml:2:", "is empty"});
  add_claims("(0, inf)", "(0 inf)", {"evil.toml:2:", "malformed"});
  add_claims("(0, inf)", "[0, inf]", {"evil.toml:2:", "an infinite end is open"});
  add_claims("(0, inf)", "(0, 1e400)", {"evil.toml:2:", "is not inf, -inf or an exact number"});
  add_claims("x - 1", "x - 1/10 * 0.5", {"evil.toml:6:", "is not exact"});
  add_claims("source = \"s\"\n", "", {"evil.toml:3:", "claim a.source: is missing"});
  add_claims("id = \"a\"", "id = \"a b\"", {"evil.toml:4:", "is not an id"});
  add_claims("<=", "=", {"evil.toml:6:", "'=' alone"});
  add_claims("[[claim]]", "[[claims]]", {"evil.toml:3:", "unknown key"});
  add_claims("x = {", "x = { kind = \"complex\",", {"evil.toml:2:", "kind"});
  add_claims("inequality", "identity", {"evil.toml:6:", "an identity is one equation"});
  add_claims("inequality = \"log(x) <= x - 1\"", "sup = \"log(x)\"",
             {"evil.toml:3:", "needs its printed constant"});
  add_claims("x - 1", std::string(5000, '('), {"evil.toml:6:", "nested too deep"});
  add_claims("[variables]", "[variables.deep.deeper.deepest]",
             {"evil.toml:", "nested deeper than the format"});
  // The command line of check.
  const std::vector<std::string> check{"check", "evil.toml", "--out", "ck"};
  const auto add_flag = [&](std::vector<std::string> args, std::vector<std::string> expect) {
    c.push_back({std::move(args), std::move(expect), "", "", good});
  };
  add_flag(with(check, "--samples", "0"), {"--samples", "1..10000000000"});
  add_flag(with(check, "--max-boxes", "-1"), {"--max-boxes"});
  add_flag(with(check, "--max-seconds", "-1"), {"--max-seconds"});
  add_flag(with(check, "--only", "nothing*"), {"--only", "matches no claim"});
  add_flag({"check", "no_such_file.toml", "--out", "ck"}, {"no_such_file.toml", "cannot read"});
  add_flag(with(check, "--out", "a_file"), {"--out"});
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
    add(with(kVerify, "--shard", bad), {"--shard", "0 <= K < N", "(docs/design.md section 10)"});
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
  // A C-injection payload after a valid expression, in each expression field.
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
  // ---- Paths and shards: names from files, --out of every command, merge. ----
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
  // A 300-letter model name (fixture long_name.toml: models/exp_ubf29.toml renamed), which would
  // make file names past NAME_MAX: refused by the model grammar's name limit, naming the file.
  add({"codegen", "--model", "long_name.toml", "--out", "cg"},
      {"long_name.toml", "name", "at most 32 characters"});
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
  // ---- end of the paths and shards block ----

  // The output size limit (about 3 x 10^8 rows of CSV), refused before any simulation.
  add_scenario("horizon = 1.5", "horizon = 10000.0",
               {"GB", "simulation.output_every", "--allow-large-output"});
  c.back().names_line = false;

  add_hostile_numbers(c);
  add_claim_files(c);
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
  EXPECT_GE(all.size(), 300u);
  RecordProperty("cases", static_cast<int>(all.size()));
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
    // A refusal that is no line's fault (the size limit, a drawn run): no line is asked of it.
    if (!expect_line.empty() && bad.names_line) {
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

/// The short Sim II scenario with `from` replaced by `to`.
std::string edited_scenario(const std::string& from, const std::string& to) {
  std::string text = short_scenario_text();
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(HostileInputResults, ARunThatStoppedWithoutAFiniteLawSaysSoAndExitsFour) {
  // d_amp = 1e300 and J_alpha = 1e-300 stop the runs at t <= 1.2e-8 s where the law has no finite
  // value: not "left no" with max |e1| 0 and exit 0, but "left ?", a line saying where it stopped,
  // stopped_non_finite in summary.json, and exit code 4, the output written.
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"d_amp = 0.3", "d_amp = 1e300"}, {"J_alpha = 0.91", "J_alpha = 1e-300"}}) {
    SCOPED_TRACE(to);
    TempDir dir;
    std::ofstream(dir.path / "s.toml") << edited_scenario(from, to);
    const auto res = run_ppfxt({"simulate", "s.toml", "--out", "sim"}, dir.path);
    EXPECT_EQ(res.exit_code, 4) << res.err;
    EXPECT_NE(res.out.find("did not finish: stopped at t = "), std::string::npos) << res.out;
    EXPECT_NE(res.out.find("proposed            ?"), std::string::npos) << res.out;
    const auto summary = nlohmann::json::parse(slurp(dir.path / "sim" / "summary.json"));
    std::size_t stopped = 0;
    for (const auto& r : summary["runs"]) {
      if (!r["stopped_non_finite"].get<bool>()) continue;
      ++stopped;
      EXPECT_EQ(r["law_failure"]["cause"], "non_finite");
      EXPECT_LE(r["t_end"].get<double>(), 1.2e-8);
      EXPECT_TRUE(r["max_abs_e1_after_Ts"].is_null());  // no point after Ts = 1.2 s
    }
    EXPECT_GE(stopped, 1u);
    const auto json = run_ppfxt({"simulate", "s.toml", "--out", "sim", "--json"}, dir.path);
    EXPECT_EQ(json.exit_code, 4) << json.err;
    EXPECT_NE(json.err.find("exit code 4"), std::string::npos) << json.err;
  }
}

TEST(HostileInputResults, StatisticsOverNoPointAreAbsentNotZero) {
  // A horizon of 1 s, shorter than Ts = 1.2 s: max |e1| after Ts is over no point.
  TempDir dir;
  std::ofstream(dir.path / "s.toml") << edited_scenario("horizon = 1.5", "horizon = 1.0");
  const auto res = run_ppfxt({"simulate", "s.toml", "--out", "sim"}, dir.path);
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const auto summary = nlohmann::json::parse(slurp(dir.path / "sim" / "summary.json"));
  for (const auto& r : summary["runs"]) {
    SCOPED_TRACE(r["name"].get<std::string>());
    for (const char* key : {"max_abs_e1_after_Ts", "min_e1_after_Ts", "max_e1_after_Ts"}) {
      EXPECT_TRUE(r[key].is_null()) << key << " = " << r[key];
    }
    EXPECT_TRUE(r["non_finite"].empty()) << r["non_finite"];
  }
  // The table shows "-" where summary.json has null, never 0: the column max|e1|>=Ts of each run.
  const auto column = [](const std::string& table, const std::string& row, std::size_t k) {
    std::istringstream lines(table);
    for (std::string line; std::getline(lines, line);) {
      std::istringstream words(line);
      std::vector<std::string> w{std::istream_iterator<std::string>(words), {}};
      if (!w.empty() && w[0] == row && w.size() > k) return w[k];
    }
    return std::string("(no row)");
  };
  for (const char* run : {"proposed", "no_pf", "cfb"}) {
    EXPECT_EQ(column(res.out, run, 3), "-") << res.out;
  }
  const auto mc = run_ppfxt({"montecarlo", "s.toml", "--runs", "2", "--out", "mc"}, dir.path);
  ASSERT_EQ(mc.exit_code, 0) << mc.err;
  const auto report = nlohmann::json::parse(slurp(dir.path / "mc" / "montecarlo.json"));
  for (const auto& law : report["summary"]) {
    EXPECT_TRUE(law["quantiles"]["max_abs_e1_after_Ts"]["p95"].is_null()) << law;
  }
  for (const auto& rec : report["records"]) EXPECT_TRUE(rec["max_abs_e1_after_Ts"].is_null());
  // Each law's row: law, runs, in funnel, "[lo,", "hi]", median cost, p95 |u1|pk, p95 |e1|>Ts.
  for (const char* law : {"proposed", "no_pf", "cfb"}) {
    EXPECT_EQ(column(mc.out, law, 7), "-") << mc.out;
  }
}

TEST(HostileInputResults, CampaignsOverHugeRangesGiveAResultNotACrash) {
  // noise_x1 = 1e300 and J_alpha log-uniform over [1e-300, 1e300] crashed (SIGSEGV) in the
  // histograms; each is a campaign whose runs fail, with exit 0 and its figures.
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"noise_x1 = 1e-4", "noise_x1 = 1e300"},
           {"J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }",
            "J_alpha = { dist = \"log_uniform\", lo = 1e-300, hi = 1e300 }"}}) {
    SCOPED_TRACE(to);
    TempDir dir;
    std::ofstream(dir.path / "s.toml") << edited_scenario(from, to);
    const auto res = run_ppfxt({"montecarlo", "s.toml", "--runs", "4", "--out", "mc"}, dir.path);
    EXPECT_EQ(res.exit_code, 0) << res.err;
    const auto report = nlohmann::json::parse(slurp(dir.path / "mc" / "montecarlo.json"));
    EXPECT_EQ(report["records"].size(), 12u);
    if (fs::exists("/usr/bin/gnuplot")) {
      EXPECT_TRUE(fs::exists(dir.path / "mc" / "hist_peak_abs_u1.png"));
    }
  }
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
