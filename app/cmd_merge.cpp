// ppfxt merge DIR... --out DIR [--scenario FILE] [--json] (docs/design.md section 10): merges the
// output folders of the runs `ppfxt verify --shard K/N` or `ppfxt montecarlo --shard K/N` of one
// campaign (a Slurm job array, for instance) into the output of the whole campaign, identical to
// the single run for the same seed, timings aside (app/merge.hpp says what is refused).
// The merged folder holds what the single run writes: for verify verification.json,
// verification.md and the figures; for montecarlo montecarlo.json, runs.csv, the worst runs
// re-simulated (worst_<law>.csv) and the figures, drawn from the scenario file the shards name
// (its "source"; --scenario FILE reads it from elsewhere, and its bytes must hash as the shards'
// did). Bad input is exit 2 and nothing is written (--out is replaced as a whole,
// app/output_dir.hpp).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/figures.hpp"
#include "app/merge.hpp"
#include "app/montecarlo_output.hpp"
#include "app/output_dir.hpp"
#include "app/verify_report.hpp"
#include "numeric/engine/campaign_state.hpp"
#include "numeric/report/gnuplot.hpp"
#include "numeric/report/report.hpp"
#include "numeric/report/report_digest.hpp"

namespace ppfxt::app {

namespace {

namespace fs = std::filesystem;

/// The keys montecarlo.json carries besides the campaign (app/montecarlo_output.hpp) that all
/// shards of one campaign share; the merged report has them as they are.
constexpr const char* kMonteCarloCommonKeys[] = {"tool",           "version", "scenario", "source",
                                                 "scenario_fnv1a", "seed",    "runs",     "laws"};

std::string show(const nlohmann::json& j) {
  return j.is_string() ? j.get<std::string>() : j.dump();
}

/// Refuses shards that disagree on `key` (a JSON pointer into the report), naming two of them.
void require_same(const std::vector<ShardReport>& shards, const nlohmann::json::json_pointer& key,
                  const std::string& what) {
  const ShardReport& first = shards.front();
  for (const auto& s : shards) {
    if (!s.report.contains(key)) {
      throw UsageError(
          fmt::format("'{}' is not the report of a shard run: it has no \"{}\"", s.name, what));
    }
    if (s.report.at(key) != first.report.at(key)) {
      throw UsageError(fmt::format(
          "'{}' and '{}' are not shards of one campaign: {} {} against {} (run every shard with "
          "the same arguments but --shard)",
          first.name, s.name, what, show(first.report.at(key)), show(s.report.at(key))));
    }
  }
}

/// Checks that the shards are 0/N ... N-1/N, each once; returns them sorted by K.
std::vector<const ShardReport*> complete_shards(const std::vector<ShardReport>& shards) {
  if (shards.empty()) throw UsageError("merge: no shard folders given");
  // Each report is the one its shard run wrote (its digest, numeric/report/report_digest.hpp)
  // before the reports are compared with each other.
  for (const auto& s : shards) {
    (void)report_shard(s.name, s.report);
    if (!s.report.contains("digest")) {
      throw UsageError(fmt::format(
          "'{}' has no digest: not a report a shard run of this ppfxt writes (an older version, "
          "or written by hand); run the shard again",
          s.name));
    }
    if (!numeric::report_digest_matches(s.report)) {
      throw UsageError(fmt::format(
          "'{}' does not match its digest: its records or header were changed after the shard "
          "run wrote it (edited or damaged); run the shard again",
          s.name));
    }
  }
  std::map<std::uint64_t, const ShardReport*> by_index;
  const numeric::Shard first = report_shard(shards.front().name, shards.front().report);
  for (const auto& s : shards) {
    const numeric::Shard k = report_shard(s.name, s.report);
    if (k.count != first.count) {
      throw UsageError(fmt::format(
          "'{}' is shard {}/{} and '{}' is shard {}/{}: not shards of one campaign (another "
          "shard count)",
          shards.front().name, first.index, first.count, s.name, k.index, k.count));
    }
    const auto [it, fresh] = by_index.emplace(k.index, &s);
    if (!fresh) {
      throw UsageError(fmt::format("'{}' and '{}' are both shard {}/{} (a duplicated shard)",
                                   it->second->name, s.name, k.index, k.count));
    }
  }
  std::string missing;
  for (std::uint64_t k = 0; k < first.count; ++k) {
    if (!by_index.count(k))
      missing += fmt::format("{}{}/{}", missing.empty() ? "" : ", ", k, first.count);
  }
  if (!missing.empty()) {
    throw UsageError(
        fmt::format("shard {} missing: give the folders of all {} shards", missing, first.count));
  }
  std::vector<const ShardReport*> out;
  for (const auto& [k, s] : by_index) out.push_back(s);
  return out;
}

}  // namespace

numeric::Shard report_shard(const std::string& name, const nlohmann::json& report) {
  const nlohmann::json* text = nullptr;
  if (report.contains("shard")) text = &report["shard"];
  if (report.contains("run") && report["run"].is_object() && report["run"].contains("shard")) {
    text = &report["run"]["shard"];
  }
  if (!text || !text->is_string()) {
    throw UsageError(fmt::format("'{}' is not the report of a shard run: it names no shard", name));
  }
  try {
    return parse_shard(text->get<std::string>());
  } catch (const UsageError&) {
    throw UsageError(fmt::format("'{}' is not the report of a shard run: shard '{}'", name,
                                 text->get<std::string>()));
  }
}

MergedMonteCarlo merge_montecarlo_reports(const std::vector<ShardReport>& shards) {
  const std::vector<const ShardReport*> sorted = complete_shards(shards);
  for (const char* key : kMonteCarloCommonKeys) {
    require_same(shards, nlohmann::json::json_pointer("/" + std::string(key)), key);
  }
  const std::uint64_t runs = shards.front().report.at("runs").get<std::uint64_t>();
  const std::size_t laws = shards.front().report.at("laws").size();
  std::vector<numeric::MonteCarloResult> parts;
  for (const ShardReport* s : sorted) {
    const numeric::Shard k = report_shard(s->name, s->report);
    try {
      parts.push_back(numeric::from_json(s->report));
    } catch (const nlohmann::json::exception& e) {
      throw UsageError(fmt::format("'{}' is not the report of a shard run: {}", s->name, e.what()));
    }
    const std::uint64_t owned = runs / k.count + (k.index < runs % k.count);
    // Exactly one record per (run it owns, law of the campaign): with the count, no run twice,
    // none of another shard, no law the campaign does not simulate.
    const std::vector<std::string>& names = parts.back().laws;
    std::set<std::pair<std::uint64_t, std::string>> seen;
    for (const auto& rec : parts.back().records) {
      if (std::find(names.begin(), names.end(), rec.law) == names.end()) {
        throw UsageError(
            fmt::format("'{}' holds a record of run {} of law '{}', which the "
                        "campaign does not simulate",
                        s->name, rec.index, rec.law));
      }
      if (rec.index >= runs || !k.owns(rec.index)) {
        throw UsageError(
            fmt::format("'{}' holds a record of run {}, not a run of shard {}/{} "
                        "of {} runs",
                        s->name, rec.index, k.index, k.count, runs));
      }
      if (!seen.emplace(rec.index, rec.law).second) {
        throw UsageError(fmt::format("'{}' holds two records of run {} of law '{}'", s->name,
                                     rec.index, rec.law));
      }
    }
    if (parts.back().records.size() != owned * laws || names.size() != laws) {
      throw UsageError(
          fmt::format("'{}' does not hold the {} runs of shard {}/{} of {} runs ({} records)",
                      s->name, owned, k.index, k.count, runs, parts.back().records.size()));
    }
  }
  MergedMonteCarlo out;
  try {
    out.result = numeric::merge(parts);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("the shards do not merge: {}", e.what()));
  }
  out.report = numeric::to_json(out.result);
  for (const char* key : kMonteCarloCommonKeys) out.report[key] = shards.front().report.at(key);
  out.report["shard"] = "0/1";
  numeric::seal_report(out.report);  // as the single run's report
  return out;
}

