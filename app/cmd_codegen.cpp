// ppfxt codegen --out DIR [--lang c|cpp] (DESIGN.md sections 4, 5): writes the generated
// kernels of (31): ppfxt_eta.h (self-contained C99/C++, --lang c, the default) or
// eta_kernels.hpp (the C++ header ppfxt itself uses, --lang cpp). Requires ppfxt::symbolic.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/interrupt.hpp"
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
  // The location is checked (and the temporary file opened) before the kernels are generated.
  const std::filesystem::path dir(o.out);
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
    throw UsageError("--out: '" + o.out + "' is a file, not a folder");
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("--out: cannot create directory '" + o.out + "': " + ec.message());
  const std::filesystem::path path = dir / (o.lang == "c" ? "ppfxt_eta.h" : "eta_kernels.hpp");
  const std::filesystem::path tmp =
      dir / fmt::format(".{}.ppfxt-{}", path.filename().string(), static_cast<long>(::getpid()));
  InterruptCleanup cleanup(tmp, CleanupKind::file);
  std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
  if (!f) {
    throw UsageError("--out: cannot write in '" + o.out + "': " + std::strerror(errno));
  }
  std::string text;
  try {
    text = symbolic::generate_eta_header(o.lang == "c" ? symbolic::Lang::c : symbolic::Lang::cpp);
    f << text;
    f.close();
    if (!f) throw UsageError("--out: cannot write '" + path.string() + "' (disk full?)");
    std::filesystem::rename(tmp, path);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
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
