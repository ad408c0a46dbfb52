// The progress bar of `ppfxt verify` on a terminal (stderr only): one line per claim,
//   "  remark1.t1_lt_t2  [##########----------]   5000000/10000000   2.1e+06/s"
// redrawn at most every kRedrawInterval, and replaced by the claim's verdict line when the claim
// finishes. Thread-safe: sampled claims report from several threads.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>

#include "numeric/engine/claim.hpp"

namespace ppfxt::app {

class TerminalProgress final : public numeric::Progress {
 public:
  /// Redraws faster than this are skipped (a terminal cannot show them and they cost time).
  static constexpr std::chrono::milliseconds kRedrawInterval{100};
  /// Width of the bar in characters.
  static constexpr int kBarWidth = 24;

  /// Before a claim runs: its id.
  void start(std::string_view claim_id) override;
  /// The bar of the running claim (redrawn at most every kRedrawInterval).
  void update(std::string_view claim_id, std::uint64_t done, std::uint64_t total) override;
  /// After the claim ran: its verdict line.
  void finish(std::string_view claim_id, numeric::Verdict verdict, double seconds) override;

  /// The bar line (without the leading carriage return) for `done` of `total` samples after
  /// `elapsed_seconds`.
  static std::string bar_line(std::string_view claim_id, std::uint64_t done, std::uint64_t total,
                              double elapsed_seconds);

  /// The line of `ppfxt simulate`: `done_s` of `total_s` simulated seconds (all runs together)
  /// after `elapsed_seconds` of wall time, with the wall time left at the rate so far, e.g.
  ///   "  sim2  [######------------------]    15.0/60.0 s simulated   elapsed 3 s, ~9 s left"
  static std::string simulation_line(std::string_view scenario, double done_s, double total_s,
                                     double elapsed_seconds);

 private:
  std::mutex mutex_;
  std::string current_;
  std::chrono::steady_clock::time_point started_{}, last_draw_{};
};

}  // namespace ppfxt::app
