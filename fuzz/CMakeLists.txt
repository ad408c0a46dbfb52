# libFuzzer targets (clang only; the asan preset turns PPFXT_BUILD_FUZZERS on): one executable
# per input format, each run by scripts/fuzz.sh from its committed corpus fuzz/corpus/<name>/.
#   ppfxt_fuzz_parse_number  app/cli.hpp parse_number on arbitrary text
#   ppfxt_fuzz_cli           the ppfxt command line (CLI11 setup of app/main.cpp), eta run in process
#   ppfxt_fuzz_scenario      numeric/control/scenario.hpp parse_scenario on arbitrary TOML
#   ppfxt_fuzz_eta_kernels   the generated kernels (C and C++ headers) on arbitrary doubles
#   ppfxt_fuzz_model         symbolic/model.hpp parse_model, the axioms' trees and the generated
#                            code of a model file on arbitrary text
#   ppfxt_fuzz_claim_file    numeric/claim_files/claim_file.hpp parse_claim_file and the
#                            evaluations of a claim file's expressions on arbitrary text
foreach(name parse_number cli scenario eta_kernels model claim_file)
  add_executable(ppfxt_fuzz_${name} ${name}_fuzz.cpp)
  ppfxt_set_warnings(ppfxt_fuzz_${name})
  target_compile_options(ppfxt_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(ppfxt_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(ppfxt_fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()
target_link_libraries(ppfxt_fuzz_parse_number PRIVATE ppfxt::app)
target_link_libraries(ppfxt_fuzz_cli PRIVATE ppfxt::app)
target_link_libraries(ppfxt_fuzz_scenario PRIVATE ppfxt::control)
target_link_libraries(ppfxt_fuzz_eta_kernels PRIVATE ppfxt::generated ppfxt::lemmas)
target_link_libraries(ppfxt_fuzz_model PRIVATE ppfxt::claims)
target_link_libraries(ppfxt_fuzz_claim_file PRIVATE ppfxt::claim_files)
add_custom_target(ppfxt_fuzzers DEPENDS ppfxt_fuzz_parse_number ppfxt_fuzz_cli ppfxt_fuzz_scenario
                                        ppfxt_fuzz_eta_kernels ppfxt_fuzz_model
                                        ppfxt_fuzz_claim_file)
