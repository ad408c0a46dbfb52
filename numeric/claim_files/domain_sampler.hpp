// The sample points of a claim file's domain (numeric/claim_files/claim_file.hpp), drawn from the
// seeded streams of numeric/engine/sampler.hpp: point i of claim `id` under `seed` is the same in
// every run. Per variable:
//   - a bounded interval: uniform, and log-uniform half of the time when it lies on one side of
//     0 over more than kLogSpanRatio (every decade reached);
//   - a half-line or the whole line: log-uniform over 10^-kDecades .. 10^kDecades from its end
//     (or both signs, and 0, on the whole line);
//   - each closed end itself with probability kEdgeProbability, an open one approached within
//     one ulp;
//   - an integer variable: the draw rounded to an integer of the domain.
// Every coordinate lies in the stated domain exactly: the ends are turned into doubles inward
// (the smallest double >= a closed lower end, > an open one), so a point drawn is a point of the
// claim. Throws std::invalid_argument (DomainSampler) on an end beyond the double range or an
// integer domain past 2^53.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "numeric/claim_files/claim_file.hpp"
#include "numeric/engine/sampler.hpp"

namespace ppfxt::claim_files {

/// Decades of a half-line's log-uniform draw on either side of 1.
inline constexpr double kDecades = 12;
/// A one-signed bounded interval wider than this ratio (hi/lo) is also drawn log-uniformly.
inline constexpr double kLogSpanRatio = 1e3;
/// Probability of each closed end (and of 0 on the whole line) per draw: the edges, where
/// claims of this kind are tight, get about 6% of the points each.
inline constexpr double kEdgeProbability = 1.0 / 16;

class DomainSampler {
 public:
  explicit DomainSampler(const std::vector<Variable>& vars);
  /// Point `index` of the stream (seed, id).
  std::vector<double> draw(std::uint64_t seed, std::string_view id, std::uint64_t index) const;
  /// The double ends of every coordinate (inward, as above); +-inf for an infinite end.
  double lower(std::size_t i) const { return c_[i].lo; }
  double upper(std::size_t i) const { return c_[i].hi; }
  /// Whether x lies in the domain (each coordinate within its double ends, integral where the
  /// variable is an integer).
  bool contains(const std::vector<double>& x) const;

 private:
  struct Coordinate {
    double lo, hi;  ///< inward double ends (+-inf when infinite)
    bool integer = false;
  };
  double draw_one(const Coordinate& c, numeric::SampleStream& s) const;
  std::vector<Coordinate> c_;
};

}  // namespace ppfxt::claim_files
