// The claim registry (DESIGN.md section 3): one entry per checkable statement of the paper.
// A claim has an id (e.g. "lemma8.sqrt_bound"), the paper's source ("Lemma 8", "(19)"), the
// statement as printed, the GoogleTest that exercises its checker, and a check that returns a
// ClaimResult with a verdict computed from evidence (never typed in).
// Header-only so that symbolic/ can register its identity claims without linking numeric/.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "numeric/glob.hpp"

namespace ppfxt::numeric {

enum class Verdict { holds, certified, fails, misprint, loose };

inline std::string_view verdict_name(Verdict v) {
  switch (v) {
    case Verdict::holds:
      return "holds";
    case Verdict::certified:
      return "certified";
    case Verdict::fails:
      return "fails";
    case Verdict::misprint:
      return "misprint";
    case Verdict::loose:
      return "loose";
  }
  return "?";
}

/// A misprint, undefined symbol or loose spot the suite shows, with the paper's number.
struct Finding {
  std::string source;    ///< "(28)", "Lemma 4", ...
  std::string what;      ///< one sentence
  std::string evidence;  ///< the computation that shows it (numbers, residual expression)
};

/// Which part of a sampled campaign this process runs: samples with index i, i % count == index.
/// Every sample is a pure function of (seed, claim id, i), so shards merge exactly.
struct Shard {
  std::uint64_t index = 0;  ///< K in --shard K/N, 0 <= K < N
  std::uint64_t count = 1;  ///< N in --shard K/N, N >= 1
  bool owns(std::uint64_t i) const { return i % count == index; }
};

/// Receives progress of long checks (the CLI draws it on a terminal; tests ignore it).
struct Progress {
  virtual ~Progress() = default;
  virtual void update(std::string_view claim_id, std::uint64_t done, std::uint64_t total) = 0;
};

struct RunContext {
  std::uint64_t seed = 20261212;  ///< --seed
  std::uint64_t samples = 0;      ///< --samples: 0 = each claim's own default
  Shard shard{};                  ///< --shard
  Progress* progress = nullptr;   ///< may be null
  unsigned threads = 0;           ///< 0 = hardware concurrency
  /// The sample count a claim with default `d` uses in this run.
  std::uint64_t samples_or(std::uint64_t d) const { return samples ? samples : d; }
  void report(std::string_view id, std::uint64_t done, std::uint64_t total) const {
    if (progress) progress->update(id, done, total);
  }
};

struct ClaimResult {
  Verdict verdict = Verdict::holds;
  std::uint64_t samples = 0;                        ///< points evaluated (this shard)
  std::uint64_t rechecks = 0;                       ///< near misses re-evaluated at >= 50 digits
  nlohmann::json worst = nlohmann::json::object();  ///< smallest margin found and where
  nlohmann::json witness = nullptr;  ///< counterexample (fails / misprint), rechecked
  nlohmann::json tight = nullptr;    ///< the tight constant or bound (loose)
  std::string evidence;              ///< one line for the Markdown table
  std::vector<Finding> findings;     ///< findings this claim shows
};

struct ClaimSpec {
  std::string id;         ///< dotted id, e.g. "remark1.t1_lt_t2"
  std::string source;     ///< "Remark 1", "(8)", ...
  std::string statement;  ///< the claim as printed
  std::string test;       ///< the GoogleTest (file:Suite.Name) that checks this checker
  std::function<ClaimResult(const RunContext&)> check;
};

/// A ClaimResult together with its spec and timing, as written to verification.json.
struct ClaimRecord {
  const ClaimSpec* spec = nullptr;
  ClaimResult result;
  double seconds = 0;
};

/// The JSON of one claim in verification.json (DESIGN.md section 3), plus the recheck count,
/// the evidence line and the name of the test that checks the checker.
inline nlohmann::json to_json(const ClaimRecord& r) {
  return nlohmann::json{{"id", r.spec->id},
                        {"source", r.spec->source},
                        {"statement", r.spec->statement},
                        {"verdict", std::string(verdict_name(r.result.verdict))},
                        {"samples", r.result.samples},
                        {"rechecks", r.result.rechecks},
                        {"worst", r.result.worst},
                        {"witness", r.result.witness},
                        {"tight", r.result.tight},
                        {"evidence", r.result.evidence},
                        {"test", r.spec->test},
                        {"seconds", r.seconds}};
}

inline nlohmann::json to_json(const Finding& f) {
  return nlohmann::json{{"source", f.source}, {"what", f.what}, {"evidence", f.evidence}};
}

class Registry {
 public:
  /// Adds a claim; throws std::invalid_argument on a duplicate id or a missing test name.
  void add(ClaimSpec spec) {
    if (spec.test.empty()) throw std::invalid_argument("claim " + spec.id + " names no test");
    for (const auto& s : specs_) {
      if (s.id == spec.id) throw std::invalid_argument("duplicate claim id " + spec.id);
    }
    specs_.push_back(std::move(spec));
  }
  const std::vector<ClaimSpec>& specs() const { return specs_; }
  /// Runs every claim whose id matches `only` (a glob; "*" = all), in registration order.
  std::vector<ClaimRecord> run(const RunContext& ctx, std::string_view only = "*") const {
    std::vector<ClaimRecord> out;
    for (const auto& s : specs_) {
      if (!glob_match(only, s.id)) continue;
      const auto t0 = std::chrono::steady_clock::now();
      ClaimRecord rec{&s, s.check(ctx), 0};
      rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      out.push_back(std::move(rec));
    }
    return out;
  }

 private:
  std::vector<ClaimSpec> specs_;
};

}  // namespace ppfxt::numeric
