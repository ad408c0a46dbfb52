// studies/campaign.hpp: the scenario file of a campaign is read once, and the hash in its report
// is that of the bytes parsed.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "numeric/engine/sampler.hpp"
#include "studies/campaign.hpp"
#include "tests/temp_dir.hpp"

namespace ppfxt::studies {
namespace {

namespace fs = std::filesystem;

/// How long the writer of the pipe below waits for a second reader: far longer than a second
/// open(2) of a file just read takes, short enough for the suite.
constexpr auto kSecondReaderWait = std::chrono::seconds(2);

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes `text` to whoever opens `fifo` for reading. A reader opening it again within
/// kSecondReaderWait is served `text` with a comment appended (other bytes, the same scenario),
/// so a loader that opens the file twice hashes bytes it did not parse.
void serve_fifo(const fs::path& fifo, const std::string& text) {
  const auto put = [](int fd, const std::string& s) {
    for (std::size_t at = 0; at < s.size();) {
      const ssize_t n = ::write(fd, s.data() + at, s.size() - at);
      if (n <= 0) return;
      at += static_cast<std::size_t>(n);
    }
  };
  const int first = ::open(fifo.c_str(), O_WRONLY);  // waits for the first reader
  if (first < 0) return;
  put(first, text);
  ::close(first);
  const auto until = std::chrono::steady_clock::now() + kSecondReaderWait;
  while (std::chrono::steady_clock::now() < until) {
    // Without a reader, a non-blocking open for writing fails with ENXIO.
    const int again = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (again >= 0) {
      put(again, text + "\n# read twice\n");
      ::close(again);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

TEST(Campaign, TheScenarioFileIsReadOnceAndItsHashIsOfTheBytesParsed) {
  test::TempDir dir;
  const std::string text = slurp(fs::path(PPFXT_SOURCE_DIR) / "scenarios" / "sim2.toml");
  const fs::path fifo = dir.path / "sim2.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  std::thread writer(serve_fifo, fifo, text);
  CampaignScenario cs;
  try {
    cs = load_campaign_scenario(fifo.string());
  } catch (...) {
    writer.join();
    throw;
  }
  writer.join();
  EXPECT_EQ(cs.fnv1a, fmt::format("{:016x}", numeric::stream_key(text)));
  EXPECT_EQ(cs.scenario.name, "sim2");
  EXPECT_TRUE(cs.scenario.montecarlo.has_value());
}

TEST(Campaign, AScenarioWithoutACampaignIsBadInputNamingTheSection) {
  try {
    (void)load_campaign_scenario((fs::path(PPFXT_SOURCE_DIR) / "scenarios" / "sim1.toml").string());
    FAIL() << "sim1.toml has no [montecarlo] section";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has no [montecarlo] section"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ppfxt::studies
