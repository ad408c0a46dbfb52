// libFuzzer target: a claim file (numeric/claim_files/claim_file.hpp) on arbitrary text:
// parse_claim_file, then for a file it accepts the double and Arb evaluations of every
// expression at a point of its domain (what `ppfxt check` samples). Accepted outcomes: a file, or
// ClaimFileError (the documented refusal). Findings: any other exception, a crash, a sanitizer
// report, and an input that takes more than kMaxSecondsPerInput (the limits of claim_file.hpp and
// model_grammar.hpp bound each step before it is taken). The claims' campaigns and branch and
// bound are not run: their cost is the budgets', not the input's.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "numeric/claim_files/claim_file.hpp"
#include "numeric/claim_files/domain_sampler.hpp"
#include "numeric/claim_files/expr_double.hpp"

namespace {

/// The longest a claim file may take from parse to its evaluations [s]: the shipped files take
/// well under a second; libFuzzer's own -timeout (scripts/fuzz.sh) is 20 s.
constexpr double kMaxSecondsPerInput = 10.0;
/// Seed of the one sample point evaluated per claim.
constexpr std::uint64_t kFuzzSeed = 1;

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "claim_file_fuzz: %s: %.400s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto start = std::chrono::steady_clock::now();
  const std::string text(reinterpret_cast<const char*>(data), size);
  using namespace ppfxt::claim_files;
  ClaimFile f;
  try {
    f = parse_claim_file(text, "fuzz.toml");
  } catch (const ClaimFileError&) {
    return 0;
  }
  const DomainSampler sampler(f.variables);
  for (const Claim& c : f.claims) {
    const std::vector<double> x = sampler.draw(kFuzzSeed, c.id, 0);
    if (!sampler.contains(x)) finding("a sample outside its domain", c.id);
    std::vector<ppfxt::Ball> b;
    for (double v : x) b.emplace_back(v);
    for (const Expression& e : c.terms) {
      (void)eval_double(compile_double(e.tree), x);
      (void)ppfxt::proof::eval_ball(e.tree, b);
    }
  }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (secs > kMaxSecondsPerInput) finding("too slow", std::to_string(secs) + " s");
  return 0;
}
