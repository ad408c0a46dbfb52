// The exact sum of doubles (a Kulisch long accumulator), for the sums of the sampled claims'
// accumulators (RatioStats' sum of logarithms, numeric/engine/statistics.hpp). A floating-point
// sum depends on the order of its terms; the shards of a campaign (--shard K/N, ppfxt-mpi) add
// the samples i % N == K, so only a sum that does not depend on the order merges to the single
// run's. ExactSum keeps every finite term exactly, as a fixed-point integer whose last bit is
// 2^-1074 (the smallest subnormal) and whose range covers 2^64 terms up to DBL_MAX; value() is
// the exact sum rounded once to the nearest double (ties to even). So add() and merge() in any
// order and grouping give the same value, and state()/load_state() keep it exactly.
// Non-finite terms are counted: value() is NaN after a NaN or after both +inf and -inf, else
// +-inf after an infinite term.
// Preconditions: at most 2^64 terms. load_state throws std::invalid_argument on a state that
// state() cannot have written (a limb out of range, a count missing) and names what is wrong.
#pragma once

#include <array>
#include <cstdint>

#include <nlohmann/json.hpp>

namespace ppfxt::numeric {

class ExactSum {
 public:
  /// Adds one term (noexcept, allocation-free: a few integer additions).
  void add(double x) noexcept;
  /// Adds the terms of another sum.
  void merge(const ExactSum& o) noexcept;
  /// The exact sum rounded to the nearest double (ties to even); see the file comment for
  /// non-finite terms.
  double value() const noexcept;

  /// The sum as JSON and back: {"negative", "offset", "limbs" (32-bit digits of the magnitude
  /// from limb `offset` up), "nan", "pos_inf", "neg_inf"}; load_state(state()) is the same sum.
  nlohmann::json state() const;
  void load_state(const nlohmann::json& j);

 private:
  /// Limbs of 32 bits held in int64 (carries are propagated lazily): bit 0 is 2^-1074; 2098
  /// bits reach DBL_MAX, 64 more hold the carries of 2^64 terms, one more limb the sign.
  static constexpr int kLimbBits = 32;
  static constexpr int kLimbs = (2098 + 64) / kLimbBits + 2;
  /// Additions between two carry propagations: each adds less than 2^32 to a limb, so limbs
  /// stay far inside int64 (2^30 * 2^32 = 2^62).
  static constexpr std::uint64_t kNormaliseEvery = std::uint64_t{1} << 30;

  void normalise() noexcept;

  std::array<std::int64_t, kLimbs> limbs_{};
  std::uint64_t pending_ = 0;
  std::uint64_t nan_ = 0, pos_inf_ = 0, neg_inf_ = 0;
};

}  // namespace ppfxt::numeric
