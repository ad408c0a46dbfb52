#include "numeric/engine/sampler.hpp"

#include <cmath>
#include <stdexcept>

namespace ppfxt::numeric {

double SampleStream::log_uniform(double lo, double hi) {
  if (!(lo > 0 && hi > lo)) throw std::invalid_argument("log_uniform needs 0 < lo < hi");
  return std::exp(uniform(std::log(lo), std::log(hi)));
}

double SampleStream::edge_biased(double lo, double hi, double min_gap) {
  if (!(hi > lo)) throw std::invalid_argument("edge_biased needs lo < hi");
  const double half = (hi - lo) / 2;
  double x;
  if (chance(0.5)) {
    const double gap = log_uniform(std::min(min_gap, half / 2), half);
    x = chance(0.5) ? lo + gap : hi - gap;
  } else {
    x = uniform(lo, hi);
  }
  // Rounding can land on an end for tiny gaps: step back inside.
  if (!(x > lo)) x = std::nextafter(lo, hi);
  if (!(x < hi)) x = std::nextafter(hi, lo);
  return x;
}

std::int64_t SampleStream::integer(std::int64_t lo, std::int64_t hi) {
  if (hi < lo) throw std::invalid_argument("integer needs lo <= hi");
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
  return lo + static_cast<std::int64_t>(span == 0 ? bits() : bits() % span);
}

}  // namespace ppfxt::numeric
