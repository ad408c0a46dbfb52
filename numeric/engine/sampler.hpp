// Counter-based, seeded sampling (docs/design.md section 5). A sample is a pure function of
// (seed, claim id, sample index): SampleStream(seed, "remark1.t1_lt_t2", i) yields the same
// numbers in any process, thread or shard, so `--shard K/N` campaigns merge exactly.
// The draws reach the edges of each domain on purpose: open-interval draws put mass within
// 1e-16 of both ends, scale draws are log-uniform over many decades.
#pragma once

#include <cstdint>
#include <string_view>

namespace ppfxt::numeric {

/// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// FNV-1a of a claim id: the stream key.
constexpr std::uint64_t stream_key(std::string_view id) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : id) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return h;
}

/// The random numbers of one sample: draw j of sample `index` of stream `key` under `seed`.
class SampleStream {
 public:
  SampleStream(std::uint64_t seed, std::uint64_t key, std::uint64_t index)
      : base_(mix64(mix64(seed ^ mix64(key)) ^ index)) {}
  SampleStream(std::uint64_t seed, std::string_view id, std::uint64_t index)
      : SampleStream(seed, stream_key(id), index) {}

  /// Next raw 64-bit draw.
  std::uint64_t bits() { return mix64(base_ + 0x632be59bd9b4e019ULL * ++counter_); }
  /// Uniform on the open interval (0, 1), 53 random bits.
  double uniform01() { return (static_cast<double>(bits() >> 11) + 0.5) * 0x1.0p-53; }
  /// Uniform on [lo, hi].
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Log-uniform on [lo, hi], 0 < lo < hi: every decade equally likely.
  double log_uniform(double lo, double hi);
  /// A point of the open interval (lo, hi) whose distance to an end is log-uniform in
  /// [min_gap, (hi - lo)/2] half of the time (either end with equal odds) and uniform otherwise.
  /// The result is strictly inside (lo, hi).
  double edge_biased(double lo, double hi, double min_gap = 1e-15);
  /// Integer uniform in [lo, hi].
  std::int64_t integer(std::int64_t lo, std::int64_t hi);
  /// True with probability `prob`.
  bool chance(double prob) { return uniform01() < prob; }

 private:
  std::uint64_t base_;
  std::uint64_t counter_ = 0;
};

}  // namespace ppfxt::numeric
