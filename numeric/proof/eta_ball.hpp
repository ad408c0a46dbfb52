// The printed values of `ppfxt eta`: z1 of (29)/(30)/ppc, eta1 = dz1/de1 and eta2 = dz1/dt of
// (31), the funnel K_l, K_u of (21)-(28) and dK_l/dt, dK_u/dt at one (t, e1), each as the
// correctly rounded decimal of its exact value, with only digits that are right.
//
// Method: the lemmas/ templates (lemmas/performance_function.hpp, lemmas/barrier_function.hpp)
// evaluated on forward-mode dual Arb balls (numeric/proof/dual_ball.hpp; the derivative in t
// gives dK/dt and eta2, the one in e1 gives eta1) from the exact inputs: a rational enters as
// the ball of the exact fraction at the working precision, an irrational form (sqrt(K), pi, e
// times a rational) as its 50-digit value widened by kIrrationalInputRadius. The precision
// starts at kEtaStartPrecisionBits and doubles until every value is decided to `digits`
// significant digits (numeric/proof/decimal_digits.hpp: the whole ball rounds to one decimal),
// up to kEtaMaxPrecisionBits; a value still undecided there keeps the most digits its ball
// decides (fewer than asked), or none (its ball contains 0: a bound on |x| is given instead).
// The branch t < Ts and the funnel membership K_l < e1 < K_u are decided on the exact rationals
// where K is known exactly (t = 0: e0 - Delta, e0 + Delta_bar, not for the printed (28)'s K_u;
// t >= Ts: -e_inf, ebar_inf), else on the balls. z1 = 0 is decided exactly where s_l and s_u
// are rationals (there, and for the exact zeros dK/dt = eta2 = 0 at t >= Ts, "0" is printed).
// This is the reader's evaluation; the generated double kernels (eta_kernels.hpp) keep their
// own contract (error relative to the terms that cancel) and are not used here.
//
// Preconditions: the parameters the variant reads satisfy lemmas/parameter_list.hpp's rules
// (the CLI checks them, with the crossing funnel, before calling); 1 <= digits <=
// kEtaMaxDigits. Throws std::invalid_argument otherwise.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <boost/multiprecision/cpp_int.hpp>

#include "lemmas/barrier_function.hpp"
#include "lemmas/parameter_list.hpp"
#include "lemmas/performance_function.hpp"
#include "lemmas/scalar.hpp"

namespace ppfxt::numeric {

/// First working precision: 17 digits need 57 bits, and the rest is room for the cancellation
/// of the two barrier terms of z1 (and of K near Ts) at typical inputs.
inline constexpr long kEtaStartPrecisionBits = 128;
/// Last working precision (about 9860 decimal digits): beyond it the evaluation of the
/// transcendental functions takes seconds, and a value still undecided is either a true zero
/// that the balls cannot prove (printed as a bound) or lies closer to a rounding boundary
/// than 10^-9800 of itself (printed with fewer digits, said so).
inline constexpr long kEtaMaxPrecisionBits = 32768;
/// Most significant digits a caller may ask for: far inside the precision cap, so that the
/// cancellation of z1 still has thousands of digits of room.
inline constexpr long kEtaMaxDigits = 1000;
/// Relative radius around an irrational input's 50-digit value (app/cli.hpp: Number::value50,
/// a cpp_bin_float_50 of 168 bits from at most three correctly rounded operations, so within
/// 2^-165 of the exact value; the 60-digit decimal of it that enters Arb adds 1e-60).
inline constexpr double kIrrationalInputRadius = 0x1p-150;

/// One input as the user wrote it: the exact rational, or the 50-digit value of an irrational
/// form (then `rational` is empty).
struct ExactInput {
  std::optional<boost::multiprecision::cpp_rational> rational;
  mp50 approx = 0;
};

struct EtaInputs {
  lemmas::UbfVariant ubf = lemmas::UbfVariant::ubf29;
  lemmas::PfVariant pf = lemmas::PfVariant::exp;
  bool as_printed = false;  ///< coth: the printed (28)
  lemmas::PfParams<ExactInput> pf_params;
  lemmas::UbfParams<ExactInput> ubf_params;
  ExactInput t, e1;
};

/// The names of the printed values, in the order of EtaBallResult::values.
inline constexpr std::array<const char*, 7> kEtaValueNames{"z1", "eta1", "eta2", "Kl",
                                                           "Ku", "dKl",  "dKu"};

struct PrintedValue {
  std::string text;   ///< the correctly rounded decimal (decimal_text); empty when digits == 0
  long digits = 0;    ///< its significant digits, all right (0: none decided)
  std::string bound;  ///< digits == 0: an upper bound of |x| (the ball contains 0)
  bool exact_zero = false;  ///< the value is 0 exactly (text "0")
  /// |x| is certainly above the largest double (the CLI refuses: its JSON numbers are doubles).
  bool beyond_double = false;
};

enum class EtaBallStatus {
  ok,
  outside_funnel,   ///< e1 <= K_l(t) or e1 >= K_u(t), certainly
  funnel_crossed,   ///< K_l(t) >= K_u(t), certainly
  edge_undecided,   ///< e1 or K_u - K_l within the balls' width of 0 at kEtaMaxPrecisionBits
  branch_undecided  ///< t against Ts not decided at kEtaMaxPrecisionBits (irrational t or Ts)
};

struct EtaBallResult {
  EtaBallStatus status = EtaBallStatus::ok;
  std::array<PrintedValue, kEtaValueNames.size()> values;  ///< written with ok only
  long precision_bits = 0;  ///< the working precision of the last evaluation
};

/// The values at (t, e1), each correctly rounded to `digits` significant digits where the
/// balls decide it (see the file comment).
EtaBallResult eta_ball(const EtaInputs& in, long digits);

}  // namespace ppfxt::numeric
