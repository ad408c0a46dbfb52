// `ppfxt simulate` and `ppfxt montecarlo` with law.model (numeric/control/scenario.hpp,
// studies/model_scenario.hpp), running the real executable: Sim I with its pf/ubf pair replaced by
// models/exp_ubf29.toml (path relative to the scenario) gives the metrics of the built-in
// exp x ubf29 runs; the kernel's cache entry is reused by a second run (the .so's modification
// time unchanged); a broken model is refused with exit 2 naming the axiom it breaks; conflicting
// keys and a missing compiler are exit 2 naming the file and line or the compiler; montecarlo runs
// a model scenario, and refuses one whose drawn e1(0) leaves the model's funnel, before any run.
#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/run_exe.hpp"

namespace ppfxt::app::exe_test {
namespace {

namespace fs = std::filesystem;

/// How far a model run's metric may be from the built-in run's, relative to the larger of the two
/// (or absolute below 1): the model kernel's z1, eta1, eta2 are within 1 ulp of the built-in's
/// (tests/symbolic/model_runtime_test.cpp); an ulp in eta enters u1 and is integrated over the
/// horizon; the metrics are printed to 6 significant digits, so they must agree far below that.
constexpr double kModelMetricTol = 1e-9;

/// The horizon of the shortened scenarios [s]: past Ts = 1.2 s, so every metric after Ts exists.
const char* const kShortHorizon = "horizon = 3.0";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

std::string scenario_text(const char* name) {
  return replaced(slurp(fs::path(PPFXT_SOURCE_DIR) / "scenarios" / name), "horizon = 20.0",
                  kShortHorizon);
}

/// `text` with its law replaced by the model file `model` (as written in the scenario).
std::string with_model(std::string text, const std::string& model, const std::string& ubf_line) {
  text = replaced(text, ubf_line, "model = \"" + model + "\"");
  return replaced(text, "pf = \"exp\"", "# pf: from the model");
}

/// A cache folder of the test's own, and the compiler, for the runs of this process.
struct ModelEnv {
  TempDir cache;
  ModelEnv() {
    ::setenv("PPFXT_CACHE_DIR", cache.path.c_str(), 1);
    ::unsetenv("PPFXT_CC");
  }
  ~ModelEnv() { ::unsetenv("PPFXT_CACHE_DIR"); }
};

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

void copy_model(const TempDir& dir, const std::string& from, const std::string& to) {
  put(dir.path / to, slurp(fs::path(PPFXT_SOURCE_DIR) / from));
}

std::vector<fs::path> objects(const fs::path& cache) {
  std::vector<fs::path> v;
  for (const auto& e : fs::recursive_directory_iterator(cache)) {
    if (e.path().extension() == ".so") v.push_back(e.path());
  }
  return v;
}

long long mtime_ns(const fs::path& p) {
  struct stat st {};
  ::stat(p.c_str(), &st);
  return static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
}

std::string sim1_with_model(const std::string& model) {
  std::string t = with_model(scenario_text("sim1.toml"), model, "ubf = \"ubf29\"");
  // The classical run keeps the built-in ppc barrier, so it needs a built-in PF of its own.
  return replaced(t, "ubf = \"ppc\"", "ubf = \"ppc\"\n[run.funnel]\npf = \"exp\"");
}

TEST(SimulateModel, SimOneWithTheExpUbf29ModelGivesTheBuiltInMetrics) {
  ModelEnv env;
  TempDir dir;
  put(dir.path / "builtin.toml", scenario_text("sim1.toml"));
  copy_model(dir, "models/exp_ubf29.toml", "models/exp_ubf29.toml");
  put(dir.path / "model.toml", sim1_with_model("models/exp_ubf29.toml"));
  const auto b = run_ppfxt({"simulate", "builtin.toml", "--out", "b", "--threads", "2"}, dir.path);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto m = run_ppfxt({"simulate", "model.toml", "--out", "m", "--threads", "2"}, dir.path);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  const auto jb = nlohmann::json::parse(slurp(dir.path / "b" / "summary.json"));
  const auto jm = nlohmann::json::parse(slurp(dir.path / "m" / "summary.json"));
  ASSERT_EQ(jb["runs"].size(), jm["runs"].size());
  for (std::size_t i = 0; i < jb["runs"].size(); ++i) {
    const auto& rb = jb["runs"][i];
    const auto& rm = jm["runs"][i];
    const bool model_run = rb["name"] != "classical";
    EXPECT_EQ(rm["pf"], model_run ? "model exp_ubf29" : "exp") << rb["name"];
    EXPECT_EQ(rm["completed"], rb["completed"]);
    EXPECT_EQ(rm["funnel_left"], rb["funnel_left"]);
    for (const char* key : {"t_end", "max_abs_e1_after_Ts", "min_e1_after_Ts", "max_e1_after_Ts",
                            "max_e1", "overshoot", "integral_u1_sq", "peak_abs_u1",
                            "t_enter_residual", "Ts", "e_inf", "ebar_inf"}) {
      ASSERT_TRUE(rb.contains(key) && rm.contains(key)) << key;
      if (rb[key].is_null()) {
        EXPECT_TRUE(rm[key].is_null()) << rb["name"] << " " << key;
        continue;
      }
      const double x = rb[key].get<double>(), y = rm[key].get<double>();
      EXPECT_LE(std::fabs(x - y), kModelMetricTol * std::max({1.0, std::fabs(x), std::fabs(y)}))
          << rb["name"] << " " << key << ": built-in " << x << ", model " << y;
    }
  }
}

TEST(SimulateModel, SecondRunReusesTheCompiledKernel) {
  ModelEnv env;
  TempDir dir;
  put(dir.path / "m.toml",
      replaced(with_model(scenario_text("sim2.toml"),
                          fs::path(PPFXT_SOURCE_DIR).string() + "/models/exp_ubf29.toml",
                          "ubf = \"ubf29\""),
               kShortHorizon, "horizon = 0.2"));
  ASSERT_EQ(run_ppfxt({"simulate", "m.toml", "--out", "a"}, dir.path).exit_code, 0);
  const auto first = objects(env.cache.path);
  ASSERT_EQ(first.size(), 1u);
  const long long t0 = mtime_ns(first[0]);
  const auto r = run_ppfxt({"simulate", "m.toml", "--out", "b"}, dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto second = objects(env.cache.path);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0], first[0]);
  EXPECT_EQ(mtime_ns(second[0]), t0);
  // A corrupted entry is rebuilt, and the run still succeeds.
  fs::resize_file(second[0], 64);
  const auto c = run_ppfxt({"simulate", "m.toml", "--out", "c"}, dir.path);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  ASSERT_EQ(objects(env.cache.path).size(), 1u);
  EXPECT_GT(fs::file_size(objects(env.cache.path)[0]), 64u);
}

TEST(SimulateModel, NoCacheLeavesNothingInTheCacheAndAnUnsafeCacheIsRefused) {
  // The kernel cache is trusted only when no one else can write it; --no-cache (on
  // simulate, montecarlo and merge) compiles into a private folder removed after.
  ModelEnv env;
  TempDir dir, tmp;
  ::setenv("TMPDIR", tmp.path.c_str(), 1);
  const std::string model = fs::path(PPFXT_SOURCE_DIR).string() + "/models/exp_ubf29.toml";
  put(dir.path / "m.toml",
      replaced(with_model(scenario_text("sim2.toml"), model, "ubf = \"ubf29\""), kShortHorizon,
               "horizon = 1.5"));
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"simulate", "m.toml", "--no-cache", "--out", "a"},
           {"montecarlo", "m.toml", "--runs", "1", "--no-cache", "--out", "mc"},
           {"merge", "mc", "--no-cache", "--out", "merged"}}) {
    SCOPED_TRACE(args.at(0));
    const auto r = run_ppfxt(args, dir.path);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(env.cache.entries(), 0u);  // the cache neither read nor written
    EXPECT_EQ(tmp.entries(), 0u);        // the private folder removed
  }
  ::unsetenv("TMPDIR");
  // A cache folder others can write is refused, naming it; nothing is written.
  fs::permissions(env.cache.path, fs::perms::all);
  const auto r = run_ppfxt({"simulate", "m.toml", "--out", "b"}, dir.path);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(env.cache.path.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("writable by group or others (mode 0777)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path / "b"));
  EXPECT_EQ(env.cache.entries(), 0u);
  // --no-cache does not look at it.
  EXPECT_EQ(run_ppfxt({"simulate", "m.toml", "--no-cache", "--out", "b"}, dir.path).exit_code, 0);
}

TEST(SimulateModel, BrokenModelIsRefusedNamingTheAxiom) {
  ModelEnv env;
  TempDir dir;
  struct Case {
    const char* model;
    const char* axiom;
  };
  for (const Case c :
       {Case{"crossing", "model.funnel_open"}, Case{"start_outside", "model.initial_inside"},
        Case{"eta1_negative", "model.eta1_positive"}}) {
    const std::string file = std::string(c.model) + ".toml";
    copy_model(dir, std::string("tests/app/data/models/") + file, file);
    put(dir.path / "s.toml", with_model(scenario_text("sim2.toml"), file, "ubf = \"ubf29\""));
    const auto r = run_ppfxt({"simulate", "s.toml", "--out", "o"}, dir.path);
    EXPECT_EQ(r.exit_code, 2) << c.model << ": " << r.err;
    EXPECT_NE(r.err.find(c.axiom), std::string::npos) << c.model << ": " << r.err;
    EXPECT_NE(r.err.find("s.toml:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.path / "o")) << c.model;
  }
}

TEST(SimulateModel, ConflictingKeysAndMissingCompilerAreExitTwo) {
  ModelEnv env;
  TempDir dir;
  const std::string model = fs::path(PPFXT_SOURCE_DIR).string() + "/models/exp_ubf29.toml";
  const std::string sim2 = scenario_text("sim2.toml");
  // model and ubf in one table.
  put(dir.path / "both.toml",
      replaced(sim2, "ubf = \"ubf29\"", "ubf = \"ubf29\"\nmodel = \"" + model + "\""));
  auto r = run_ppfxt({"simulate", "both.toml", "--out", "o"}, dir.path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("law.ubf: conflicts with model"), std::string::npos) << r.err;
  // pf in [funnel] with law.model.
  put(dir.path / "pf.toml", replaced(sim2, "ubf = \"ubf29\"", "model = \"" + model + "\""));
  r = run_ppfxt({"simulate", "pf.toml", "--out", "o"}, dir.path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pf.toml:54: funnel.pf: conflicts with law.model"), std::string::npos)
      << r.err;
  // No such model file.
  put(dir.path / "none.toml", with_model(sim2, "no_such_model.toml", "ubf = \"ubf29\""));
  r = run_ppfxt({"simulate", "none.toml", "--out", "o"}, dir.path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no_such_model.toml"), std::string::npos) << r.err;
  // No compiler.
  put(dir.path / "ok.toml", with_model(sim2, model, "ubf = \"ubf29\""));
  ::setenv("PPFXT_CC", "ppfxt-no-such-compiler", 1);
  r = run_ppfxt({"simulate", "ok.toml", "--out", "o"}, dir.path);
  ::unsetenv("PPFXT_CC");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no C compiler"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path / "o"));
}

TEST(MontecarloModel, RunsAModelScenario) {
  ModelEnv env;
  TempDir dir;
  const std::string model = fs::path(PPFXT_SOURCE_DIR).string() + "/models/exp_ubf29.toml";
  put(dir.path / "mc.toml",
      replaced(with_model(scenario_text("sim2.toml"), model, "ubf = \"ubf29\""), kShortHorizon,
               "horizon = 1.5"));
  const auto r = run_ppfxt({"montecarlo", "mc.toml", "--runs", "2", "--out", "mc"}, dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir.path / "mc" / "montecarlo.json"));
  EXPECT_EQ(j["runs"], 2);
}

TEST(MontecarloModel, ADrawnStartWhereTheModelBreaksAnAxiomIsRefusedBeforeAnyRun) {
  ModelEnv env;
  TempDir dir;
  copy_model(dir, "tests/app/data/models/fixed_lower.toml", "fixed_lower.toml");
  const std::string text =
      replaced(with_model(scenario_text("sim2.toml"), "fixed_lower.toml", "ubf = \"ubf29\""),
               kShortHorizon, "horizon = 1.5");
  put(dir.path / "mc.toml", text);
  // The scenario's own e1(0) is inside the model's funnel: simulate runs it.
  auto r = run_ppfxt({"simulate", "mc.toml", "--out", "sim"}, dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 40 draws of x1 in [-0.52, -0.32] put some e1(0) below K_l(0) = -0.32.
  r = run_ppfxt({"montecarlo", "mc.toml", "--runs", "40", "--out", "mc"}, dir.path);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("model.initial_inside"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("draws e1(0)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("montecarlo.x1"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path / "mc"));
  // The run the message names is refused by simulate --montecarlo-run too.
  const auto at = r.err.find("montecarlo run ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const std::string index = r.err.substr(at + 15, r.err.find(' ', at + 15) - (at + 15));
  const auto one =
      run_ppfxt({"simulate", "mc.toml", "--montecarlo-run", index, "--out", "one"}, dir.path);
  EXPECT_EQ(one.exit_code, 2) << one.err;
  EXPECT_NE(one.err.find("model.initial_inside"), std::string::npos) << one.err;
  EXPECT_FALSE(fs::exists(dir.path / "one"));
  // With x1 drawn where the funnel holds, the campaign runs.
  put(dir.path / "narrow.toml",
      replaced(text, "x1 = { dist = \"uniform\", lo = -0.52, hi = -0.32 }",
               "x1 = { dist = \"uniform\", lo = -0.47, hi = -0.32 }"));
  r = run_ppfxt({"montecarlo", "narrow.toml", "--runs", "8", "--out", "mc2"}, dir.path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace ppfxt::app::exe_test
