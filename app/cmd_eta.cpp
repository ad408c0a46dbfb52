// ppfxt eta (docs/design.md section 8): z1, eta1 = dz1/de1, eta2 = dz1/dt (31) of one UBF x PF pair
// at (t, e1), with the funnel K_l, K_u and dK/dt, each printed as the correctly rounded decimal
// of its exact value with only digits that are right: numeric/proof/eta_ball.hpp evaluates the
// lemmas/ templates in Arb balls from the exact inputs at a precision raised until 17 (--digits)
// significant digits are decided. A value decided to fewer digits at the precision cap prints
// those digits and says so; one whose ball still contains 0 (a zero the balls cannot prove)
// prints a bound on its magnitude instead. The table prints "name value"; --json prints one
// object with each value as a JSON number written with exactly its decided digits (null when
// none is decided), and "digits" giving the count of right significant digits of each (0: none;
// then "bound" gives an upper bound of its magnitude). Bad input, e1 outside the funnel, or a
// result beyond the range of double: exit 2, a message naming the parameter, no numbers. --ubf
// takes 29, 30, ppc (and the scenario files' spelling ubf29, ubf30); a_l, b_l, a_u, b_u are
// read only by the PFs that use them (exp ignores them; the printed (28) ignores a_u). Where
// the funnel's edges are known exactly (t = 0: e0 - Delta, e0 + Delta_bar; t >= Ts: -e_inf,
// ebar_inf) and the inputs are exact rationals, e1 on or beyond an edge is refused on the exact
// values. The PF and UBF flags, their help and their constraints are the lists of
// lemmas/parameter_list.hpp.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include <fmt/core.h>
#include <boost/multiprecision/cpp_int.hpp>

#include "app/cli.hpp"
#include "lemmas/barrier_function.hpp"
#include "lemmas/funnel_order.hpp"
#include "lemmas/parameter_list.hpp"
#include "lemmas/performance_function.hpp"
#include "numeric/proof/eta_ball.hpp"
#include "ppfxt/generated/eta_kernels.hpp"

