// ppfxt settle (DESIGN.md section 4): every settling bound of Section II.B for one parameter set,
// as a table or (--json) one JSON object with the keys T1, T2, lemma2, lemma3 ({"a", "bound"}),
// lemma4, lemma4_tight, residual_V, T_exact, tightest; a bound whose precondition does not hold
// is null. --require LIST turns a failed precondition into exit code 2.
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/settle_bounds.hpp"

namespace ppfxt::app {

namespace {

struct SettleOptions {
  std::string p, q, mu1, mu2, mu3, tau, V0, require;
  bool json = false;
};

/// The lemmas --require accepts.
const std::set<std::string>& requirable() {
  static const std::set<std::string> names{"lemma2", "lemma3", "lemma4"};
  return names;
}

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

int run_settle(const SettleOptions& o) {
  SettleInput in;
  in.p = parse_number("p", o.p);
  in.q = parse_number("q", o.q);
  in.mu1 = parse_number("mu1", o.mu1);
  in.mu2 = parse_number("mu2", o.mu2);
  in.mu3 = parse_number("mu3", o.mu3);
  in.tau = parse_number("tau", o.tau);
  if (!o.V0.empty()) in.V0 = parse_number("V0", o.V0).value;
  std::vector<std::string> required = split_list(o.require);
  for (const auto& r : required) {
    if (!requirable().count(r)) {
      throw UsageError(
          fmt::format("--require: unknown lemma '{}' (choose from lemma2, lemma3, "
                      "lemma4)",
                      r));
    }
  }
  try {
    validate_settle_input(in);
  } catch (const std::invalid_argument& e) {
    // lemmas::validate names the parameter first ("p must satisfy ..."): make it the flag.
    throw UsageError(std::string("--") + e.what());
  }
  // Preconditions named in --require are decided before any computation.
  for (const auto& r : required) {
    const Precondition pre = r == "lemma2"   ? lemma2_precondition(in.p, in.q)
                             : r == "lemma3" ? lemma3_precondition(in.p, in.q, nullptr)
                                             : lemma4_precondition(in.p, in.q);
    if (!pre.holds) throw UsageError("--require " + r + ": " + pre.failure);
  }
  const SettleBounds b = compute_settle_bounds(in);

  if (o.json) {
    nlohmann::json j{
        {"T1", b.T1},
        {"T2", b.T2},
        {"lemma2", optional_json(b.lemma2)},
        {"lemma3", b.lemma3 ? nlohmann::json{{"a", b.lemma3->a}, {"bound", b.lemma3->bound}}
                            : nlohmann::json(nullptr)},
        {"lemma4", optional_json(b.lemma4)},
        {"lemma4_tight", b.lemma4_tight},
        {"residual_V", b.residual_V},
        {"T_exact", b.T_exact},
        {"tightest", b.tightest},
        {"below_T_exact", b.invalid},
        {"V0", std::isfinite(in.V0) ? nlohmann::json(in.V0) : nlohmann::json("infinity")},
        {"parameters",
         {{"p", in.p.value},
          {"q", in.q.value},
          {"mu1", in.mu1.value},
          {"mu2", in.mu2.value},
          {"mu3", in.mu3.value},
          {"tau", in.tau.value}}}};
    print_json(j);
    return kDone;
  }

  fmt::print(
      "ppfxt settle: p = {}, q = {}, mu1 = {}, mu2 = {}, mu3 = {}, tau = {}, from V0 = {}\n\n",
      in.p.text, in.q.text, in.mu1.text, in.mu2.text, in.mu3.text, in.tau.text,
      std::isfinite(in.V0) ? fmt::format("{:.17g}", in.V0) : std::string("infinity"));
  const auto row = [](const std::string& name, const std::string& eq, const std::string& value,
                      const std::string& note) {
    fmt::print("  {:<14} {:<9} {:<24} {}\n", name, eq, value, note);
  };
  const auto num = [](double v) { return fmt::format("{:.17g}", v); };
  row("bound", "eq.", "value", "note");
  row("T1", "(5)", num(b.T1), "Lemma 1");
  row("T2", "(8)", num(b.T2), "Remark 1, classical");
  row("lemma2", "(10)", b.lemma2 ? num(*b.lemma2) : "null",
      b.lemma2_pre.holds ? "p + q = 2" : b.lemma2_pre.failure);
  row("lemma3", "(11)-(13)", b.lemma3 ? num(b.lemma3->bound) : "null",
      b.lemma3 ? fmt::format("a = {}", b.lemma3->a) : b.lemma3_pre.failure);
  row("lemma4", "(14)-(15)", b.lemma4 ? num(*b.lemma4) : "null",
      b.lemma4_pre.holds ? "as printed" : b.lemma4_pre.failure);
  row("lemma4_tight", "(14)", num(b.lemma4_tight), "each split integrated to its residual level");
  row("residual_V", "(4)", num(b.residual_V), "min{R6, R7}");
  row("T_exact", "(3)", num(b.T_exact), "comparison system, quadrature");
  fmt::print("\n  tightest valid bound: {}\n", b.tightest);
  if (!b.invalid.empty()) {
    std::string list;
    for (const auto& n : b.invalid) list += (list.empty() ? "" : ", ") + n;
    fmt::print("  below T_exact (not valid bounds here): {}\n", list);
  }
  return kDone;
}

}  // namespace

Command add_settle_command(CLI::App& root) {
  auto options = std::make_shared<SettleOptions>();
  CLI::App* app = root.add_subcommand(
      "settle", "Settling-time bounds of Lemmas 1-4 and Remark 1 against the exact settling time");
  app->add_option("--p", options->p, "exponent p, 0 < p < 1 (3); fraction, decimal or sqrt/pi/e")
      ->required();
  app->add_option("--q", options->q, "exponent q > 1 (3)")->required();
  app->add_option("--mu1", options->mu1, "gain mu1 > 0 (3)")->required();
  app->add_option("--mu2", options->mu2, "gain mu2 > 0 (3)")->required();
  app->add_option("--mu3", options->mu3, "perturbation 0 < mu3 < inf (3)")->required();
  app->add_option("--tau", options->tau, "split scalar 0 < tau < 1 (4)")->required();
  app->add_option("--V0", options->V0, "initial value V0 > 0 (default: infinity, worst case)");
  app->add_option("--require", options->require,
                  "comma list of lemma2, lemma3, lemma4: exit 2 if its precondition fails");
  app->add_flag("--json", options->json, "one JSON object on stdout");
  return {app, [options] { return run_settle(*options); }};
}

}  // namespace ppfxt::app
