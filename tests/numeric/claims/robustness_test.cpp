// Tests of numeric/claims/robustness.hpp (theorem1.robust): the checker fails, naming the first
// run that leaves the funnel, when the perturbations are far beyond Sim II's; it holds with the
// Clopper-Pearson interval of k = n when every run keeps the funnel; the campaign does not depend
// on the thread count, nor on the lane instruction set of the host (forced by PPFXT_LANE_ISA).
#include "numeric/claims/robustness.hpp"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "numeric/control/montecarlo.hpp"
#include "numeric/report/montecarlo_json.hpp"

namespace ppfxt::numeric {
namespace {

/// Agreement of the interval's lower end with (alpha/2)^(1/n): boost's ibeta_inv is accurate to a
/// few ulps; 1e-12 leaves head-room and still tells n from n + 1 (a change of ~1e-2).
constexpr double kIntervalTol = 1e-12;

/// sim2.toml with a shorter horizon (the funnel's transient, Ts = 1.2 s, and some steady state).
Scenario short_sim2(double horizon) {
  Scenario sc = load_scenario(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim2.toml");
  sc.sim.horizon = horizon;
  return sc;
}

TEST(Robustness, LargePerturbationsLeaveTheFunnel) {
  Scenario sc = short_sim2(3.0);
  // A disturbance a hundred times the paper's 0.3 rad/s^2: far outside what the gains of Sim II
  // absorb inside the funnel's width.
  sc.montecarlo->d_amp = ParamRange{Distribution::uniform, 30.0, 60.0, 0, 0};
  RobustOptions o;
  o.runs = 3;
  o.seed = 5;
  const ClaimResult r = check_robust_funnel(sc, o);
  ASSERT_EQ(r.verdict, Verdict::fails) << r.evidence;
  EXPECT_EQ(r.witness["run"], 0);
  EXPECT_TRUE(r.witness["exit_time"].is_number());
  EXPECT_NE(r.witness["replay"].get<std::string>().find("--montecarlo-run 0 --seed 5"),
            std::string::npos);
  EXPECT_LT(r.worst["in_funnel"].get<int>(), 3);
}

TEST(Robustness, EveryRunInsideHoldsWithTheClopperPearsonBound) {
  const Scenario sc = short_sim2(2.0);
  RobustOptions o;
  o.runs = 4;
  o.seed = 1;
  const ClaimResult r = check_robust_funnel(sc, o);
  ASSERT_EQ(r.verdict, Verdict::holds) << r.evidence;
  EXPECT_EQ(r.samples, 4u);
  EXPECT_EQ(r.worst["in_funnel"], 4);
  // k = n: the lower end is (alpha/2)^(1/n), the upper end 1.
  EXPECT_NEAR(r.worst["clopper_pearson_95"][0].get<double>(), std::pow(0.025, 1.0 / 4),
              kIntervalTol);
  EXPECT_EQ(r.worst["clopper_pearson_95"][1].get<double>(), 1.0);
  EXPECT_TRUE(r.witness.is_null());
}

TEST(Robustness, TheResultDoesNotDependOnTheThreadCount) {
  const Scenario sc = short_sim2(1.0);
  RobustOptions one, two;
  one.runs = two.runs = 3;
  one.threads = 1;
  two.threads = 2;
  EXPECT_EQ(check_robust_funnel(sc, one).worst, check_robust_funnel(sc, two).worst);
}

/// Sets PPFXT_LANE_ISA (the cap of LaneIsa::automatic) for its lifetime, as on a processor
/// without the wider instruction sets; restores the old value.
class LaneIsaCap {
 public:
  explicit LaneIsaCap(LaneIsa cap) {
    if (const char* old = std::getenv(kLaneIsaCapVariable)) old_ = old;
    ::setenv(kLaneIsaCapVariable, std::string(lane_isa_name(cap)).c_str(), 1);
  }
  ~LaneIsaCap() {
    if (old_) {
      ::setenv(kLaneIsaCapVariable, old_->c_str(), 1);
    } else {
      ::unsetenv(kLaneIsaCapVariable);
    }
  }
  LaneIsaCap(const LaneIsaCap&) = delete;
  LaneIsaCap& operator=(const LaneIsaCap&) = delete;

 private:
  std::optional<std::string> old_;
};

/// The instruction sets this host and build can be capped to (off always).
std::vector<LaneIsa> host_isas() {
  std::vector<LaneIsa> out{LaneIsa::off};
  for (const LaneIsa isa : {LaneIsa::avx2, LaneIsa::avx512}) {
    try {
      resolve_lane_isa(isa);
      out.push_back(isa);
    } catch (const std::invalid_argument&) {
    }
  }
  return out;
}

TEST(Robustness, ReportDoesNotDependOnTheLaneIsa) {
  // The same seed must give the same report on every processor: run the claim as on a host
  // whose widest lane instruction set is each one this host has (AVX-512, AVX2, none), and
  // compare everything it reports. 5 runs: one partly filled group of 8, or one of 4 and one
  // of 1, so the grouping differs too.
  const Scenario sc = short_sim2(2.0);
  RobustOptions o;
  o.runs = 5;
  o.seed = 3;
  const std::vector<LaneIsa> isas = host_isas();
  std::vector<nlohmann::json> reports, campaigns;
  for (const LaneIsa isa : isas) {
    SCOPED_TRACE(std::string(lane_isa_name(isa)));
    const LaneIsaCap cap(isa);
    ASSERT_EQ(resolve_lane_isa(LaneIsa::automatic), isa);  // the cap took
    const ClaimResult r = check_robust_funnel(sc, o);
    reports.push_back({{"verdict", r.verdict ? std::string(verdict_name(*r.verdict)) : "none"},
                       {"evidence", r.evidence},
                       {"samples", r.samples},
                       {"worst", r.worst},
                       {"witness", r.witness}});
    // The campaign's own default (the widest lane step) for comparison.
    Scenario one = sc;
    one.montecarlo->runs = {o.law};
    MonteCarloOptions mo;
    mo.runs = o.runs;
    mo.seed = o.seed;
    campaigns.push_back(summary_json(run_montecarlo(one, mo)));
  }
  for (std::size_t i = 1; i < isas.size(); ++i) {
    SCOPED_TRACE(std::string(lane_isa_name(isas[i])));
    EXPECT_EQ(reports[i], reports[0]);
    // The lane step's libmvec rounds differently per instruction set (and from libm): had the
    // claim used it, its report would differ as these summaries do.
    EXPECT_NE(campaigns[i], campaigns[0]);
  }
  if (isas.size() < 2) GTEST_SKIP() << "this host has no lane instruction set to compare";
}

TEST(Robustness, AScenarioWithoutTheLawIsRefused) {
  RobustOptions o;
  o.law = "nobody";
  o.runs = 1;
  EXPECT_THROW(check_robust_funnel(short_sim2(1.0), o), std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::numeric
