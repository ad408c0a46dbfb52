// ppfxt codegen --out DIR [--lang c|cpp] (DESIGN.md sections 4, 5): writes the generated
// kernels of (31): ppfxt_eta.h (self-contained C99/C++, --lang c, the default) or
// eta_kernels.hpp (the C++ header ppfxt itself uses, --lang cpp). Requires ppfxt::symbolic.
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/core.h>

#include "app/cli.hpp"
#ifdef PPFXT_HAVE_SYMBOLIC
#include "symbolic/codegen.hpp"
#endif

namespace ppfxt::app {

namespace {
struct CodegenOptions {
  std::string out, lang = "c";
  bool json = false;
};

int run_codegen(const CodegenOptions& o) {
  if (o.lang != "c" && o.lang != "cpp") {
    throw UsageError("--lang: must be c or cpp; got '" + o.lang + "'");
  }
#ifdef PPFXT_HAVE_SYMBOLIC
  const std::string text =
      symbolic::generate_eta_header(o.lang == "c" ? symbolic::Lang::c : symbolic::Lang::cpp);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw UsageError("--out: cannot create directory '" + o.out + "': " + ec.message());
  const std::filesystem::path path =
      std::filesystem::path(o.out) / (o.lang == "c" ? "ppfxt_eta.h" : "eta_kernels.hpp");
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) throw UsageError("--out: cannot write '" + tmp.string() + "'");
  }
  std::filesystem::rename(tmp, path);
  if (o.json) {
    print_json({{"file", path.string()}, {"bytes", text.size()}, {"lang", o.lang}});
  } else {
    fmt::print("wrote {} ({} bytes)\n", path.string(), text.size());
  }
  return kDone;
#else
  throw std::runtime_error("ppfxt was built without ppfxt::symbolic (GiNaC): codegen unavailable");
#endif
}
}  // namespace

Command add_codegen_command(CLI::App& root) {
  auto o = std::make_shared<CodegenOptions>();
  CLI::App* c = root.add_subcommand("codegen", "write the generated eta kernels (ppfxt_eta.h)");
  c->add_option("--out", o->out, "output directory")->required();
  c->add_option("--lang", o->lang, "c (ppfxt_eta.h, default) or cpp (eta_kernels.hpp)")
      ->capture_default_str();
  c->add_flag("--json", o->json, "one JSON object on stdout");
  return Command{c, [o] { return run_codegen(*o); }};
}

}  // namespace ppfxt::app
