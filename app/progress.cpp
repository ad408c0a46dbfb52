#include "app/progress.hpp"

#include <algorithm>
#include <cstdio>

#include <fmt/core.h>

namespace ppfxt::app {

namespace {
/// ANSI "erase to end of line", after a carriage return.
constexpr const char* kClearLine = "\r\033[K";
}  // namespace

void TerminalProgress::start(std::string_view claim_id) {
  std::lock_guard lock(mutex_);
  current_ = claim_id;
  started_ = std::chrono::steady_clock::now();
  last_draw_ = {};
  fmt::print(stderr, "{}  {} ...", kClearLine, current_);
  std::fflush(stderr);
}

void TerminalProgress::update(std::string_view claim_id, std::uint64_t done, std::uint64_t total) {
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < kRedrawInterval && done < total) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  fmt::print(stderr, "{}{}", kClearLine, bar_line(claim_id, done, total, elapsed));
  std::fflush(stderr);
}

std::string TerminalProgress::bar_line(std::string_view claim_id, std::uint64_t done,
                                       std::uint64_t total, double elapsed_seconds) {
  const double fraction =
      total ? std::min(1.0, static_cast<double>(done) / static_cast<double>(total)) : 1.0;
  const int filled = static_cast<int>(fraction * kBarWidth + 0.5);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kBarWidth - filled), '-');
  const double rate = elapsed_seconds > 0 ? static_cast<double>(done) / elapsed_seconds : 0.0;
  return fmt::format("  {}  [{}] {:>12}/{:<12} {:.2g}/s", claim_id, bar, done, total, rate);
}

std::string TerminalProgress::simulation_line(std::string_view scenario, double done_s,
                                              double total_s, double elapsed_seconds) {
  const double fraction = total_s > 0 ? std::clamp(done_s / total_s, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(fraction * kBarWidth + 0.5);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kBarWidth - filled), '-');
  std::string left = "?";
  if (fraction > 0) left = fmt::format("~{:.0f} s", elapsed_seconds * (1 - fraction) / fraction);
  return fmt::format("  {}  [{}] {:>9.1f}/{:.1f} s simulated   elapsed {:.0f} s, {} left", scenario,
                     bar, done_s, total_s, elapsed_seconds, left);
}

void TerminalProgress::finish(std::string_view claim_id, numeric::Verdict verdict, double seconds) {
  std::lock_guard lock(mutex_);
  fmt::print(stderr, "{}  {:<40} {:<10} {:8.2f} s\n", kClearLine, claim_id,
             numeric::verdict_name(verdict), seconds);
  std::fflush(stderr);
  current_.clear();
}

}  // namespace ppfxt::app