namespace {

numeric::Verdict verdict_of(const std::string& name, const std::string& claim) {
  for (numeric::Verdict v : numeric::kAllVerdicts) {
    if (numeric::verdict_name(v) == name) return v;
  }
  throw UsageError(fmt::format("claim {}: '{}' is not a verdict", claim, name));
}

/// A claim's JSON without its timing.
nlohmann::json untimed(nlohmann::json j) {
  j.erase("seconds");
  return j;
}

/// The record of a claim that ran no campaign: every shard computed it whole, so it is taken
/// from shard 0 once all agree.
numeric::ClaimRecord record_from_json(const numeric::ClaimSpec& spec, const nlohmann::json& j,
                                      const nlohmann::json& findings) {
  numeric::ClaimRecord rec;
  rec.spec = &spec;
  rec.result.verdict = verdict_of(j.at("verdict").get<std::string>(), spec.id);
  rec.result.samples = j.at("samples").get<std::uint64_t>();
  rec.result.rechecks = j.at("rechecks").get<std::uint64_t>();
  rec.result.worst = j.at("worst");
  rec.result.witness = j.at("witness");
  rec.result.tight = j.at("tight");
  rec.result.evidence = j.at("evidence").get<std::string>();
  rec.result.certificate = j.at("certificate");
  for (const auto& f : findings) {
    rec.result.findings.push_back({f.at("source").get<std::string>(),
                                   f.at("what").get<std::string>(),
                                   f.at("evidence").get<std::string>()});
  }
  rec.seconds = j.at("seconds").get<double>();
  return rec;
}

}  // namespace

