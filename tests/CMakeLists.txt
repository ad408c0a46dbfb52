# GiNaC: the lemmas' templates are also instantiated symbolically (control_law_test.cpp).
ppfxt_add_test_suite(ppfxt_lemmas_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/lemmas
                     LIBS ppfxt::lemmas ppfxt::proof ppfxt::generated PkgConfig::GINAC)
if(TARGET ppfxt::symbolic)
  ppfxt_add_test_suite(ppfxt_symbolic_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/symbolic
                       LIBS ppfxt::symbolic ppfxt::claims)
  # The generated kernels built twice, at -O2 and at -O3 -ffast-math, for codegen_test.cpp.
  foreach(flavour o2 fastmath)
    add_executable(ppfxt_eta_probe_${flavour} symbolic/probe/eta_probe.cpp)
    ppfxt_set_warnings(ppfxt_eta_probe_${flavour})
    target_link_libraries(ppfxt_eta_probe_${flavour} PRIVATE ppfxt::generated ppfxt::lemmas)
    target_include_directories(ppfxt_eta_probe_${flavour} PRIVATE ${PROJECT_SOURCE_DIR})
  endforeach()
  target_compile_options(ppfxt_eta_probe_o2 PRIVATE -O2 -fno-fast-math)
  target_compile_options(ppfxt_eta_probe_fastmath PRIVATE -O3 -ffast-math)
  add_dependencies(ppfxt_symbolic_tests ppfxt_eta_probe_o2 ppfxt_eta_probe_fastmath ppfxt-codegen)
  target_compile_definitions(ppfxt_symbolic_tests PRIVATE
    PPFXT_C_COMPILER="${CMAKE_C_COMPILER}" PPFXT_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
    PPFXT_GENERATED_C_HEADER="${PPFXT_GENERATED_DIR}/ppfxt_eta.h"
    PPFXT_CODEGEN_EXE="$<TARGET_FILE:ppfxt-codegen>"
    PPFXT_PROBE_O2="$<TARGET_FILE:ppfxt_eta_probe_o2>"
    PPFXT_PROBE_FASTMATH="$<TARGET_FILE:ppfxt_eta_probe_fastmath>")
endif()
ppfxt_add_test_suite(ppfxt_numeric_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/numeric
                     LIBS ppfxt::claims ppfxt::report)
ppfxt_add_test_suite(ppfxt_studies_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/studies
                     LIBS ppfxt::studies)
ppfxt_add_test_suite(ppfxt_app_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/app LIBS ppfxt::app)
if(TARGET ppfxt_app_tests)
  # The CLI tests run the real executable.
  add_dependencies(ppfxt_app_tests ppfxt)
  target_compile_definitions(ppfxt_app_tests PRIVATE PPFXT_EXE="$<TARGET_FILE:ppfxt>"
                                                     PPFXT_C_COMPILER="${CMAKE_C_COMPILER}")
endif()
# numeric/control/lane_step_isa.cpp's objects share no code with the rest of the program (what
# the linker could bind a caller to is compiled for AVX2 or AVX-512): checked on the objects
# themselves, and shown to fail on an object that does.
if(TARGET ppfxt_lane_step_avx512)
  add_library(ppfxt_lane_step_offender OBJECT numeric/control/lane_step_offender.cpp)
  add_test(NAME lane_step_isa_objects_share_nothing
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
                   "-DOBJECTS=$<TARGET_OBJECTS:ppfxt_lane_step_avx2>;$<TARGET_OBJECTS:ppfxt_lane_step_avx512>"
                   "-DOFFENDER=$<TARGET_OBJECTS:ppfxt_lane_step_offender>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/numeric/control/lane_step_symbols.cmake)
endif()
if(TARGET ppfxt-mpi)
  # ppfxt-mpi with 2 ranks against the single run (label mpi: `ctest -LE mpi` skips it).
  add_test(NAME ppfxt_mpi_equals_single_run
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/mpi_equals_single_run.sh
                   $<TARGET_FILE:ppfxt> $<TARGET_FILE:ppfxt-mpi> ${MPIEXEC_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(ppfxt_mpi_equals_single_run PROPERTIES LABELS mpi TIMEOUT 600)
endif()
# libFuzzer targets (fuzz/, clang only): the asan preset turns them on.
option(PPFXT_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)
if(PPFXT_BUILD_FUZZERS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/fuzz ${PROJECT_BINARY_DIR}/fuzz)
elseif(TARGET ppfxt::symbolic)
  # Without libFuzzer (any compiler): the model target's committed corpus replayed once per
  # input by fuzz/replay_main.cpp, so that its contract holds in every build.
  add_executable(ppfxt_fuzz_model_replay ${PROJECT_SOURCE_DIR}/fuzz/model_fuzz.cpp
                                         ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
  ppfxt_set_warnings(ppfxt_fuzz_model_replay)
  target_include_directories(ppfxt_fuzz_model_replay PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(ppfxt_fuzz_model_replay PRIVATE ppfxt::claims)
  add_test(NAME ppfxt_fuzz_model_corpus
           COMMAND ppfxt_fuzz_model_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/model)
endif()
