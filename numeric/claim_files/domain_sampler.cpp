#include "numeric/claim_files/domain_sampler.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "symbolic/derivation.hpp"

namespace ppfxt::claim_files {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Integers up to 2^53 are exact doubles.
constexpr double kMaxExactInteger = 9007199254740992.0;

/// The smallest double >= v (closed) or > v (open) when `up`, else the largest <= or <.
double inward(const GiNaC::numeric& v, bool open, bool up) {
  double d = v.to_double();
  if (!std::isfinite(d) || std::fabs(d) > 1e300) {
    throw std::invalid_argument("an end beyond the double range");
  }
  auto ok = [&](double x) {
    const GiNaC::numeric e = symbolic::exact(x);
    if (up) return open ? e > v : e >= v;
    return open ? e < v : e <= v;
  };
  while (!ok(d)) d = std::nextafter(d, up ? kInf : -kInf);
  // The nearest such double: step back while the previous one is still inside.
  for (double p = std::nextafter(d, up ? -kInf : kInf); ok(p);
       p = std::nextafter(d, up ? -kInf : kInf)) {
    d = p;
  }
  return d;
}

}  // namespace

DomainSampler::DomainSampler(const std::vector<Variable>& vars) {
  for (const Variable& v : vars) {
    Coordinate c;
    c.lo = v.lo.infinite ? -kInf : inward(v.lo.value, v.lo.open, true);
    c.hi = v.hi.infinite ? kInf : inward(v.hi.value, v.hi.open, false);
    c.integer = v.kind == VarKind::integer;
    if (c.integer) {
      c.lo = std::isfinite(c.lo) ? std::ceil(c.lo) : c.lo;
      c.hi = std::isfinite(c.hi) ? std::floor(c.hi) : c.hi;
      if (std::fabs(c.lo) > kMaxExactInteger || std::fabs(c.hi) > kMaxExactInteger) {
        if (std::isfinite(c.lo) || std::isfinite(c.hi)) {
          throw std::invalid_argument("an integer domain past 2^53");
        }
      }
    }
    c_.push_back(c);
  }
}

double DomainSampler::draw_one(const Coordinate& c, numeric::SampleStream& s) const {
  const double lo = c.lo, hi = c.hi;
  double x;
  if (std::isfinite(lo) && s.chance(kEdgeProbability)) {
    x = lo;
  } else if (std::isfinite(hi) && s.chance(kEdgeProbability)) {
    x = hi;
  } else if (std::isfinite(lo) && std::isfinite(hi)) {
    if (lo == hi) {
      x = lo;
    } else if (lo > 0 && hi / lo > kLogSpanRatio && s.chance(0.5)) {
      x = s.log_uniform(lo, hi);
    } else if (hi < 0 && lo / hi > kLogSpanRatio && s.chance(0.5)) {
      x = -s.log_uniform(-hi, -lo);
    } else {
      x = s.uniform(lo, hi);
    }
  } else {
    const double step = s.log_uniform(std::pow(10.0, -kDecades), std::pow(10.0, kDecades));
    if (std::isfinite(lo)) {
      x = lo + step;
    } else if (std::isfinite(hi)) {
      x = hi - step;
    } else {
      x = s.chance(kEdgeProbability) ? 0.0 : (s.chance(0.5) ? step : -step);
    }
  }
  if (c.integer) x = std::round(x);
  if (x < lo) x = lo;
  if (x > hi) x = hi;
  return x;
}

std::vector<double> DomainSampler::draw(std::uint64_t seed, std::string_view id,
                                        std::uint64_t index) const {
  numeric::SampleStream s(seed, id, index);
  std::vector<double> x;
  x.reserve(c_.size());
  for (const Coordinate& c : c_) x.push_back(draw_one(c, s));
  return x;
}

bool DomainSampler::contains(const std::vector<double>& x) const {
  if (x.size() != c_.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= c_[i].lo && x[i] <= c_[i].hi)) return false;
    if (c_[i].integer && std::round(x[i]) != x[i]) return false;
  }
  return true;
}

}  // namespace ppfxt::claim_files