MergedVerify merge_verify_reports(const std::vector<ShardReport>& shards,
                                  const numeric::Registry& registry, unsigned threads) {
  const std::vector<const ShardReport*> sorted = complete_shards(shards);
  using ptr = nlohmann::json::json_pointer;
  require_same(shards, ptr("/tool"), "tool");
  require_same(shards, ptr("/version"), "version");
  require_same(shards, ptr("/seed"), "seed");
  require_same(shards, ptr("/run/samples"), "samples");
  require_same(shards, ptr("/run/only"), "claim selection (--only)");
  std::vector<ShardReport> ids;
  for (const ShardReport* s : sorted) {
    nlohmann::json list = nlohmann::json::array();
    if (!s->report.contains("claims") || !s->report.contains("shard_state")) {
      throw UsageError(fmt::format(
          "'{}' is not the report of a shard run: it has no \"claims\" or \"shard_state\" "
          "(written by ppfxt verify --shard K/N with N > 1)",
          s->name));
    }
    for (const auto& c : s->report["claims"]) list.push_back(c.at("id"));
    ids.push_back({s->name, {{"ids", list}}});
  }
  require_same(ids, ptr("/ids"), "claim set");

  MergedVerify out;
  const nlohmann::json& first = sorted.front()->report;
  out.seed = first.at("seed").get<std::uint64_t>();
  out.samples = first.at("run").at("samples").get<std::uint64_t>();
  out.only = first.at("run").at("only").get<std::string>();
  numeric::RunContext ctx;
  ctx.seed = out.seed;
  ctx.samples = out.samples;
  ctx.threads = threads;
  const auto& claims = first.at("claims");
  for (std::size_t c = 0; c < claims.size(); ++c) {
    const std::string id = claims[c].at("id").get<std::string>();
    const numeric::ClaimSpec* spec = nullptr;
    for (const auto& s : registry.specs()) {
      if (s.id == id) spec = &s;
    }
    if (!spec) {
      throw UsageError(
          fmt::format("claim {} of the shards is not one this ppfxt knows (another "
                      "version?)",
                      id));
    }
    std::vector<std::vector<nlohmann::json>> per_shard;
    for (const ShardReport* s : sorted) {
      const auto& mine = s->report.at("shard_state").at(id).at("campaigns");
      if (!mine.is_array()) {
        throw UsageError(fmt::format("claim {}: '{}' keeps no campaign list", id, s->name));
      }
      per_shard.emplace_back(mine.begin(), mine.end());
      if (per_shard.back().size() != per_shard.front().size()) {
        throw UsageError(fmt::format("claim {}: '{}' and '{}' ran different campaigns", id,
                                     sorted.front()->name, s->name));
      }
    }
    if (per_shard.front().empty()) {
      for (const ShardReport* s : sorted) {
        if (untimed(s->report["claims"][c]) != untimed(claims[c])) {
          throw UsageError(fmt::format(
              "claim {}: '{}' and '{}' report different results for a claim that runs whole on "
              "every shard",
              id, sorted.front()->name, s->name));
        }
      }
      out.records.push_back(
          record_from_json(*spec, claims[c], first.at("shard_state").at(id).at("findings")));
      continue;
    }
    const auto bad_state = [&](const char* why) {
      return UsageError(
          fmt::format("claim {}: a shard's state is not one a shard run writes: {}", id, why));
    };
    try {
      out.records.push_back(numeric::replay_claim(*spec, ctx, per_shard));
    } catch (const nlohmann::json::exception& e) {
      throw bad_state(e.what());
    } catch (const std::invalid_argument& e) {
      throw bad_state(e.what());
    }
  }
  return out;
}

namespace {

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out, scenario;
  bool json = false;
  bool no_cache = false;
};

nlohmann::json read_report(const fs::path& file, const std::string& dir) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw UsageError(fmt::format("'{}': cannot read {}", dir, file.string()));
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(fmt::format("'{}': {} is not JSON ({})", dir, file.string(), e.what()));
  }
}

