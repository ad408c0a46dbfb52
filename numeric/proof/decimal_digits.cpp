#include "numeric/proof/decimal_digits.hpp"

#include <flint/fmpz.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <fmt/core.h>

namespace ppfxt::numeric {

namespace {

/// RAII fmpz.
struct Z {
  fmpz_t v;
  Z() { fmpz_init(v); }
  ~Z() { fmpz_clear(v); }
  Z(const Z&) = delete;
  Z& operator=(const Z&) = delete;
};

/// RAII arf.
struct F {
  arf_t v;
  F() { arf_init(v); }
  ~F() { arf_clear(v); }
  F(const F&) = delete;
  F& operator=(const F&) = delete;
};

enum class Rounding { nearest_even, up };

/// Bits above the ball's working precision with which its endpoints are taken (rounded
/// outward, so any count is correct; these keep the endpoints as tight as the ball).
constexpr long kEndpointGuardBits = 64;

/// log10(2), to estimate the decimal exponent from the bit length (the loop corrects it).
constexpr double kLog10Of2 = 0.30102999566398120;

/// Largest binary or decimal exponent rounded in exact integer arithmetic: beyond it 10^k or
/// 2^e would have millions of digits (a dK/dt of 10^-5000000000 near Ts), and the quotient is
/// taken in Arb instead.
constexpr long kExactExponentLimit = 1L << 16;

/// Extra bits of the Arb quotient |x| / 10^k over the digits asked (its rounding error, and the
/// log2 k roundings of the power, stay far below one unit of the last digit).
constexpr long kQuotientGuardBits = 128;

/// Precision of log10(2) times a huge binary exponent (the exponent has at most ~64 digits, so
/// 256 bits leave the product's error far below 1).
constexpr long kBoundPrecisionBits = 256;

/// q = round(|x| / 10^k) for the exact |x| = am 2^e2, in exact integers.
void exact_quotient(fmpz_t q, const fmpz_t am, long e2, long k, Rounding mode) {
  Z num, den, r, p;
  fmpz_set(num.v, am);
  fmpz_one(den.v);
  if (e2 >= 0) {
    fmpz_mul_2exp(num.v, num.v, static_cast<ulong>(e2));
  } else {
    fmpz_mul_2exp(den.v, den.v, static_cast<ulong>(-e2));
  }
  fmpz_set_ui(p.v, 10);
  fmpz_pow_ui(p.v, p.v, static_cast<ulong>(k >= 0 ? k : -k));
  if (k >= 0) {
    fmpz_mul(den.v, den.v, p.v);
  } else {
    fmpz_mul(num.v, num.v, p.v);
  }
  fmpz_fdiv_qr(q, r.v, num.v, den.v);
  if (mode == Rounding::up) {
    if (!fmpz_is_zero(r.v)) fmpz_add_ui(q, q, 1);
  } else {
    fmpz_mul_2exp(r.v, r.v, 1);
    const int c = fmpz_cmp(r.v, den.v);
    if (c > 0 || (c == 0 && fmpz_is_odd(q))) fmpz_add_ui(q, q, 1);
  }
}

/// The same through an Arb ball of |x| / 10^k: false when that ball straddles a rounding
/// boundary (nearest) and so decides nothing.
bool ball_quotient(fmpz_t q, const fmpz_t am, const fmpz_t e2, long k, long digits, Rounding mode) {
  const long prec = 4 * digits + kQuotientGuardBits;
  F a;
  arf_set_fmpz_2exp(a.v, am, e2);
  arb_t y, p;
  arb_init(y);
  arb_init(p);
  arb_set_arf(y, a.v);
  arb_ui_pow_ui(p, 10, static_cast<ulong>(k >= 0 ? k : -k), prec);
  if (k >= 0) {
    arb_div(y, y, p, prec);
  } else {
    arb_mul(y, y, p, prec);
  }
  F lo, hi;
  arb_get_lbound_arf(lo.v, y, prec);
  arb_get_ubound_arf(hi.v, y, prec);
  arb_clear(y);
  arb_clear(p);
  Z m, e, qhi;
  arf_get_fmpz_2exp(m.v, e.v, hi.v);
  exact_quotient(qhi.v, m.v, fmpz_get_si(e.v), 0, mode);
  if (mode == Rounding::up) {
    fmpz_set(q, qhi.v);
    return true;
  }
  arf_get_fmpz_2exp(m.v, e.v, lo.v);
  exact_quotient(q, m.v, fmpz_get_si(e.v), 0, mode);
  return fmpz_equal(q, qhi.v) != 0;
}

/// The d-digit decimal of the exact m 2^e (nearest, ties to even; or up in magnitude), or
/// nothing when the Arb quotient of a huge exponent does not decide it.
std::optional<Decimal> round_magnitude(const fmpz_t m, const fmpz_t e, long digits, Rounding mode) {
  if (digits < 1) throw std::invalid_argument("decimal: digits must be >= 1");
  if (fmpz_is_zero(m)) throw std::invalid_argument("decimal: m must be nonzero");
  Z am, q, lo10, hi10, bits;
  fmpz_abs(am.v, m);
  // 2^(bits - 1) <= |x| < 2^bits.
  fmpz_add_ui(bits.v, e, fmpz_bits(am.v));
  if (!fmpz_fits_si(bits.v) || !fmpz_fits_si(e)) return std::nullopt;
  const long e2 = fmpz_get_si(e);
  long E = static_cast<long>(std::floor(static_cast<double>(fmpz_get_si(bits.v) - 1) * kLog10Of2));
  fmpz_set_ui(q.v, 10);
  fmpz_pow_ui(hi10.v, q.v, static_cast<ulong>(digits));
  fmpz_pow_ui(lo10.v, q.v, static_cast<ulong>(digits - 1));
  for (;;) {
    const long k = E - digits + 1;  // |x| / 10^k has `digits` digits before the point
    const bool exact = std::labs(e2) <= kExactExponentLimit && std::labs(k) <= kExactExponentLimit;
    if (exact) {
      exact_quotient(q.v, am.v, e2, k, mode);
    } else if (!ball_quotient(q.v, am.v, e, k, digits, mode)) {
      return std::nullopt;
    }
    if (fmpz_cmp(q.v, hi10.v) >= 0) {
      ++E;
    } else if (fmpz_cmp(q.v, lo10.v) < 0) {
      --E;
    } else {
      break;
    }
  }
  Decimal out;
  out.negative = fmpz_sgn(m) < 0;
  char* s = fmpz_get_str(nullptr, 10, q.v);
  out.digits = s;
  flint_free(s);
  out.exponent10 = E;
  return out;
}

bool same(const Decimal& a, const Decimal& b) {
  return a.negative == b.negative && a.digits == b.digits && a.exponent10 == b.exponent10;
}

std::optional<Decimal> endpoint_decimal(const arf_t x, long digits, Rounding mode) {
  Z m, e;
  arf_get_fmpz_2exp(m.v, e.v, x);
  return round_magnitude(m.v, e.v, digits, mode);
}

}  // namespace

std::optional<Decimal> decided_decimal(const Ball& x, long digits) {
  if (digits < 1) throw std::invalid_argument("decimal: digits must be >= 1");
  if (!x.is_finite()) throw std::invalid_argument("decimal: the ball is not finite");
  if (arb_is_zero(x.get())) return Decimal{false, "0", 0};
  if (x.contains_zero()) return std::nullopt;
  const long prec = ball_precision() + kEndpointGuardBits;
  F lo, hi;
  arb_get_lbound_arf(lo.v, x.get(), prec);
  arb_get_ubound_arf(hi.v, x.get(), prec);
  const auto a = endpoint_decimal(lo.v, digits, Rounding::nearest_even);
  const auto b = endpoint_decimal(hi.v, digits, Rounding::nearest_even);
  if (!a || !b || !same(*a, *b)) return std::nullopt;
  return a;
}

std::string decimal_text(const Decimal& d) {
  if (d.digits == "0") return "0";
  const long P = static_cast<long>(d.digits.size());
  const long X = d.exponent10;
  std::string text = d.negative ? "-" : "";
  std::string mantissa;
  std::string exponent;
  if (X < P && X >= -4) {
    if (X >= 0) {
      mantissa = d.digits.substr(0, static_cast<std::size_t>(X + 1)) + "." +
                 d.digits.substr(static_cast<std::size_t>(X + 1));
    } else {
      mantissa = "0." + std::string(static_cast<std::size_t>(-X - 1), '0') + d.digits;
    }
  } else {
    mantissa = d.digits.substr(0, 1) + "." + d.digits.substr(1);
    exponent = fmt::format("e{}{:02d}", X < 0 ? '-' : '+', X < 0 ? -X : X);
  }
  // %g without '#': trailing zeros of the fraction, then a bare point, are dropped.
  while (mantissa.back() == '0') mantissa.pop_back();
  if (mantissa.back() == '.') mantissa.pop_back();
  return text + mantissa + exponent;
}

std::string magnitude_bound_text(const Ball& x) {
  if (!x.is_finite()) throw std::invalid_argument("decimal: the ball is not finite");
  F u;
  arb_get_abs_ubound_arf(u.v, x.get(), ball_precision() + kEndpointGuardBits);
  if (arf_is_zero(u.v)) return "0";
  constexpr long kBoundDigits = 2;  // a bound is read for its order of magnitude
  if (const auto d = endpoint_decimal(u.v, kBoundDigits, Rounding::up)) return decimal_text(*d);
  // A binary exponent beyond a long (|x| near 10^-10^18): the bound 10^N, N >= log10(2) bits.
  Z bits, n;
  fmpz_set(bits.v, ARF_EXPREF(u.v));  // |x| < 2^bits
  arb_t b, ten;
  arb_init(b);
  arb_init(ten);
  arb_const_log2(b, kBoundPrecisionBits);
  arb_const_log10(ten, kBoundPrecisionBits);
  arb_div(b, b, ten, kBoundPrecisionBits);  // log10(2) = ln 2 / ln 10
  arb_mul_fmpz(b, b, bits.v, kBoundPrecisionBits);
  F up;
  arb_get_ubound_arf(up.v, b, kBoundPrecisionBits);
  arf_get_fmpz(n.v, up.v, ARF_RND_CEIL);
  arb_clear(b);
  arb_clear(ten);
  char* text = fmpz_get_str(nullptr, 10, n.v);
  std::string out = std::string("1e") + (fmpz_sgn(n.v) < 0 ? "" : "+") + text;
  flint_free(text);
  return out;
}

}  // namespace ppfxt::numeric
