// ppfxt codegen --out DIR [--lang c|cpp|mex] (DESIGN.md sections 4, 5): writes the generated
// kernels of (31): ppfxt_eta.h (self-contained C99/C++, --lang c, the default),
// eta_kernels.hpp (the C++ header ppfxt itself uses, --lang cpp), or the MEX source
// ppfxt_eta_mex.c for MATLAB / GNU Octave together with the ppfxt_eta.h it includes (--lang
// mex, symbolic/mex_codegen.hpp). With --model MODEL.toml, the kernel of that model file
// instead (ppfxt_eta_model_<name>.h or .hpp, symbolic/model_codegen.hpp; with --lang mex its
// MEX source ppfxt_eta_model_<name>_mex.c and the .h it includes). DIR is replaced as a whole
// once every file is complete (app/output_dir.hpp: a symbolic link or a folder holding other
// files is refused, exit 2). Requires ppfxt::symbolic.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/output_dir.hpp"
#include "symbolic/codegen.hpp"
#include "symbolic/mex_codegen.hpp"
#include "symbolic/model_codegen.hpp"

namespace ppfxt::app {

namespace {
/// The longest file name codegen writes: NAME_MAX (255) less room for a temporary's affixes.
constexpr std::size_t kMaxFileName = 200;

struct CodegenOptions {
  std::string out, lang = "c", model;
  bool json = false;
};

// One output file: its final path and its text.
struct OutFile {
  std::filesystem::path path;
  std::string text;
};

int run_codegen(const CodegenOptions& o) {
  if (o.lang != "c" && o.lang != "cpp" && o.lang != "mex") {
    throw UsageError("--lang: must be c, cpp or mex; got '" + o.lang + "'");
  }
  // A model file is read (and refused when malformed) before anything is written.
  std::optional<symbolic::Model> model;
  if (!o.model.empty()) {
    try {
      model = symbolic::read_model_file(o.model);
    } catch (const symbolic::ModelError& e) {
      throw UsageError(e.what());
    }
  }
  // The location is checked before the kernels are generated; the files are written into the
  // staging folder of --out and put in place together (app/output_dir.hpp: no link followed, no
  // foreign file replaced).
  StagedOutput output("out", o.out, codegen_output_owned);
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
  for (std::size_t i = 0; i < names.size(); ++i) {
    // A generated name is one plain component (a model's name is a C identifier) that fits
    // NAME_MAX with the staging temporaries' affixes.
    if (std::filesystem::path(names[i]).filename() != names[i]) {
      throw std::logic_error("codegen: the generated file name '" + names[i] +
                             "' is not a plain file name");
    }
    if (names[i].size() > kMaxFileName) {
      throw UsageError(fmt::format(
          "{}: name: the model's name is {} bytes long: its file {}... would be longer than {} "
          "bytes (give the model a shorter name)",
          o.model, model ? model->name.size() : 0, names[i].substr(0, 40), kMaxFileName));
    }
    files[i].path = output.target() / names[i];
  }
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
  output.write([&] {
    for (std::size_t i = 0; i < files.size(); ++i) {
      const std::filesystem::path p = output.staging() / names[i];
      std::ofstream out(p, std::ios::binary | std::ios::trunc);
      out << files[i].text;
      out.close();
      if (!out) {
        throw std::runtime_error("cannot write " + p.string() + ": " + std::strerror(errno));
      }
    }
  });
  output.commit();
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
