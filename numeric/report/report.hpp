// The verification report of `ppfxt verify` (docs/design.md section 7):
//   <dir>/verification.json  {"tool":"ppfxt","version","seed","run":{...},
//                             "claims":[to_json(ClaimRecord)...],"findings":[to_json(Finding)...]}
//                            and, for a shard run, "shard_state" and the report's "digest"
//                            (numeric/report/report_digest.hpp)
//   <dir>/verification.md    title, run parameters, a table claim | source | verdict | evidence,
//                            the findings (source, what, evidence), then each claim's worst case.
// Every double is written with 17 significant digits (numeric/report/json_text.hpp). The findings
// are those of every ClaimResult, in claim order, de-duplicated on (source, what): two claims that
// show the same misprint list it once, with the first claim's evidence.
//
// write_report writes both files to temporary names in <dir> first and renames them into place
// only once both are complete, so an error (full disk, unwritable directory) leaves no
// half-written report: the previous report, if any, stays as it was. Throws std::runtime_error
// naming the file that could not be written.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric {

/// The parameters of one verify run, printed in both files.
struct ReportRun {
  std::string version = "unknown";  ///< ppfxt version (PPFXT_VERSION)
  std::uint64_t seed = 0;           ///< --seed
  std::uint64_t samples = 0;        ///< --samples (0 = each claim's default)
  Shard shard{};                    ///< --shard K/N
  std::string only = "*";           ///< --only glob
  double wall_seconds = 0;          ///< wall time of the claim runs, seconds
  /// A shard run's campaign states for `ppfxt merge` (studies/verify.hpp shard_state_json),
  /// written as "shard_state" when not null.
  nlohmann::json shard_state = nullptr;
};

/// The findings of every record, in order, de-duplicated on (source, what).
std::vector<Finding> gather_findings(const std::vector<ClaimRecord>& records);

/// One verify run as a value (what studies/verify.hpp returns and both report files are written
/// from): the records in claim order, their findings (gather_findings) and the run.
struct VerifyReport {
  std::vector<ClaimRecord> records;
  std::vector<Finding> findings;
  ReportRun run;
};

/// The report of `records`, with their findings gathered.
VerifyReport make_verify_report(std::vector<ClaimRecord> records, ReportRun run);

/// The verification.json document.
nlohmann::json report_json(const VerifyReport& report);
nlohmann::json report_json(const std::vector<ClaimRecord>& records, const ReportRun& run);

/// The verification.md document.
std::string report_markdown(const VerifyReport& report);
std::string report_markdown(const std::vector<ClaimRecord>& records, const ReportRun& run);

/// Paths of the two report files in `dir`.
struct ReportFiles {
  std::filesystem::path json;
  std::filesystem::path markdown;
};

/// Writes verification.json and verification.md into `dir` (created if missing), atomically as
/// described above. Returns their paths.
ReportFiles write_report(const std::filesystem::path& dir, const VerifyReport& report);
ReportFiles write_report(const std::filesystem::path& dir, const std::vector<ClaimRecord>& records,
                         const ReportRun& run);

/// Writes `text` to `path` through a temporary file in the same directory and a rename.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace ppfxt::numeric
