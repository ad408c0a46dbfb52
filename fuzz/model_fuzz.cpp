// libFuzzer target: a model file (symbolic/model.hpp) on arbitrary text: parse_model, then for a
// model it accepts the axioms' trees (numeric/claims/model_trees.hpp axiom_model, what `ppfxt model
// check` evaluates) and the generated code (the C and C++ headers, the run-time source). Accepted
// outcomes: a model, or ModelError (the documented refusal). Findings: any other exception, a
// crash, a sanitizer report, and
//   - generated text that is not printable ASCII and newlines;
//   - a comment of the generated text that does not close where the generator closes it (the
//     header's first comment ends with " */" just before its #ifndef guard), or a "/*" inside a
//     comment: no text from the file can end a comment and become code;
//   - an input that takes more than kMaxSecondsPerInput (the limits of model_grammar.hpp bound
//     each step before it is taken).
// The axiom claims themselves (branch and bound over boxes) are not run: their cost is that of
// the trees, which are built and bounded here.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "numeric/claims/model_trees.hpp"
#include "symbolic/codegen.hpp"
#include "symbolic/model.hpp"
#include "symbolic/model_codegen.hpp"

namespace {

/// The longest a model may take from parse to generated code [s]: the largest shipped model
/// takes well under a second; libFuzzer's own -timeout (scripts/fuzz.sh) is 20 s.
constexpr double kMaxSecondsPerInput = 10.0;

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "model_fuzz: %s: %.400s\n", what, detail.c_str());
  std::abort();
}

// Every comment "/* ... */" of `code` closes before another opens, and nothing but printable
// ASCII and newlines is in it.
void check_generated(const std::string& code) {
  for (const char c : code) {
    if (c != '\n' && (c < 0x20 || c > 0x7e))
      finding("a non-printable byte in generated code", code);
  }
  std::size_t at = 0;
  while ((at = code.find("/*", at)) != std::string::npos) {
    const std::size_t end = code.find("*/", at + 2);
    if (end == std::string::npos) finding("an unclosed comment", code.substr(at));
    const std::size_t inner = code.find("/*", at + 2);
    if (inner != std::string::npos && inner < end)
      finding("a comment inside a comment", code.substr(at));
    at = end + 2;
  }
}

// The header's first comment ends just before its include guard: a "*/" from the file would
// end it early and leave the rest as code.
void check_header(const std::string& h, const std::string& guard_start) {
  check_generated(h);
  const std::size_t end = h.find("*/");
  if (end == std::string::npos ||
      h.compare(end, 3 + guard_start.size(), "*/\n" + guard_start) != 0) {
    finding("the header's comment does not end at its guard", h.substr(0, 2000));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto start = std::chrono::steady_clock::now();
  const std::string text(reinterpret_cast<const char*>(data), size);
  using namespace ppfxt::symbolic;
  Model m;
  try {
    m = parse_model(text, "fuzz.toml");
  } catch (const ModelError&) {
    return 0;
  }
  (void)axiom_model(m);
  check_header(generate_model_header(m, Lang::c), "#ifndef PPFXT_ETA_MODEL_");
  check_header(generate_model_header(m, Lang::cpp), "#ifndef PPFXT_ETA_MODEL_");
  check_generated(generate_model_runtime_source(m));
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (secs > kMaxSecondsPerInput) finding("too slow", std::to_string(secs) + " s");
  return 0;
}
