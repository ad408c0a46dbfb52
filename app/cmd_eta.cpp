// ppfxt eta (DESIGN.md section 4): z1, eta1 = dz1/de1, eta2 = dz1/dt (31) of one UBF x PF pair
// at (t, e1), evaluated by the generated kernels (ppfxt/generated/eta_kernels.hpp), with the
// funnel K_l, K_u and dK/dt. Bad input, e1 outside the funnel, or a result beyond the range of
// double: exit 2, a message naming the parameter, no numbers. --ubf takes 29, 30, ppc (and the
// scenario files' spelling ubf29, ubf30); a_l, b_l, a_u, b_u are read only by the PFs that use
// them (exp ignores them; the printed (28) ignores a_u). Where the funnel's edges are known
// exactly (t = 0: e0 - Delta, e0 + Delta_bar; t >= Ts: -e_inf, ebar_inf) and the inputs are
// exact rationals, e1 on or beyond an edge is refused on the exact values, before rounding.
#include <optional>
#include <stdexcept>
#include <string>

#include <fmt/core.h>
#include <boost/multiprecision/cpp_int.hpp>

#include "app/cli.hpp"
#include "lemmas/barrier_function.hpp"
#include "lemmas/performance_function.hpp"
#include "ppfxt/generated/eta_kernels.hpp"

