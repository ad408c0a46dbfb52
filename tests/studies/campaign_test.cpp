// studies/campaign.hpp: the scenario file of a campaign is opened and read once, and the hash in
// its report is that of the bytes parsed; a scenario without a campaign is bad input.
#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "numeric/engine/sampler.hpp"
#include "studies/campaign.hpp"
#include "tests/temp_dir.hpp"

namespace ppfxt::studies {
namespace {

namespace fs = std::filesystem;

/// The times `path` was opened for reading and closed while `f` ran (inotify's IN_CLOSE_NOWRITE;
/// IN_OPEN is watched too, because inotify merges an event into an identical one just before it,
/// so that two closes in a row would count once).
template <class F>
int reads_of(const fs::path& path, F f) {
  const int in = ::inotify_init1(IN_NONBLOCK);
  if (in < 0) throw std::runtime_error(std::string("inotify_init1: ") + std::strerror(errno));
  if (::inotify_add_watch(in, path.c_str(), IN_OPEN | IN_CLOSE_NOWRITE) < 0) {
    ::close(in);
    throw std::runtime_error(std::string("inotify_add_watch: ") + std::strerror(errno));
  }
  try {
    f();
  } catch (...) {
    ::close(in);
    throw;
  }
  int closes = 0;
  alignas(inotify_event) char buf[4096];
  for (ssize_t n; (n = ::read(in, buf, sizeof buf)) > 0;) {
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
      closes += (e->mask & IN_CLOSE_NOWRITE) ? 1 : 0;
      at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
    }
  }
  ::close(in);
  return closes;
}

TEST(Campaign, TheScenarioFileIsReadOnceAndItsHashIsOfTheBytesParsed) {
  test::TempDir dir;
  const fs::path file = dir.path / "sim2.toml";
  fs::copy_file(fs::path(PPFXT_SOURCE_DIR) / "scenarios" / "sim2.toml", file);
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string text = bytes.str();
  CampaignScenario cs;
  EXPECT_EQ(reads_of(file, [&] { cs = load_campaign_scenario(file.string()); }), 1);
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

TEST(Campaign, AFolderGivenAsTheScenarioIsBadInput) {
  test::TempDir dir;
  EXPECT_THROW((void)load_campaign_scenario(dir.path.string()), std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::studies
