// ppfxt codegen --out DIR [--lang c|cpp|mex] (DESIGN.md sections 4, 5): writes the generated
// kernels of (31): ppfxt_eta.h (self-contained C99/C++, --lang c, the default),
// eta_kernels.hpp (the C++ header ppfxt itself uses, --lang cpp), or the MEX source
// ppfxt_eta_mex.c for MATLAB / GNU Octave together with the ppfxt_eta.h it includes (--lang
// mex, symbolic/mex_codegen.hpp). With --model MODEL.toml, the kernel of that model file
// instead (ppfxt_eta_model_<name>.h or .hpp, symbolic/model_codegen.hpp; with --lang mex its
// MEX source ppfxt_eta_model_<name>_mex.c and the .h it includes). Each file is written to a
// temporary name and renamed only when every file is complete. Requires ppfxt::symbolic.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/interrupt.hpp"
#ifdef PPFXT_HAVE_SYMBOLIC
#include "symbolic/codegen.hpp"
#include "symbolic/mex_codegen.hpp"
#include "symbolic/model_codegen.hpp"
#endif

namespace ppfxt::app {

namespace {
struct CodegenOptions {
  std::string out, lang = "c", model;
  bool json = false;
};

#ifdef PPFXT_HAVE_SYMBOLIC
// One output file: its final path, the temporary it is written to first, and its text.
struct OutFile {
  std::filesystem::path path, tmp;
  std::unique_ptr<InterruptCleanup> cleanup;
  std::ofstream stream;
  std::string text;
};
#endif

int run_codegen(const CodegenOptions& o) {
  if (o.lang != "c" && o.lang != "cpp" && o.lang != "mex") {
    throw UsageError("--lang: must be c, cpp or mex; got '" + o.lang + "'");
  }
#ifdef PPFXT_HAVE_SYMBOLIC
  // A model file is read (and refused when malformed) before anything is written.
  std::optional<symbolic::Model> model;
  if (!o.model.empty()) {
    try {
      model = symbolic::read_model_file(o.model);
    } catch (const symbolic::ModelError& e) {
      throw UsageError(e.what());
    }
  }
  // The location is checked (and the temporary files opened) before the kernels are generated.
  const std::filesystem::path dir(o.out);
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
    throw UsageError("--out: '" + o.out + "' is a file, not a folder");
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("--out: cannot create directory '" + o.out + "': " + ec.message());
  std::vector<std::string> names;
  if (model && o.lang == "mex") {
    names = {symbolic::model_mex_source_file(*model),
             symbolic::model_header_file(*model, symbolic::Lang::c)};
  } else if (model) {
    names = {symbolic::model_header_file(*model,
                                         o.lang == "c" ? symbolic::Lang::c : symbolic::Lang::cpp)};
  } else if (o.lang == "mex") {
    names = {std::string(symbolic::kMexSourceFile), std::string(symbolic::kMexHeaderFile)};
  } else {
    names = {o.lang == "c" ? "ppfxt_eta.h" : "eta_kernels.hpp"};
  }
  std::vector<OutFile> files(names.size());
  auto remove_temporaries = [&] {
    for (auto& f : files) {
      if (f.stream.is_open()) f.stream.close();
      if (!f.tmp.empty()) std::filesystem::remove(f.tmp, ec);
    }
  };
  for (std::size_t i = 0; i < names.size(); ++i) {
    OutFile& f = files[i];
    f.path = dir / names[i];
    f.tmp = dir / fmt::format(".{}.ppfxt-{}", names[i], static_cast<long>(::getpid()));
    f.cleanup = std::make_unique<InterruptCleanup>(f.tmp, CleanupKind::file);
    f.stream.open(f.tmp, std::ios::binary | std::ios::trunc);
    if (!f.stream) {
      const std::string why = std::strerror(errno);
      remove_temporaries();
      throw UsageError("--out: cannot write in '" + o.out + "': " + why);
    }
  }
  try {
    if (model && o.lang == "mex") {
      files[1].text = symbolic::generate_model_header(*model, symbolic::Lang::c);
      files[0].text = symbolic::generate_model_mex_source(*model, files[1].text);
    } else if (model) {
      files[0].text = symbolic::generate_model_header(
          *model, o.lang == "c" ? symbolic::Lang::c : symbolic::Lang::cpp);
    } else if (o.lang == "mex") {
      files[1].text = symbolic::generate_eta_header(symbolic::Lang::c);
      files[0].text = symbolic::generate_mex_source(files[1].text);
    } else {
      files[0].text =
          symbolic::generate_eta_header(o.lang == "c" ? symbolic::Lang::c : symbolic::Lang::cpp);
    }
    for (auto& f : files) {
      f.stream << f.text;
      f.stream.close();
      if (!f.stream) throw UsageError("--out: cannot write '" + f.path.string() + "' (disk full?)");
    }
    for (auto& f : files) std::filesystem::rename(f.tmp, f.path);
  } catch (...) {
    remove_temporaries();
    throw;
  }
  if (o.json) {
    nlohmann::json j{
        {"file", files[0].path.string()}, {"bytes", files[0].text.size()}, {"lang", o.lang}};
    if (o.lang == "mex") {
      j["header"] = files[1].path.string();
      j["header_bytes"] = files[1].text.size();
    }
    print_json(j);
  } else {
    for (const auto& f : files) fmt::print("wrote {} ({} bytes)\n", f.path.string(), f.text.size());
  }
  return kDone;
#else
  throw std::runtime_error("ppfxt was built without ppfxt::symbolic (GiNaC): codegen unavailable");
#endif
}
}  // namespace

Command add_codegen_command(CLI::App& root) {
  auto o = std::make_shared<CodegenOptions>();
  CLI::App* c = root.add_subcommand(
      "codegen", "write the generated eta kernels (ppfxt_eta.h) or a MEX source over them");
  c->add_option("--out", o->out, "output directory")->required();
  c->add_option("--lang", o->lang,
                "c (ppfxt_eta.h, default), cpp (eta_kernels.hpp) or mex (ppfxt_eta_mex.c and "
                "the ppfxt_eta.h it includes)")
      ->capture_default_str();
  c->add_option("--model", o->model,
                "a model file (TOML): write the kernel ppfxt_eta_model_<name> of its funnel and "
                "barrier instead (with --lang mex: ppfxt_eta_model_<name>_mex.c and its .h)");
  c->add_flag("--json", o->json, "one JSON object on stdout");
  return Command{c, [o] { return run_codegen(*o); }};
}

}  // namespace ppfxt::app