namespace ppfxt::app {

namespace {
struct EtaOptions {
  std::string ubf, pf;
  std::string t, e1, e0, delta_l, delta_u, einf_l, einf_u, Ts;
  std::string a_l = "1", b_l = "1", a_u = "1", b_u = "1";
  std::string c1, c2, m, n;
  bool as_printed = false;
  bool json = false;
};

double positive(const std::string& name, const std::string& text, const char* eq) {
  const Number x = parse_number(name, text);
  if (!(x.value > 0) || x.negative) {
    throw UsageError(fmt::format("--{}: must be > 0 per {}; got '{}'", name, eq, text));
  }
  return x.value;
}

// A finite number written for the PFs that ignore it: parsed (a typo is still bad input),
// its value not checked.
double ignored(const std::string& name, const std::string& text) {
  return parse_number(name, text).value;
}

using Rational = boost::multiprecision::cpp_rational;

/// The exact rational the text names, or nothing (irrational, or too many digits for Number).
std::optional<Rational> exact_value(const Number& x) {
  if (x.irrational) return std::nullopt;
  if (x.exact) {
    Rational r(x.exact->num, x.exact->den);
    return x.negative ? Rational(-r) : r;
  }
  if (x.value == 0) return Rational(0);
  return std::nullopt;
}

/// The command-line flag of a kernel input ("delta_l" -> "--delta-l").
std::string flag_of(std::string field) {
  for (char& c : field)
    if (c == '_') c = '-';
  return "--" + field;
}

/// The constraint of the generated kernels' domain on one input, with the paper's equation.
std::string constraint_of(const std::string& field) {
  if (field == "t") return "must be finite and >= 0 (the PFs (21)-(28) are defined for t >= 0)";
  if (field == "e1" || field == "e0") return "must be a finite number";
  if (field == "c1" || field == "c2" || field == "m" || field == "n") {
    return "must be finite and > 0 per (29)";
  }
  if (field == "a_l" || field == "b_l" || field == "a_u" || field == "b_u") {
    return "must be finite and > 0 per (23)-(28)";
  }
  if (field == "delta_u" || field == "einf_u") return "must be finite and > 0 per (22)";
  return "must be finite and > 0 per (21)";
}

double odd_ratio(const std::string& name, const std::string& text) {
  const Number x = parse_number(name, text);
  if (x.negative || !x.exact || !x.exact->is_odd_ratio()) {
    throw UsageError(fmt::format(
        "--{}: must be a positive ratio of odd integers ({}2/{}1, both odd) per (29); got '{}'",
        name, name, name, text));
  }
  return x.value;
}

/// e1 strictly inside (lo, hi), decided on the exact rationals; a missing one decides nothing.
void require_inside(const std::optional<Rational>& e1, const std::optional<Rational>& lo,
                    const std::optional<Rational>& hi, const char* where) {
  if (!e1) return;
  if ((lo && *e1 <= *lo) || (hi && *e1 >= *hi)) {
    throw UsageError(fmt::format(
        "--e1: outside the funnel K_l(t) < e1 < K_u(t) of (21)-(28) at {} (on the exact values; "
        "z1 is undefined there)",
        where));
  }
}

void check_exact_edges(const EtaOptions& o, const Number& e0, const Number& t, const Number& e1) {
  const auto x = exact_value(e1), t_exact = exact_value(t);
  const auto ts = exact_value(parse_number("Ts", o.Ts));
  if (!t_exact) return;
  if (*t_exact == 0) {
    const auto e0x = exact_value(e0);
    const auto dl = exact_value(parse_number("delta-l", o.delta_l));
    const auto du = exact_value(parse_number("delta-u", o.delta_u));
    std::optional<Rational> lo, hi;
    if (e0x && dl) lo = *e0x - *dl;
    // The printed (28) does not pass through e0 + Delta_bar at t = 0.
    const bool printed = o.as_printed && o.pf == "coth";
    if (e0x && du && !printed) hi = *e0x + *du;
    require_inside(x, lo, hi, "t = 0, K_l(0) = e0 - Delta, K_u(0) = e0 + Delta_bar");
  } else if (ts && *t_exact >= *ts) {
    const auto el = exact_value(parse_number("einf-l", o.einf_l));
    const auto eu = exact_value(parse_number("einf-u", o.einf_u));
    std::optional<Rational> lo, hi;
    if (el) lo = -*el;
    if (eu) hi = *eu;
    require_inside(x, lo, hi, "t >= Ts, K_l = -e_inf, K_u = ebar_inf");
  }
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
  const bool shaped = v != lemmas::PfVariant::exp;
  const bool reads_a_u = shaped && !(o.as_printed && v == lemmas::PfVariant::coth);
  auto shape = [&](const char* name, const std::string& text, bool read) {
    return read ? positive(name, text, "(23)-(28)") : ignored(name, text);
  };
  const Number e0 = parse_number("e0", o.e0);
  const ppfxt_pf_params pf{e0.value,
                           positive("delta-l", o.delta_l, "(21)"),
                           positive("delta-u", o.delta_u, "(22)"),
                           positive("einf-l", o.einf_l, "(21)"),
                           positive("einf-u", o.einf_u, "(22)"),
                           positive("Ts", o.Ts, "(21)"),
                           shape("a-l", o.a_l, shaped),
                           shape("b-l", o.b_l, shaped),
                           shape("a-u", o.a_u, reads_a_u),
                           shape("b-u", o.b_u, shaped)};
  const ppfxt_ubf_params ubf{positive("c1", o.c1, "(29)"), positive("c2", o.c2, "(29)"),
                             odd_ratio("m", o.m), odd_ratio("n", o.n)};
  const Number t = parse_number("t", o.t);
  if (t.negative && (t.exact || t.value != 0)) {
    throw UsageError("--t: must be >= 0 (the PFs (21)-(28) are defined for t >= 0)");
  }
  const Number e1 = parse_number("e1", o.e1);
  check_exact_edges(o, e0, t, e1);
  generated::EtaOut out{};
  const int rc = generated::eta(u, v, pf, ubf, t.value, e1.value, out, o.as_printed);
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
}  // namespace

Command add_eta_command(CLI::App& root) {
  auto o = std::make_shared<EtaOptions>();
  CLI::App* c = root.add_subcommand(
      "eta", "z1, eta1 = dz1/de1, eta2 = dz1/dt (31) of one UBF x PF pair (generated code)");
  c->add_option("--ubf", o->ubf,
                "barrier: 29, 30 (also spelled ubf29, ubf30) or ppc (classical ln(s_l/s_u))")
      ->required();
  c->add_option("--pf", o->pf, "performance function: exp (21)-(22), sech, csch, coth (23)-(28)")
      ->required();
  c->add_option("--t", o->t, "time t >= 0 [s]")->required();
  c->add_option("--e1", o->e1, "tracking error e1 [rad], inside the funnel")->required();
  c->add_option("--e0", o->e0, "e1(0) [rad] (21)")->required();
  c->add_option("--delta-l", o->delta_l, "Delta > 0 [rad] (21)")->required();
  c->add_option("--delta-u", o->delta_u, "Delta_bar > 0 [rad] (22)")->required();
  c->add_option("--einf-l", o->einf_l, "e_inf > 0 [rad] (21)")->required();
  c->add_option("--einf-u", o->einf_u, "ebar_inf > 0 [rad] (22)")->required();
  c->add_option("--Ts", o->Ts, "prescribed time Ts > 0 [s] (21)")->required();
  c->add_option("--a-l", o->a_l, "a_l > 0 (23)-(28), ignored by exp")->capture_default_str();
  c->add_option("--b-l", o->b_l, "b_l > 0 (23)-(28), ignored by exp")->capture_default_str();
  c->add_option("--a-u", o->a_u, "a_u > 0 (23)-(28), ignored by exp and the printed (28)")
      ->capture_default_str();
  c->add_option("--b-u", o->b_u, "b_u > 0 (23)-(28), ignored by exp")->capture_default_str();
  c->add_option("--c1", o->c1, "c1 > 0 (29)")->required();
  c->add_option("--c2", o->c2, "c2 > 0 (29)")->required();
  c->add_option("--m", o->m, "m = m2/m1, both odd (29)")->required();
  c->add_option("--n", o->n, "n = n2/n1, both odd (29)")->required();
  c->add_flag("--as-printed", o->as_printed, "coth: (28) as printed (a_l, b_l in K_3u)");
  c->add_flag("--json", o->json, "one JSON object on stdout");
  return Command{c, [o] { return run_eta(*o); }};
}

}  // namespace ppfxt::app