namespace ppfxt::app {

namespace {

using lemmas::kPfParameters;
using lemmas::kUbfParameters;
using lemmas::Parameter;
using lemmas::Rule;

// The generated C structs carry the fields of the lists, in list order.
static_assert(lemmas::pf_layout_matches<ppfxt_pf_params>());
static_assert(lemmas::ubf_layout_matches<ppfxt_ubf_params>());

/// The value of a PF parameter that some PF ignores (a_l, b_l, a_u, b_u) when its flag is not
/// given: valid for every PF that reads it, so that exp needs none of these flags.
constexpr const char* kIgnorableDefault = "1";

struct EtaOptions {
  std::string ubf, pf;
  std::string t, e1;
  std::array<std::string, kPfParameters.size()> pf_text;    ///< in list order
  std::array<std::string, kUbfParameters.size()> ubf_text;  ///< in list order
  std::string digits = "17";
  bool as_printed = false;
  bool json = false;
  bool kernel = false;
};

/// The flag without its dashes ("delta-l"), the name parse_number and the messages use.
std::string flag_name(const Parameter& q) { return std::string(q.flag.substr(2)); }

/// The value of one parameter, parsed from `x`; checked against the list's constraint when the
/// variant reads it. A number written for a variant that ignores it is parsed (a typo is still
/// bad input), its value not checked.
double checked(const Parameter& q, const Number& x, bool read) {
  if (!read || q.rule == Rule::finite) return x.value;
  if (q.rule == Rule::positive && (!(x.value > 0) || x.negative)) {
    throw UsageError(
        fmt::format("--{}: must be > 0 per {}; got '{}'", flag_name(q), q.equation, x.text));
  }
  if (q.rule == Rule::odd_ratio && (x.negative || !x.exact || !x.exact->is_odd_ratio())) {
    const std::string n = flag_name(q);
    throw UsageError(fmt::format(
        "--{}: must be a positive ratio of odd integers ({}2/{}1, both odd) per {}; got '{}'", n, n,
        n, q.equation, x.text));
  }
  return x.value;
}

using Rational = boost::multiprecision::cpp_rational;

/// The exact rational the text names, whatever its size (1e-400 is 10^-400, not its double 0),
/// or nothing when it is irrational.
std::optional<Rational> exact_value(const Number& x) {
  if (x.irrational) return std::nullopt;
  return x.rational;
}

/// The row of a PF or UBF parameter, or nullptr ("t", "e1").
const Parameter* row_of(const std::string& field) {
  for (const Parameter& q : kPfParameters)
    if (q.name == field) return &q;
  for (const Parameter& q : kUbfParameters)
    if (q.name == field) return &q;
  return nullptr;
}

/// The command-line flag of a kernel input ("delta_l" -> "--delta-l", "t" -> "--t").
std::string flag_of(const std::string& field) {
  const Parameter* q = row_of(field);
  return q ? std::string(q->flag) : "--" + field;
}

/// The constraint of the generated kernels' domain on one input, with the paper's equation.
std::string constraint_of(const std::string& field) {
  if (field == "t") return "must be finite and >= 0 (the PFs (21)-(28) are defined for t >= 0)";
  const Parameter* q = row_of(field);
  if (!q || q->rule == Rule::finite) return "must be a finite number";
  return "must be finite and > 0 per " + std::string(q->equation);
}

/// The --help text of a PF or UBF flag: "Delta > 0, lower initial margin [rad] (21)".
std::string help_of(const Parameter& q, bool pf) {
  std::string h = q.rule == Rule::finite ? std::string(q.symbol) : lemmas::rule_text(q);
  h += ", " + std::string(q.meaning) + " [" + std::string(q.unit) + "] " + std::string(q.equation);
  // The barrier flags are checked for ppc too, which ignores their values.
  const std::string_view ignored = pf ? lemmas::ignored_by(q) : std::string_view();
  if (!ignored.empty()) h += ", ignored by " + std::string(ignored);
  return h;
}

/// e1 strictly inside (lo, hi), decided on the exact rationals; a missing one decides nothing.
/// Returns whether the exact values decided that e1 is inside (all three known).
bool require_inside(const std::optional<Rational>& e1, const std::optional<Rational>& lo,
                    const std::optional<Rational>& hi, const char* where) {
  if (!e1) return false;
  if ((lo && *e1 <= *lo) || (hi && *e1 >= *hi)) {
    throw UsageError(fmt::format(
        "--e1: outside the funnel K_l(t) < e1 < K_u(t) of (21)-(28) at {} (on the exact values; "
        "z1 is undefined there)",
        where));
  }
  return lo && hi;
}

/// At t = 0 and t >= Ts the funnel's edges are exact rationals: e1 is decided against them on
/// the exact values (throws UsageError when outside). Returns whether e1 was found inside.
bool check_exact_edges(const EtaOptions& o, const lemmas::PfParams<Number>& p, const Number& t,
                       const Number& e1) {
  const auto x = exact_value(e1), t_exact = exact_value(t);
  const auto ts = exact_value(p.Ts);
  if (!t_exact) return false;
  if (*t_exact == 0) {
    const auto e0x = exact_value(p.e0);
    const auto dl = exact_value(p.delta_l);
    const auto du = exact_value(p.delta_u);
    std::optional<Rational> lo, hi;
    if (e0x && dl) lo = *e0x - *dl;
    // The printed (28) does not pass through e0 + Delta_bar at t = 0.
    const bool printed = o.as_printed && o.pf == "coth";
    if (e0x && du && !printed) hi = *e0x + *du;
    return require_inside(x, lo, hi, "t = 0, K_l(0) = e0 - Delta, K_u(0) = e0 + Delta_bar");
  } else if (ts && *t_exact >= *ts) {
    const auto el = exact_value(p.einf_l);
    const auto eu = exact_value(p.einf_u);
    std::optional<Rational> lo, hi;
    if (el) lo = -*el;
    if (eu) hi = *eu;
    return require_inside(x, lo, hi, "t >= Ts, K_l = -e_inf, K_u = ebar_inf");
  }
  return false;
}

/// The exact value of a parsed number for the ball evaluation.
numeric::ExactInput exact_input(const Number& x) {
  numeric::ExactInput e;
  e.rational = x.rational;
  e.approx = x.value50;
  return e;
}

/// One value for a person: its decided digits, with a note when fewer than asked.
std::string table_cell(const numeric::PrintedValue& x, long asked, long bits, const char* name) {
  if (x.digits == 0) {
    return fmt::format("|{}| < {}  (no digit decided at {} bits)", name, x.bound, bits);
  }
  if (x.digits < asked) {
    return fmt::format("{}  ({} significant digits; more are not decided at {} bits)", x.text,
                       x.digits, bits);
  }
  return x.text;
}

void print_eta_table(const numeric::EtaBallResult& r, long asked) {
  for (std::size_t i = 0; i < r.values.size(); ++i) {
    const char* k = numeric::kEtaValueNames[i];
    fmt::print("{:<5} {}\n", k, table_cell(r.values[i], asked, r.precision_bits, k));
  }
}

/// The JSON object, written by hand: each value is a JSON number with exactly its decided
/// digits (a double would print 17 digits whatever was decided), null when none is.
void print_eta_json(const numeric::EtaBallResult& r) {
  std::string values, digits, bounds;
  for (std::size_t i = 0; i < r.values.size(); ++i) {
    const numeric::PrintedValue& x = r.values[i];
    const char* k = numeric::kEtaValueNames[i];
    values += fmt::format("  \"{}\": {},\n", k, x.digits == 0 ? "null" : x.text);
    digits += fmt::format("{}\"{}\": {}", digits.empty() ? "" : ", ", k, x.digits);
    if (x.digits == 0)
      bounds += fmt::format("{}\"{}\": {}", bounds.empty() ? "" : ", ", k, x.bound);
  }
  std::string out = "{\n" + values + "  \"digits\": {" + digits + "}";
  if (!bounds.empty()) out += ",\n  \"bound\": {" + bounds + "}";
  fmt::print("{}\n}}\n", out);
}

/// --kernel: the generated double kernel's own output (eta_kernels.hpp), each double printed
/// with 17 significant digits (the digits that identify it): what a program calling the kernel
/// gets, accurate only as its contract says (relative 1e-12, or 256 eps of the terms that
/// cancel), not the exact values.
int run_kernel(const EtaOptions& o, lemmas::UbfVariant u, lemmas::PfVariant v,
               const lemmas::PfParams<double>& funnel, const lemmas::UbfParams<double>& barrier,
               const Number& t, const Number& e1, bool inside_exactly) {
  ppfxt_pf_params pf{};
  constexpr auto pf_fields = lemmas::pf_members<ppfxt_pf_params>();
  constexpr auto funnel_fields = lemmas::pf_members<lemmas::PfParams<double>>();
  for (std::size_t i = 0; i < kPfParameters.size(); ++i)
    pf.*pf_fields[i] = funnel.*funnel_fields[i];
  ppfxt_ubf_params ubf{};
  constexpr auto ubf_fields = lemmas::ubf_members<ppfxt_ubf_params>();
  constexpr auto barrier_fields = lemmas::ubf_members<lemmas::UbfParams<double>>();
  for (std::size_t i = 0; i < kUbfParameters.size(); ++i)
    ubf.*ubf_fields[i] = barrier.*barrier_fields[i];
  generated::EtaOut out{};
  const int rc = generated::eta(u, v, pf, ubf, t.value, e1.value, out, o.as_printed);
  if (rc == generated::kOutsideFunnel && inside_exactly) {
    throw UsageError(fmt::format(
        "--e1: '{}' is inside the funnel on the exact values, but its nearest double {} lies on "
        "or beyond the funnel's edge, where the generated kernels (double) cannot evaluate z1",
        o.e1, e1.value));
  }
  if (rc == generated::kOutsideFunnel) {
    throw UsageError(
        "--e1: outside the funnel K_l(t) < e1 < K_u(t) of (21)-(28) at this --t (z1 is "
        "undefined there)");
  }
  if (rc == generated::kInvalidParameter) {
    const char* field =
        generated::eta_invalid_parameter(u, v, pf, ubf, t.value, e1.value, o.as_printed);
    const std::string f = field ? field : "ubf";
    throw UsageError(
        fmt::format("{}: {} (the domain of the generated kernels)", flag_of(f), constraint_of(f)));
  }
  if (rc == generated::kNotRepresentable) {
    throw UsageError(
        "--e1: z1, eta1 or eta2 does not fit a double (magnitude above 1.8e308) at these "
        "inputs: e1 is too close to the funnel's edge for these c1, c2, m, n");
  }
  if (rc == generated::kFunnelCrossed) {
    throw UsageError(fmt::format(
        "--t: K_l(t) >= K_u(t) as computed in double at t = {}: the funnel of these parameters is "
        "ordered on the exact values only by less than the rounding of K, and no e1 is inside "
        "it in double",
        o.t));
  }
  if (rc != generated::kOk) throw std::logic_error("eta: unknown kernel return code");
  const nlohmann::json j{{"z1", out.z1}, {"eta1", out.eta1}, {"eta2", out.eta2}, {"Kl", out.Kl},
                         {"Ku", out.Ku}, {"dKl", out.dKl},   {"dKu", out.dKu}};
  if (o.json) {
    print_json(j);
  } else {
    for (const char* k : {"z1", "eta1", "eta2", "Kl", "Ku", "dKl", "dKu"}) {
      fmt::print("{:<5} {:.17g}\n", k, j[k].get<double>());
    }
  }
  return kDone;
}

int run_eta(const EtaOptions& o) {
  lemmas::UbfVariant u;
  if (o.ubf == "29" || o.ubf == "ubf29") {
    u = lemmas::UbfVariant::ubf29;
  } else if (o.ubf == "30" || o.ubf == "ubf30") {
    u = lemmas::UbfVariant::ubf30;
  } else if (o.ubf == "ppc") {
    u = lemmas::UbfVariant::ppc;
  } else {
    throw UsageError("--ubf: must be one of 29, 30, ppc (or ubf29, ubf30); got '" + o.ubf + "'");
  }
  lemmas::PfVariant v;
  if (o.pf == "exp") {
    v = lemmas::PfVariant::exp;
  } else if (o.pf == "sech") {
    v = lemmas::PfVariant::sech;
  } else if (o.pf == "csch") {
    v = lemmas::PfVariant::csch;
  } else if (o.pf == "coth") {
    v = lemmas::PfVariant::coth;
  } else {
    throw UsageError("--pf: must be one of exp, sech, csch, coth; got '" + o.pf + "'");
  }
  const std::uint64_t digits =
      parse_count("digits", o.digits, 1, static_cast<std::uint64_t>(numeric::kEtaMaxDigits),
                  "significant digits of each printed value");
  // Each flag parsed and checked in list order: the first bad one is named.
  numeric::EtaInputs in;
  in.ubf = u;
  in.pf = v;
  in.as_printed = o.as_printed;
  lemmas::PfParams<Number> pf_num;
  lemmas::PfParams<double> funnel;  // the flags' funnel: refused if K_l < K_u fails on [0, Ts)
  constexpr auto pf_numbers = lemmas::pf_members<lemmas::PfParams<Number>>();
  constexpr auto pf_exact = lemmas::pf_members<lemmas::PfParams<numeric::ExactInput>>();
  constexpr auto funnel_fields = lemmas::pf_members<lemmas::PfParams<double>>();
  for (std::size_t i = 0; i < kPfParameters.size(); ++i) {
    const Parameter& q = kPfParameters[i];
    Number& x = pf_num.*pf_numbers[i];
    x = parse_number(flag_name(q), o.pf_text[i]);
    funnel.*funnel_fields[i] = checked(q, x, lemmas::pf_reads(q, v, o.as_printed));
    in.pf_params.*pf_exact[i] = exact_input(x);
  }
  // The barrier flags are checked for every UBF (ppc ignores their values).
  lemmas::UbfParams<double> barrier;
  constexpr auto barrier_fields = lemmas::ubf_members<lemmas::UbfParams<double>>();
  constexpr auto ubf_exact = lemmas::ubf_members<lemmas::UbfParams<numeric::ExactInput>>();
  for (std::size_t i = 0; i < kUbfParameters.size(); ++i) {
    const Parameter& q = kUbfParameters[i];
    const Number x = parse_number(flag_name(q), o.ubf_text[i]);
    barrier.*barrier_fields[i] = checked(q, x, true);
    in.ubf_params.*ubf_exact[i] = exact_input(x);
  }
  if (const auto fo = lemmas::funnel_order(v, funnel, o.as_printed);
      fo.outcome != lemmas::FunnelOrder::Outcome::ordered) {
    throw UsageError("--a-l, --b-l, --a-u, --b-u: " +
                     lemmas::funnel_crossing_message(v, funnel, fo, o.as_printed));
  }
  const Number t = parse_number("t", o.t);
  // Any t below 0 is refused, also one that rounds to -0.0 (-1e-400): the sign is exact.
  if (t.negative) {
    throw UsageError(
        fmt::format("--t: must be >= 0 (the PFs (21)-(28) are defined for t >= 0); got '{}'", o.t));
  }
  const Number e1 = parse_number("e1", o.e1);
  const bool inside_exactly = check_exact_edges(o, pf_num, t, e1);
  if (o.kernel) return run_kernel(o, u, v, funnel, barrier, t, e1, inside_exactly);
  in.t = exact_input(t);
  in.e1 = exact_input(e1);
  const numeric::EtaBallResult r = numeric::eta_ball(in, static_cast<long>(digits));
  switch (r.status) {
    case numeric::EtaBallStatus::ok:
      break;
    case numeric::EtaBallStatus::outside_funnel:
      throw UsageError(
          "--e1: outside the funnel K_l(t) < e1 < K_u(t) of (21)-(28) at this --t (z1 is "
          "undefined there)");
    case numeric::EtaBallStatus::funnel_crossed:
      throw UsageError(fmt::format(
          "--t: K_l(t) >= K_u(t) at t = {}: these parameters give no funnel there", o.t));
    case numeric::EtaBallStatus::edge_undecided:
      throw UsageError(fmt::format(
          "--e1: '{}' is within 2^-{} of the funnel's edge K_l(t) or K_u(t) (or the funnel's "
          "width is): whether it is inside is not decided at that precision",
          o.e1, r.precision_bits));
    case numeric::EtaBallStatus::branch_undecided:
      throw UsageError(fmt::format(
          "--t: t = '{}' and Ts = '{}' are not told apart at {} bits (t < Ts or t >= Ts)", o.t,
          pf_num.Ts.text, r.precision_bits));
  }
  for (std::size_t i = 0; i < r.values.size(); ++i) {
    const numeric::PrintedValue& x = r.values[i];
    if (x.beyond_double ||
        (!x.text.empty() && !std::isfinite(std::strtod(x.text.c_str(), nullptr)))) {
      throw UsageError(fmt::format(
          "--e1: {} does not fit a double (magnitude above 1.8e308) at these inputs: e1 is too "
          "close to the funnel's edge for these c1, c2, m, n",
          numeric::kEtaValueNames[i]));
    }
  }
  if (o.json) {
    print_eta_json(r);
  } else {
    print_eta_table(r, static_cast<long>(digits));
  }
  return kDone;
}
}  // namespace

Command add_eta_command(CLI::App& root) {
  auto o = std::make_shared<EtaOptions>();
  CLI::App* c = root.add_subcommand(
      "eta",
      "z1, eta1 = dz1/de1, eta2 = dz1/dt (31) of one UBF x PF pair (Arb balls, right digits)");
  c->add_option("--ubf", o->ubf,
                "barrier: 29, 30 (also spelled ubf29, ubf30) or ppc (classical ln(s_l/s_u))")
      ->required();
  c->add_option("--pf", o->pf, "performance function: exp (21)-(22), sech, csch, coth (23)-(28)")
      ->required();
  c->add_option("--t", o->t, "time t >= 0 [s]")->required();
  c->add_option("--e1", o->e1, "tracking error e1 [rad], inside the funnel")->required();
  for (std::size_t i = 0; i < kPfParameters.size(); ++i) {
    const Parameter& q = kPfParameters[i];
    CLI::Option* opt = c->add_option(std::string(q.flag), o->pf_text[i], help_of(q, true));
    // Required unless some PF ignores it; then it defaults to a value every PF accepts.
    if (q.read_by == lemmas::ReadBy::every_pf) {
      opt->required();
    } else {
      o->pf_text[i] = kIgnorableDefault;
      opt->capture_default_str();
    }
  }
  for (std::size_t i = 0; i < kUbfParameters.size(); ++i) {
    const Parameter& q = kUbfParameters[i];
    c->add_option(std::string(q.flag), o->ubf_text[i], help_of(q, false))->required();
  }
  c->add_flag("--as-printed", o->as_printed, "coth: (28) as printed (a_l, b_l in K_3u)");
  c->add_option("--digits", o->digits,
                "significant digits of each value, 1.." + std::to_string(numeric::kEtaMaxDigits) +
                    " (only right digits are printed: fewer where the balls do not decide)")
      ->capture_default_str();
  c->add_flag("--kernel", o->kernel,
              "print the generated double kernel's output instead (17 digits of each double: "
              "accurate only to its contract, relative to the terms that cancel)");
  c->add_flag("--json", o->json,
              "one JSON object on stdout: each value a number with only right digits, and "
              "\"digits\"");
  return Command{c, [o] { return run_eta(*o); }};
}

}  // namespace ppfxt::app
