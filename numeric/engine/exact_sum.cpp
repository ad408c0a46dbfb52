#include "numeric/engine/exact_sum.hpp"

#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ppfxt::numeric {

namespace {

constexpr std::int64_t kLimbBase = std::int64_t{1} << 32;
constexpr std::int64_t kLimbMask = kLimbBase - 1;
/// The exponent of bit 0 of the accumulator: the smallest subnormal is 2^-1074.
constexpr int kBit0Exponent = -1074;

/// Propagates the carries: every limb but the last in [0, 2^32), the last one signed. C++20
/// defines >> of a negative value as the arithmetic (floor) shift.
template <std::size_t N>
void carry(std::array<std::int64_t, N>& limbs) noexcept {
  for (std::size_t k = 0; k + 1 < N; ++k) {
    const std::int64_t c = limbs[k] >> 32;
    limbs[k] -= c * kLimbBase;
    limbs[k + 1] += c;
  }
}

}  // namespace

void ExactSum::add(double x) noexcept {
  if (!std::isfinite(x)) {
    if (std::isnan(x))
      ++nan_;
    else if (x > 0)
      ++pos_inf_;
    else
      ++neg_inf_;
    return;
  }
  if (x == 0) return;
  int e = 0;
  const double f = std::frexp(std::abs(x), &e);  // |x| = f 2^e, f in [0.5, 1)
  // |x| = m 2^(e - 53) with m an integer < 2^53 (also for subnormals: then e - 53 < -1074 and
  // m has at least that many trailing zero bits).
  auto m = static_cast<std::uint64_t>(std::ldexp(f, 53));
  int pos = e - 53 - kBit0Exponent;
  if (pos < 0) {
    m >>= -pos;
    pos = 0;
  }
  const unsigned __int128 v = static_cast<unsigned __int128>(m) << (pos % kLimbBits);
  const int limb = pos / kLimbBits;
  const std::int64_t sign = x < 0 ? -1 : 1;
  limbs_[limb] += sign * static_cast<std::int64_t>(v & kLimbMask);
  limbs_[limb + 1] += sign * static_cast<std::int64_t>((v >> 32) & kLimbMask);
  limbs_[limb + 2] += sign * static_cast<std::int64_t>(v >> 64);
  if (++pending_ >= kNormaliseEvery) normalise();
}

void ExactSum::normalise() noexcept {
  carry(limbs_);
  pending_ = 0;
}

void ExactSum::merge(const ExactSum& o) noexcept {
  for (int k = 0; k < kLimbs; ++k) limbs_[k] += o.limbs_[k];
  normalise();
  nan_ += o.nan_;
  pos_inf_ += o.pos_inf_;
  neg_inf_ += o.neg_inf_;
}

namespace {

/// The magnitude and sign of a carried accumulator: limbs in [0, 2^32).
template <std::size_t N>
bool to_magnitude(std::array<std::int64_t, N>& limbs) noexcept {
  carry(limbs);
  const bool negative = limbs[N - 1] < 0;
  if (negative) {
    for (auto& l : limbs) l = -l;
    carry(limbs);
  }
  return negative;
}

}  // namespace

double ExactSum::value() const noexcept {
  if (nan_ > 0 || (pos_inf_ > 0 && neg_inf_ > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (pos_inf_ > 0) return std::numeric_limits<double>::infinity();
  if (neg_inf_ > 0) return -std::numeric_limits<double>::infinity();
  std::array<std::int64_t, kLimbs> mag = limbs_;
  const bool negative = to_magnitude(mag);
  int top = kLimbs - 1;
  while (top >= 0 && mag[top] == 0) --top;
  if (top < 0) return 0.0;
  const auto limb = [&](int k) { return k < 0 ? std::uint64_t{0} : std::uint64_t(mag[k]); };
  const int width = std::bit_width(limb(top));
  const int bits = kLimbBits * top + width;  // bit length of the magnitude
  double result = 0;
  if (bits <= 53) {  // exact: an integer below 2^53 times 2^-1074
    const std::uint64_t u = limb(0) | (limb(1) << 32);
    result = std::ldexp(static_cast<double>(u), kBit0Exponent);
  } else {
    // The top 64 bits, and whether any bit below them is set (sticky).
    const unsigned __int128 window = (static_cast<unsigned __int128>(limb(top)) << 64) |
                                     (static_cast<unsigned __int128>(limb(top - 1)) << 32) |
                                     limb(top - 2);
    const auto head = static_cast<std::uint64_t>(window >> width);
    bool sticky = (window & ((static_cast<unsigned __int128>(1) << width) - 1)) != 0;
    for (int k = top - 3; k >= 0 && !sticky; --k) sticky = mag[k] != 0;
    std::uint64_t mantissa = head >> 11;  // 53 bits
    const std::uint64_t rest = head & 0x7ff, half = 0x400;
    int lsb = bits - 53;  // the bit position of the mantissa's last bit
    if (rest > half || (rest == half && (sticky || (mantissa & 1)))) {
      if (++mantissa == (std::uint64_t{1} << 53)) {
        mantissa >>= 1;
        ++lsb;
      }
    }
    result = std::ldexp(static_cast<double>(mantissa), lsb + kBit0Exponent);
  }
  return negative ? -result : result;
}

nlohmann::json ExactSum::state() const {
  std::array<std::int64_t, kLimbs> mag = limbs_;
  const bool negative = to_magnitude(mag);
  int lo = 0, hi = kLimbs - 1;
  while (lo <= hi && mag[lo] == 0) ++lo;
  while (hi >= lo && mag[hi] == 0) --hi;
  nlohmann::json limbs = nlohmann::json::array();
  for (int k = lo; k <= hi; ++k) limbs.push_back(mag[k]);
  return {{"negative", negative && !limbs.empty()},
          {"offset", limbs.empty() ? 0 : lo},
          {"limbs", limbs},
          {"nan", nan_},
          {"pos_inf", pos_inf_},
          {"neg_inf", neg_inf_}};
}

void ExactSum::load_state(const nlohmann::json& j) {
  const auto bad = [](const std::string& what) {
    return std::invalid_argument("exact sum state: " + what);
  };
  const auto& limbs = j.at("limbs");
  const auto offset = j.at("offset").get<std::int64_t>();
  if (!limbs.is_array() || offset < 0 ||
      offset + static_cast<std::int64_t>(limbs.size()) > kLimbs - 1) {
    throw bad("the limbs do not fit the accumulator (offset " + std::to_string(offset) + ", " +
              std::to_string(limbs.size()) + " limbs)");
  }
  std::array<std::int64_t, kLimbs> mag{};
  for (std::size_t k = 0; k < limbs.size(); ++k) {
    const auto l = limbs[k].get<std::int64_t>();
    if (l < 0 || l > kLimbMask) throw bad("limb " + std::to_string(k) + " is not 32 bits");
    mag[static_cast<std::size_t>(offset) + k] = l;
  }
  if (j.at("negative").get<bool>()) {
    for (auto& l : mag) l = -l;
  }
  limbs_ = mag;
  pending_ = 1;  // one addition's worth of unpropagated carries at most
  nan_ = j.at("nan").get<std::uint64_t>();
  pos_inf_ = j.at("pos_inf").get<std::uint64_t>();
  neg_inf_ = j.at("neg_inf").get<std::uint64_t>();
}

}  // namespace ppfxt::numeric
