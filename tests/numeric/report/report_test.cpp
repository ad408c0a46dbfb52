// Tests of numeric/report/report.cpp with synthetic claims: the JSON has the docs/design.md section
// 7 schema and 17 significant digits, findings are gathered and de-duplicated, the Markdown table
// has one row per claim, and a failed write leaves no file behind.
#include "numeric/report/report.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/temp_dir.hpp"

#include "numeric/report/json_text.hpp"

namespace ppfxt::numeric {
namespace {

namespace fs = std::filesystem;

using ppfxt::test::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// Two synthetic claims; both show the same finding on (28), the second one also one on Lemma 4.
struct Synthetic {
  ClaimSpec a{"synthetic.holds", "Lemma 1", "x | y >= 0", "report_test.cpp:Report.X", nullptr};
  ClaimSpec b{"synthetic.misprint", "(28)", "c_3u as printed", "report_test.cpp:Report.Y", nullptr};
  std::vector<ClaimRecord> records;
  Synthetic() {
    ClaimResult ra;
    ra.verdict = Verdict::holds;
    ra.samples = 1000;
    ra.worst = {{"relative_margin", 0.1}, {"point", {{"p", 1.0 / 3.0}}}};
    ra.evidence = "worst relative margin 0.1 | fine";
    ra.findings = {{"(28)", "c_3u has a sign misprint", "residual 2 at t = 0"}};
    ClaimResult rb;
    rb.verdict = Verdict::misprint;
    rb.samples = 10;
    rb.witness = {{"margin_mp50", -2.0}};
    rb.evidence = "printed form off by 2";
    rb.findings = {{"(28)", "c_3u has a sign misprint", "other evidence"},
                   {"Lemma 4", "I_ef carries mu1, mu2 in both T5 and T6", "T5 differs"}};
    records.push_back({&a, ra, 0.25});
    records.push_back({&b, rb, 0.5});
  }
};

TEST(Report, FindingsAreGatheredInOrderAndDeduplicated) {
  Synthetic s;
  const auto f = gather_findings(s.records);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].source, "(28)");
  EXPECT_EQ(f[0].evidence, "residual 2 at t = 0");  // the first claim's evidence is kept
  EXPECT_EQ(f[1].source, "Lemma 4");
}

TEST(Report, JsonHasTheDesignSchema) {
  Synthetic s;
  ReportRun run;
  run.version = "9.9.9";
  run.seed = 42;
  const auto j = report_json(s.records, run);
  EXPECT_EQ(j.at("tool"), "ppfxt");
  EXPECT_EQ(j.at("version"), "9.9.9");
  EXPECT_EQ(j.at("seed"), 42);
  ASSERT_EQ(j.at("claims").size(), 2u);
  for (const char* key : {"id", "source", "statement", "verdict", "samples", "worst", "witness",
                          "tight", "seconds"}) {
    EXPECT_TRUE(j["claims"][0].contains(key)) << key;
  }
  EXPECT_EQ(j["claims"][1]["verdict"], "misprint");
  // Every verdict is counted, zeros included.
  EXPECT_EQ(j["verdict_counts"]["holds"], 1);
  EXPECT_EQ(j["verdict_counts"]["misprint"], 1);
  EXPECT_EQ(j["verdict_counts"]["undecided"], 0);
  EXPECT_EQ(j["verdict_counts"]["unstated"], 0);
  EXPECT_EQ(j["verdict_counts"].size(), 7u);
  EXPECT_TRUE(j["claims"][0]["witness"].is_null());
  ASSERT_EQ(j.at("findings").size(), 2u);
  EXPECT_EQ(j["findings"][1]["source"], "Lemma 4");
}

TEST(Report, FilesRoundTripDoublesWith17Digits) {
  Synthetic s;
  TempDir dir;
  const auto files = write_report(dir.path / "report", s.records, ReportRun{});
  const std::string text = slurp(files.json);
  // 1/3 needs all 17 digits to read back as the same double.
  EXPECT_NE(text.find("0.33333333333333331"), std::string::npos) << text;
  const auto back = nlohmann::json::parse(text);
  EXPECT_EQ(back["claims"][0]["worst"]["point"]["p"].get<double>(), 1.0 / 3.0);
  const std::string md = slurp(files.markdown);
  EXPECT_NE(md.find("| claim | source | verdict | evidence |"), std::string::npos);
  EXPECT_NE(md.find("| `synthetic.misprint` | (28) | **misprint** | printed form off by 2 |"),
            std::string::npos)
      << md;
  // A '|' inside a cell is escaped so the table keeps four columns.
  EXPECT_NE(md.find("worst relative margin 0.1 \\| fine"), std::string::npos);
  EXPECT_NE(md.find("- **Lemma 4**: I_ef carries mu1, mu2 in both T5 and T6"), std::string::npos);
  // Only the two report files are left, no temporaries.
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path / "report")) ++n;
  EXPECT_EQ(n, 2u);
}

TEST(Report, DirectoryThatCannotBeCreatedIsAnError) {
  Synthetic s;
  TempDir dir;
  std::ofstream(dir.path / "plain_file") << "x";
  EXPECT_THROW(write_report(dir.path / "plain_file" / "report", s.records, ReportRun{}),
               std::runtime_error);
}

TEST(Report, FailedRenameLeavesNoTemporaryAndNoMarkdown) {
  // verification.json is a non-empty directory, so the JSON cannot be renamed into place (this
  // works as root too, unlike a permission test): the Markdown must not be written either.
  Synthetic s;
  TempDir dir;
  fs::create_directories(dir.path / "verification.json" / "occupied");
  try {
    write_report(dir.path, s.records, ReportRun{});
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("verification.json"), std::string::npos) << e.what();
  }
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path)) ++n;
  EXPECT_EQ(n, 1u);  // only the obstacle
  EXPECT_FALSE(fs::exists(dir.path / "verification.md"));
}

TEST(Report, ExistingReportIsReplacedWhole) {
  Synthetic s;
  TempDir dir;
  write_report(dir.path, s.records, ReportRun{});
  std::vector<ClaimRecord> one{s.records[0]};
  const auto files = write_report(dir.path, one, ReportRun{});
  const auto j = nlohmann::json::parse(slurp(files.json));
  EXPECT_EQ(j["claims"].size(), 1u);
}

TEST(JsonText, NonFiniteIsNullAndDoublesHave17Digits) {
  const nlohmann::json j{{"a", 0.1}, {"b", std::numeric_limits<double>::infinity()}, {"c", 3}};
  EXPECT_EQ(json_text(j, -1), R"({"a":0.10000000000000001,"b":null,"c":3})");
}

TEST(JsonText, NegativeZeroReadsBackWithItsSign) {
  // A shard's report carries its points to the merge as text: -0.0 must come back as -0.0.
  const nlohmann::json j{{"w1", -0.0}, {"w2", 0.0}};
  const auto back = nlohmann::json::parse(json_text(j, -1));
  EXPECT_TRUE(std::signbit(back["w1"].get<double>()));
  EXPECT_FALSE(std::signbit(back["w2"].get<double>()));
  EXPECT_EQ(json_text(back, -1), json_text(j, -1));
}

}  // namespace
}  // namespace ppfxt::numeric
