#include "symbolic/radicals.hpp"

#include <string>
#include <utility>
#include <vector>

namespace ppfxt::symbolic {

using GiNaC::ex;

// (x y)^r = x^r y^r for x, y > 0: GiNaC keeps powers of products with a non-integer exponent
// together; normalise each base first so its positive factors are visible, then split.
namespace {
struct SplitPositivePowers : GiNaC::map_function {
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const ex base = GiNaC::normal(e.op(0).map(*this));
      const ex expo = e.op(1).map(*this);
      const ex nd = base.numer_denom();
      auto split = [&](const ex& b) -> ex {
        const ex f = GiNaC::factor(b);
        if (GiNaC::is_a<GiNaC::mul>(f)) {
          bool all_pos = true;
          for (std::size_t i = 0; i < f.nops(); ++i)
            all_pos = all_pos && f.op(i).info(GiNaC::info_flags::positive);
          if (all_pos) {
            ex r = 1;
            for (std::size_t i = 0; i < f.nops(); ++i) r *= GiNaC::pow(f.op(i), expo);
            return r;
          }
        }
        return GiNaC::pow(f, expo);
      };
      if (nd.op(0).info(GiNaC::info_flags::positive) ||
          GiNaC::is_a<GiNaC::mul>(GiNaC::factor(nd.op(0)))) {
        return split(nd.op(0)) / split(nd.op(1));
      }
      return GiNaC::pow(base, expo);
    }
    return e.map(*this);
  }
};
}  // namespace

ex split_positive_powers(const ex& e) {
  SplitPositivePowers f;
  return f(e);
}

namespace {

/// Replaces every P^(k/2), k odd, by R_P^k, one symbol per distinct P.
struct RadicalsToSymbols : GiNaC::map_function {
  std::vector<std::pair<ex, GiNaC::possymbol>> radicals;
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
      const GiNaC::numeric k = GiNaC::ex_to<GiNaC::numeric>(e.op(1)) * 2;
      if (k.is_odd()) {
        const ex base = e.op(0).map(*this);
        for (const auto& [p, r] : radicals) {
          if (p.is_equal(base)) return GiNaC::pow(r, k);
        }
        std::string name = "R";
        name += std::to_string(radicals.size());
        radicals.emplace_back(base, GiNaC::possymbol(name));
        return GiNaC::pow(radicals.back().second, k);
      }
    }
    return e.map(*this);
  }
};

/// x^a x^b = x^(a+b) in every product, with the exponent sum normalised (GiNaC combines powers
/// of one base only for numeric exponents).
struct CombinePowers : GiNaC::map_function {
  ex operator()(const ex& e) override {
    const ex m = e.map(*this);
    if (!GiNaC::is_a<GiNaC::mul>(m)) return m;
    std::vector<std::pair<ex, ex>> factors;  // base, summed exponent
    for (std::size_t i = 0; i < m.nops(); ++i) {
      const ex f = m.op(i);
      const bool is_pow = GiNaC::is_a<GiNaC::power>(f);
      const ex base = is_pow ? f.op(0) : f, expo = is_pow ? f.op(1) : ex(1);
      bool merged = false;
      for (auto& [b, x] : factors) {
        if (b.is_equal(base)) {
          x += expo;
          merged = true;
          break;
        }
      }
      if (!merged) factors.emplace_back(base, expo);
    }
    ex out = 1;
    for (const auto& [b, x] : factors) out *= GiNaC::pow(b, GiNaC::normal(x));
    return out;
  }
};

}  // namespace

ex radical_residual(const ex& e) {
  RadicalsToSymbols to_symbols;
  CombinePowers combine;
  const ex mapped = to_symbols(combine(split_positive_powers(e)));
  ex num = GiNaC::normal(mapped).numer().expand();
  for (const auto& [p, r] : to_symbols.radicals) {
    if (num.has(r)) num = GiNaC::rem(num, GiNaC::pow(r, 2) - p, r).expand();
  }
  return GiNaC::normal(num);
}

}  // namespace ppfxt::symbolic
