// The claim registry (docs/design.md section 4): one entry per checkable statement of the paper.
// A claim has an id (e.g. "lemma8.sqrt_bound"), the paper's source ("Lemma 8", "(19)"), the
// statement as printed, the GoogleTest that exercises its checker, and a check that returns a
// ClaimResult with a verdict computed from evidence (never typed in).
// Header-only so that symbolic/ can register its identity claims without linking numeric/.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "lemmas/enum_names.hpp"
#include "numeric/engine/glob.hpp"

namespace ppfxt::numeric {

/// The verdicts of docs/design.md section 4. `undecided`: a proof was attempted and did not finish
/// (budget, tail); what is left is reported. Interval certification answers only `certified`,
/// `fails` or `undecided`. `unstated`: the statement rests on a symbol or condition the paper
/// never defines or states (found by computation over its text); the reading ppfxt takes and
/// where the symbol is used are reported as a finding. Like `misprint` and `loose`, a finding
/// about the paper.
enum class Verdict { holds, certified, fails, misprint, loose, undecided, unstated };

inline constexpr lemmas::EnumName<Verdict> kVerdictNames[] = {
    {Verdict::holds, "holds"},      {Verdict::certified, "certified"},
    {Verdict::fails, "fails"},      {Verdict::misprint, "misprint"},
    {Verdict::loose, "loose"},      {Verdict::undecided, "undecided"},
    {Verdict::unstated, "unstated"}};

inline std::string_view verdict_name(Verdict v) { return lemmas::name_of(kVerdictNames, v); }

/// Every verdict, in the order of docs/design.md section 4 (for counts and documentation).
inline constexpr Verdict kAllVerdicts[] = {
    Verdict::holds, Verdict::certified, Verdict::fails,   Verdict::misprint,
    Verdict::loose, Verdict::undecided, Verdict::unstated};

/// A claim's verdict once its checker has run: a checker that ends without deciding is an
/// internal error (std::logic_error naming the claim), never a default pass.
inline Verdict decided(const std::optional<Verdict>& v, std::string_view claim_id) {
  if (!v) {
    throw std::logic_error("claim " + std::string(claim_id) + ": the checker set no verdict");
  }
  return *v;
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

/// Receives the progress of a run (the CLI draws it on a terminal; tests record or ignore it):
/// start and finish of every claim (Registry::run_one), and in between the samples done of a
/// sampled claim (numeric/engine/campaign.hpp). `update` is called from worker threads, possibly
/// several at once: implementations are thread-safe.
struct Progress {
  virtual ~Progress() = default;
  virtual void start(std::string_view claim_id) = 0;
  /// `done` of the `total` samples this shard owns.
  virtual void update(std::string_view claim_id, std::uint64_t done, std::uint64_t total) = 0;
  virtual void finish(std::string_view claim_id, Verdict verdict, double seconds) = 0;
};

class CampaignStates;  // numeric/engine/campaign_state.hpp

/// What the sample campaigns of one claim evaluated in this process (numeric/engine/campaign.hpp
/// counts them; Registry::run_one reads it): a campaign that owned no sample of its shard
/// (`verify --shard 5/10 --samples 3`) checked nothing, so the claim cannot say `holds`.
struct CampaignLog {
  std::atomic<std::uint64_t> campaigns{0};  ///< campaigns run (sampling, not replaying)
  std::atomic<std::uint64_t> empty{0};      ///< of them, campaigns that owned no sample
};

struct RunContext {
  std::uint64_t seed = 20261212;  ///< --seed
  std::uint64_t samples = 0;      ///< --samples: 0 = each claim's own default
  Shard shard{};                  ///< --shard
  Progress* progress = nullptr;   ///< may be null
  unsigned threads = 0;           ///< 0 = hardware concurrency (numeric/engine/workers.hpp)
  std::uint64_t max_boxes = 0;    ///< interval certificates: box budget (0 = each one's own)
  double max_seconds = 0;         ///< interval certificates: time budget in s (0 = none)
  /// Shard runs and their merge: the campaigns' accumulators kept or replayed
  /// (numeric/engine/campaign_state.hpp); null = neither.
  CampaignStates* states = nullptr;
  /// The current claim's campaign counts, set by Registry::run_one (null outside it).
  CampaignLog* campaign_log = nullptr;
  /// The id of the claim being checked, set by Registry::run_one from its ClaimSpec: the key of
  /// the claim's sample streams (numeric/engine/campaign.hpp) and the name progress is shown under.
  std::string_view claim;
  /// The sample count a claim with default `d` uses in this run.
  std::uint64_t samples_or(std::uint64_t d) const { return samples ? samples : d; }
  /// This context for claim `id` (what Registry::run_one hands the checker of `id`).
  RunContext for_claim(std::string_view id) const {
    RunContext c = *this;
    c.claim = id;
    return c;
  }
  /// Progress of the current claim: `done` of `total` samples of this shard.
  void report(std::uint64_t done, std::uint64_t total) const {
    if (progress) progress->update(claim, done, total);
  }
};

struct ClaimResult {
  /// Set by the checker from its evidence; empty (no default) until it decides.
  std::optional<Verdict> verdict;
  std::uint64_t samples = 0;                        ///< points evaluated (this shard)
  std::uint64_t rechecks = 0;                       ///< near misses re-evaluated at >= 50 digits
  nlohmann::json worst = nlohmann::json::object();  ///< smallest margin found and where
  nlohmann::json witness = nullptr;  ///< counterexample (fails / misprint), rechecked
  nlohmann::json tight = nullptr;    ///< the tight constant or bound (loose)
  std::string evidence;              ///< one line for the Markdown table
  std::vector<Finding> findings;     ///< findings this claim shows
  /// Interval certificates only: {"domain", "boxes", "max_depth", "precision_bits",
  /// "enclosure", "left"} as `ppfxt certify --json` prints them (null for other claims).
  nlohmann::json certificate = nullptr;
};

struct ClaimSpec {
  std::string id;         ///< dotted id, e.g. "remark1.t1_lt_t2"
  std::string source;     ///< "Remark 1", "(8)", ...
  std::string statement;  ///< the claim as printed
  std::string test;       ///< the GoogleTest (file:Suite.Name) that checks this checker
  std::function<ClaimResult(const RunContext&)> check;
};

/// A ClaimResult together with its spec and timing, as written to verification.json. Records
/// come from Registry::run, which refuses a result without a verdict, so `verdict()` is set.
struct ClaimRecord {
  const ClaimSpec* spec = nullptr;
  ClaimResult result;
  double seconds = 0;
  Verdict verdict() const { return decided(result.verdict, spec ? spec->id : "?"); }
};

/// The JSON of one claim in verification.json (docs/design.md section 7), plus the recheck count,
/// the evidence line and the name of the test that checks the checker.
inline nlohmann::json to_json(const ClaimRecord& r) {
  return nlohmann::json{{"id", r.spec->id},
                        {"source", r.spec->source},
                        {"statement", r.spec->statement},
                        {"verdict", std::string(verdict_name(r.verdict()))},
                        {"samples", r.result.samples},
                        {"rechecks", r.result.rechecks},
                        {"worst", r.result.worst},
                        {"witness", r.result.witness},
                        {"tight", r.result.tight},
                        {"evidence", r.result.evidence},
                        {"test", r.spec->test},
                        {"certificate", r.result.certificate},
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
  /// Runs one claim, timed, with ctx.for_claim(s.id); tells ctx.progress (if any) when it starts
  /// and finishes. A `holds` whose claim ran a sample campaign that owned no sample in this
  /// process's shard becomes `undecided` ("no samples in this shard"): it rests on samples this
  /// run did not evaluate (the merge of the shards replays the campaigns and decides). Throws
  /// std::logic_error when its checker decided no verdict.
  static ClaimRecord run_one(const ClaimSpec& s, const RunContext& ctx) {
    if (ctx.progress) ctx.progress->start(s.id);
    const auto t0 = std::chrono::steady_clock::now();
    CampaignLog log;
    RunContext c = ctx.for_claim(s.id);
    c.campaign_log = &log;
    ClaimRecord rec{&s, s.check(c), 0};
    rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Verdict v = decided(rec.result.verdict, s.id);
    if (v == Verdict::holds && log.empty.load() > 0) {
      v = Verdict::undecided;
      rec.result.verdict = v;
      rec.result.evidence = "no samples in this shard (" + std::to_string(log.empty.load()) +
                            " of its " + std::to_string(log.campaigns.load()) +
                            " campaigns owned no sample of shard " +
                            std::to_string(ctx.shard.index) + "/" +
                            std::to_string(ctx.shard.count) + "): " + rec.result.evidence;
    }
    if (ctx.progress) ctx.progress->finish(s.id, v, rec.seconds);
    return rec;
  }
  /// Runs every claim whose id matches `only` (a glob; "*" = all), in registration order.
  std::vector<ClaimRecord> run(const RunContext& ctx, std::string_view only = "*") const {
    std::vector<ClaimRecord> out;
    for (const auto& s : specs_) {
      if (glob_match(only, s.id)) out.push_back(run_one(s, ctx));
    }
    return out;
  }

 private:
  std::vector<ClaimSpec> specs_;
};

}  // namespace ppfxt::numeric
