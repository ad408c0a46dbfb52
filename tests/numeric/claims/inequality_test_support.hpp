// What the tests of the sampled inequalities (tests/numeric/claims/inequality_*_test.cpp) share:
// the mpmath table of known values (tests/numeric/claims/data/inequalities_mp60.txt, made by
// tools/tabulate_inequalities.py: 60 digits, Newton on the derivative, an independent method),
// small one-thread contexts, and the checks that a campaign has a confirmed witness, resolved all
// its near misses, and merges over shards and threads to the single run.
#pragma once

#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <string_view>

#include "numeric/claims/inequality_campaign.hpp"

namespace ppfxt::numeric::inequalities::test_support {

using ppfxt::mp50;
using mp200 = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<200>>;

/// Agreement of two 50-digit computations of the same constant by different methods: Brent's
/// maximum value is good to ~48 digits (quadratic in the argmax error), its argmax to ~24.
constexpr double kSupTol = 1e-40;
constexpr double kArgmaxTol = 1e-18;
/// Test campaigns: enough samples to hit the failing regions (>= 1% of the draws), small enough
/// to keep the suite fast.
constexpr std::uint64_t kTestSamples = 20000;
/// Lemma 6 evaluates up to 64 powers per point (and rechecks them at 50 digits): fewer points.
constexpr std::uint64_t kPowerSumTestSamples = 4000;

/// The table of known values; a missing file is a test failure, not an empty table.
inline std::map<std::string, mp50> load_table() {
  const std::string path =
      std::string(PPFXT_SOURCE_DIR) + "/tests/numeric/claims/data/inequalities_mp60.txt";
  std::ifstream in(path);
  if (!in) ADD_FAILURE() << "cannot read " << path;
  std::map<std::string, mp50> t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key, value;
    ls >> key >> value;
    t[key] = mp50(value);
  }
  return t;
}

inline const std::map<std::string, mp50>& table() {
  static const auto t = load_table();
  return t;
}

inline mp50 rel_err(const mp50& a, const mp50& b) { return abs(a - b) / abs(b); }

/// A one-thread context for claim `claim` (the stream key of its samples).
inline RunContext test_ctx(std::string_view claim, std::uint64_t samples = kTestSamples) {
  RunContext c;
  c.claim = claim;
  c.samples = samples;
  c.threads = 1;
  return c;
}

/// No near miss was left unresolved by the 200-digit rung.
inline void expect_all_resolved(const ClaimResult& r) {
  for (const auto& [name, side] : r.worst.items()) {
    if (side.is_object() && name != "stable_vs_printed_mp50") {
      EXPECT_EQ(side["unresolved_at_200_digits"].get<int>(), 0) << name;
    }
  }
}

inline void expect_confirmed_witness(const ClaimResult& r) {
  EXPECT_EQ(r.verdict, Verdict::fails);
  ASSERT_FALSE(r.witness.is_null());
  ASSERT_TRUE(r.witness.contains("margin_mp50")) << r.witness.dump();
  EXPECT_LT(r.witness["margin_mp50"].get<double>(), 0.0) << r.witness.dump();
}

inline void expect_same_campaign(const Campaign& a, const Campaign& b) {
  ASSERT_EQ(a.sides.size(), b.sides.size());
  for (std::size_t k = 0; k < a.sides.size(); ++k) {
    const auto &x = a.sides[k], &y = b.sides[k];
    EXPECT_EQ(x.tally.samples(), y.tally.samples()) << x.name;
    EXPECT_EQ(x.tally.rechecks(), y.tally.rechecks()) << x.name;
    EXPECT_EQ(x.tally.violations(), y.tally.violations()) << x.name;
    EXPECT_EQ(x.double_violations, y.double_violations) << x.name;
    EXPECT_EQ(x.tally.worst(), y.tally.worst()) << x.name;
    EXPECT_EQ(x.tally.witness(), y.tally.witness()) << x.name;
  }
}

/// Runs `run(ctx)` as one campaign and as shards 0/3, 1/3, 2/3 merged; they must agree.
template <class Run>
void expect_shards_merge(std::string_view claim, const Run& run,
                         std::uint64_t samples = kTestSamples) {
  const Campaign whole = run(test_ctx(claim, samples));
  RunContext c = test_ctx(claim, samples);
  c.shard = {0, 3};
  Campaign merged = run(c);
  EXPECT_LT(merged.sides[0].tally.samples(), whole.sides[0].tally.samples());
  for (std::uint64_t k = 1; k < 3; ++k) {
    c.shard = {k, 3};
    merged.merge(run(c));
  }
  expect_same_campaign(whole, merged);
  // Two threads give the same campaign as one.
  RunContext two = test_ctx(claim, samples);
  two.threads = 2;
  expect_same_campaign(whole, run(two));
}

}  // namespace ppfxt::numeric::inequalities::test_support
