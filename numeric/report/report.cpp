#include "numeric/report/report.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/core.h>

#include "numeric/report/json_text.hpp"
#include "numeric/report/report_digest.hpp"

namespace ppfxt::numeric {

namespace {

namespace fs = std::filesystem;

/// Indentation of verification.json (spaces per level).
constexpr int kReportJsonIndent = 2;

/// A Markdown table cell: one line, '|' escaped.
std::string cell(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string shard_text(const Shard& s) { return fmt::format("{}/{}", s.index, s.count); }

fs::path temp_name(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  return path.parent_path() / fmt::format(".{}.tmp-{}-{}", path.filename().string(),
                                          static_cast<long>(::getpid()), counter++);
}

/// Writes `text` completely to a temporary file next to `path`; returns its name.
fs::path write_temp(const fs::path& path, const std::string& text) {
  const fs::path tmp = temp_name(path);
  errno = 0;
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    const int err = errno;
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path.string() + ": " +
                             (err ? std::strerror(err) : "write error"));
  }
  return tmp;
}

void rename_into_place(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path.string() + ": " + ec.message());
  }
}

}  // namespace

std::vector<Finding> gather_findings(const std::vector<ClaimRecord>& records) {
  std::vector<Finding> out;
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& r : records) {
    for (const auto& f : r.result.findings) {
      if (seen.emplace(f.source, f.what).second) out.push_back(f);
    }
  }
  return out;
}

VerifyReport make_verify_report(std::vector<ClaimRecord> records, ReportRun run) {
  VerifyReport report{std::move(records), {}, std::move(run)};
  report.findings = gather_findings(report.records);
  return report;
}

nlohmann::json report_json(const VerifyReport& report) {
  const std::vector<ClaimRecord>& records = report.records;
  const ReportRun& run = report.run;
  nlohmann::json claims = nlohmann::json::array();
  for (const auto& r : records) claims.push_back(to_json(r));
  nlohmann::json findings = nlohmann::json::array();
  for (const auto& f : report.findings) findings.push_back(to_json(f));
  // Every verdict, with 0 for those no claim has (a JSON object is written in key order).
  std::map<std::string, int> counts;
  for (Verdict v : kAllVerdicts) counts[std::string(verdict_name(v))] = 0;
  for (const auto& r : records) ++counts[std::string(verdict_name(r.verdict()))];
  nlohmann::json out{{"tool", "ppfxt"},
                     {"version", run.version},
                     {"seed", run.seed},
                     {"run",
                      {{"samples", run.samples},
                       {"shard", shard_text(run.shard)},
                       {"only", run.only},
                       {"wall_seconds", run.wall_seconds}}},
                     {"verdict_counts", counts},
                     {"claims", std::move(claims)},
                     {"findings", std::move(findings)}};
  if (!run.shard_state.is_null()) {
    out["shard_state"] = run.shard_state;
    seal_report(out);  // a shard's report carries its digest for the merge
  }
  return out;
}

nlohmann::json report_json(const std::vector<ClaimRecord>& records, const ReportRun& run) {
  return report_json(make_verify_report(records, run));
}