int merge_montecarlo(const MergeOptions& o, const std::vector<ShardReport>& shards) {
  MergedMonteCarlo merged = merge_montecarlo_reports(shards);
  const std::string source =
      o.scenario.empty() ? merged.report.at("source").get<std::string>() : o.scenario;
  const CampaignScenario cs = campaign_scenario_argument(source, studies::KernelCache{!o.no_cache});
  if (cs.fnv1a != merged.report.at("scenario_fnv1a").get<std::string>()) {
    throw UsageError(fmt::format(
        "--scenario: '{}' is not the scenario file the shards ran (its bytes hash to {}, the "
        "shards' to {})",
        source, cs.fnv1a, merged.report.at("scenario_fnv1a").get<std::string>()));
  }
  // The laws and the run count the shards name are the scenario's (the figures and the worst
  // runs are drawn from the scenario, indexed by its laws).
  std::vector<std::string> laws;
  for (const numeric::RunSpec* l : numeric::campaign_laws(cs.scenario)) laws.push_back(l->name);
  if (merged.result.laws != laws || merged.result.envelopes.size() != laws.size()) {
    throw UsageError(fmt::format("the shards' laws {} are not the campaign laws of '{}' ({})",
                                 nlohmann::json(merged.result.laws).dump(), source,
                                 nlohmann::json(laws).dump()));
  }
  StagedOutput output("out", o.out, montecarlo_output_owned);
  studies::CampaignReport report;
  try {
    report = studies::campaign_report_of_merge(merged.report, std::move(merged.result));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  output.write([&] { studies::write_campaign_output(cs.scenario, report, output.staging()); });
  output.commit();
  print_montecarlo_summary(report, o.json, output.target() / "montecarlo.json");
  return kDone;
}

int merge_verify(const MergeOptions& o, const std::vector<ShardReport>& shards) {
  const numeric::Registry registry = studies::verify_registry();
  const MergedVerify merged = merge_verify_reports(shards, registry, 0);
  StagedOutput output("out", o.out, verify_output_owned);
  VerifyRun run;
  run.seed = merged.seed;
  run.samples = merged.samples;
  run.only = merged.only;
  run.json = o.json;
  return write_verify_output(output, merged.records, run);
}

int run_merge(const MergeOptions& o) {
  std::vector<ShardReport> shards;
  std::optional<bool> montecarlo;
  for (const auto& d : o.dirs) {
    const fs::path dir(d);
    // An error other than "not there" (a link loop, no permission) is named, not thrown on.
    std::error_code ec;
    const auto missing = [&] {
      return ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
    };
    const fs::file_status st = fs::status(dir, ec);
    if (ec && !missing()) throw UsageError(fmt::format("'{}' cannot be read: {}", d, ec.message()));
    if (!fs::is_directory(st)) throw UsageError(fmt::format("'{}' is not a folder", d));
    const auto holds = [&](const char* file) {
      const fs::file_status f = fs::status(dir / file, ec);
      if (ec && !missing()) {
        throw UsageError(fmt::format("'{}': {} cannot be read: {}", d, file, ec.message()));
      }
      return fs::exists(f);
    };
    const bool mc = holds("montecarlo.json"), ver = holds("verification.json");
    if (mc == ver) {
      throw UsageError(fmt::format(
          "'{}' holds {} (a shard folder of ppfxt verify holds verification.json, one of ppfxt "
          "montecarlo montecarlo.json)",
          d, mc ? "both verification.json and montecarlo.json" : "no report"));
    }
    if (montecarlo && *montecarlo != mc) {
      throw UsageError(
          fmt::format("'{}' and '{}' are not shards of one campaign (a verify and a "
                      "montecarlo report)",
                      o.dirs.front(), d));
    }
    montecarlo = mc;
    shards.push_back({d, read_report(dir / (mc ? "montecarlo.json" : "verification.json"), d)});
  }
  if (!o.scenario.empty() && !*montecarlo) {
    throw UsageError("--scenario: only a montecarlo campaign has a scenario file");
  }
  return *montecarlo ? merge_montecarlo(o, shards) : merge_verify(o, shards);
}

}  // namespace

Command add_merge_command(CLI::App& root) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* app = root.add_subcommand(
      "merge", "Merge the output folders of --shard K/N runs into the report of the campaign");
  app->add_option("dirs", options->dirs, "the output folders of the shards 0/N ... N-1/N")
      ->required();
  app->add_option("--out", options->out, "output directory of the merged report")->required();
  app->add_option("--scenario", options->scenario,
                  "montecarlo: the scenario file, when it is not where the shards read it");
  app->add_flag("--json", options->json, "print the merged report (verify) or summary as JSON");
  app->add_flag("--no-cache", options->no_cache,
                "montecarlo: compile a law.model kernel of the scenario into a private folder, "
                "removed after (the kernel cache is neither read nor written)");
  return {app, [options] { return run_merge(*options); }};
}

}  // namespace ppfxt::app
