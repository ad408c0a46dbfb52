// ppfxt-codegen: run by CMake at build time. Writes the generated kernels of (31):
//   ppfxt-codegen CPP_HEADER C_HEADER NAIVE_HEADER
// (ppfxt/generated/eta_kernels.hpp, ppfxt_eta.h, ppfxt/generated/naive_eta_kernels.hpp).
// Exit code 0 on success, 2 on bad arguments, 3 when generation or writing fails.
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>

#include "symbolic/codegen.hpp"
#include "symbolic/codegen_baselines.hpp"

namespace {
bool write(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  return static_cast<bool>(f);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: ppfxt-codegen CPP_HEADER C_HEADER NAIVE_HEADER\n");
    return 2;
  }
  try {
    using namespace ppfxt::symbolic;
    if (!write(argv[1], generate_eta_header(Lang::cpp)) ||
        !write(argv[2], generate_eta_header(Lang::c)) || !write(argv[3], generate_naive_header())) {
      std::fprintf(stderr, "ppfxt-codegen: cannot write the output files\n");
      return 3;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ppfxt-codegen: %s\n", e.what());
    return 3;
  }
  return 0;
}