std::string report_markdown(const VerifyReport& report) {
  const std::vector<ClaimRecord>& records = report.records;
  const ReportRun& run = report.run;
  std::string md;
  md += "# ppfxt verification report\n\n";
  md +=
      "Claims of *Prescribed Performance Adaptive Fixed-Time Attitude Tracking Control of a "
      "3-DOF Helicopter with Small Overshoot*, checked by computation. Verdicts: `holds` (no "
      "counterexample in the seeded samples, near misses rechecked at 50 digits), `certified` "
      "(interval or symbolic proof), `fails` (a rechecked counterexample is the witness), "
      "`misprint` (fails as printed, a stated correction holds), `loose` (holds; the tight "
      "value is reported), `undecided` (a proof was attempted and did not finish; what is left "
      "is reported), `unstated` (the paper uses a symbol or condition it never defines or "
      "states; the reading ppfxt takes is reported).\n\n";
  md += "## Run\n\n";
  md += "| parameter | value |\n|---|---|\n";
  md += fmt::format("| ppfxt version | {} |\n", cell(run.version));
  md += fmt::format("| seed | {} |\n", run.seed);
  md += fmt::format("| samples | {} |\n",
                    run.samples ? std::to_string(run.samples) : "each claim's default");
  md += fmt::format("| shard | {} |\n", shard_text(run.shard));
  md += fmt::format("| claims selected (--only) | `{}` |\n", cell(run.only));
  md += fmt::format("| wall time of the checks | {:.3f} s |\n\n", run.wall_seconds);

  std::map<std::string, int> counts;
  for (const auto& r : records) ++counts[std::string(verdict_name(r.verdict()))];
  md += fmt::format("{} claims:", records.size());
  bool first = true;
  for (const auto& [name, n] : counts) {
    md += fmt::format("{} {} `{}`", first ? "" : ",", n, name);
    first = false;
  }
  md += ".\n\n";

  md += "## Claims\n\n";
  md += "| claim | source | verdict | evidence |\n|---|---|---|---|\n";
  for (const auto& r : records) {
    md += fmt::format("| `{}` | {} | **{}** | {} |\n", cell(r.spec->id), cell(r.spec->source),
                      verdict_name(r.verdict()), cell(r.result.evidence));
  }
  md += "\n## Findings\n\n";
  const std::vector<Finding>& findings = report.findings;
  if (findings.empty()) md += "None shown by the claims run.\n";
  for (const auto& f : findings) {
    md += fmt::format("- **{}**: {}\n  Evidence: {}\n", f.source, f.what, f.evidence);
  }
  md += "\n## Claims in detail (worst cases)\n\n";
  for (const auto& r : records) {
    md += fmt::format("### `{}` ({})\n\n", r.spec->id, r.spec->source);
    md += fmt::format("Statement: {}\n\n", r.spec->statement);
    md += fmt::format(
        "Verdict **{}**; {} samples, {} rechecked at 50 digits, {:.3f} s; checker "
        "test `{}`.\n\n",
        verdict_name(r.verdict()), r.result.samples, r.result.rechecks, r.seconds, r.spec->test);
    const auto block = [&](const char* label, const nlohmann::json& j) {
      if (j.is_null() || (j.is_object() && j.empty())) return;
      md += fmt::format("{}:\n\n```json\n{}\n```\n\n", label, json_text(j, kReportJsonIndent));
    };
    block("Worst case", r.result.worst);
    block("Witness", r.result.witness);
    block("Tight value", r.result.tight);
    block("Certificate", r.result.certificate);
  }
  return md;
}

void write_file_atomically(const fs::path& path, const std::string& text) {
  rename_into_place(write_temp(path, text), path);
}

std::string report_markdown(const std::vector<ClaimRecord>& records, const ReportRun& run) {
  return report_markdown(make_verify_report(records, run));
}

ReportFiles write_report(const fs::path& dir, const std::vector<ClaimRecord>& records,
                         const ReportRun& run) {
  return write_report(dir, make_verify_report(records, run));
}

ReportFiles write_report(const fs::path& dir, const VerifyReport& report) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  const ReportFiles files{dir / "verification.json", dir / "verification.md"};
  // Both documents are built and written in full before either replaces the old one.
  const fs::path json_tmp =
      write_temp(files.json, json_text(report_json(report), kReportJsonIndent) + "\n");
  fs::path md_tmp;
  try {
    md_tmp = write_temp(files.markdown, report_markdown(report));
  } catch (...) {
    fs::remove(json_tmp, ec);
    throw;
  }
  try {
    rename_into_place(json_tmp, files.json);
  } catch (...) {
    fs::remove(md_tmp, ec);
    throw;
  }
  rename_into_place(md_tmp, files.markdown);
  return files;
}

}  // namespace ppfxt::numeric
