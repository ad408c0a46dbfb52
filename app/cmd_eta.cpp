// ppfxt eta (DESIGN.md section 4): z1, eta1 = dz1/de1, eta2 = dz1/dt (31) of one UBF x PF pair
// at (t, e1), evaluated by the generated kernels (ppfxt/generated/eta_kernels.hpp), with the
// funnel K_l, K_u and dK/dt. Bad input or e1 outside the funnel: exit 2, message, no numbers.
#include <string>

#include <fmt/core.h>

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

double odd_ratio(const std::string& name, const std::string& text) {
  const Number x = parse_number(name, text);
  if (x.negative || !x.exact || !x.exact->is_odd_ratio()) {
    throw UsageError(fmt::format(
        "--{}: must be a positive ratio of odd integers ({}2/{}1, both odd) per (29); got '{}'",
        name, name, name, text));
  }
  return x.value;
}

int run_eta(const EtaOptions& o) {
  lemmas::UbfVariant u;
  if (o.ubf == "29") {
    u = lemmas::UbfVariant::ubf29;
  } else if (o.ubf == "30") {
    u = lemmas::UbfVariant::ubf30;
  } else if (o.ubf == "ppc") {
    u = lemmas::UbfVariant::ppc;
  } else {
    throw UsageError("--ubf: must be one of 29, 30, ppc; got '" + o.ubf + "'");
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
  const ppfxt_pf_params pf{
      parse_number("e0", o.e0).value,         positive("delta-l", o.delta_l, "(21)"),
      positive("delta-u", o.delta_u, "(22)"), positive("einf-l", o.einf_l, "(21)"),
      positive("einf-u", o.einf_u, "(22)"),   positive("Ts", o.Ts, "(21)"),
      positive("a-l", o.a_l, "(23)-(28)"),    positive("b-l", o.b_l, "(23)-(28)"),
      positive("a-u", o.a_u, "(23)-(28)"),    positive("b-u", o.b_u, "(23)-(28)")};
  const ppfxt_ubf_params ubf{positive("c1", o.c1, "(29)"), positive("c2", o.c2, "(29)"),
                             odd_ratio("m", o.m), odd_ratio("n", o.n)};
  const double t = parse_number("t", o.t).value;
  if (t < 0) throw UsageError("--t: must be >= 0 (the PFs (21)-(28) are defined for t >= 0)");
  const double e1 = parse_number("e1", o.e1).value;
  generated::EtaOut out{};
  if (generated::eta(u, v, pf, ubf, t, e1, out, o.as_printed) != 0) {
    throw UsageError(
        "--e1: outside the funnel K_l(t) < e1 < K_u(t) of (21)-(28) at this --t (z1 is "
        "undefined there)");
  }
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
  c->add_option("--ubf", o->ubf, "barrier: 29, 30 or ppc (classical ln(s_l/s_u))")->required();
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
  c->add_option("--a-u", o->a_u, "a_u > 0 (23)-(28), ignored by exp")->capture_default_str();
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
