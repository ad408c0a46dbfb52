# ppfxt_bench: Google Benchmark, one source file per benchmarked subject.
file(GLOB PPFXT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# peer_accuracy.cpp is its own program (ppfxt_peer_accuracy, below), not a benchmark.
list(REMOVE_ITEM PPFXT_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/peer_accuracy.cpp)
# eta_batch_sleef_bench.cpp: the batch kernels with SLEEF (libsleef-dev), against the default
# libmvec of eta_batch_bench.cpp; left out without SLEEF.
find_library(PPFXT_SLEEF_LIBRARY sleef)
if(NOT PPFXT_SLEEF_LIBRARY)
  list(REMOVE_ITEM PPFXT_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/eta_batch_sleef_bench.cpp)
  message(STATUS "ppfxt_bench: no libsleef: the SLEEF batch benchmarks are left out")
endif()
# model_kernel_bench.cpp: a model file's kernel compiled at run time (studies/model_scenario.hpp),
# which needs ppfxt::symbolic (GiNaC); left out without it.
if(NOT TARGET ppfxt::symbolic)
  list(REMOVE_ITEM PPFXT_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/model_kernel_bench.cpp)
endif()
if(PPFXT_BENCH_SOURCES)
  add_executable(ppfxt_bench ${PPFXT_BENCH_SOURCES})
  ppfxt_set_warnings(ppfxt_bench)
  target_link_libraries(ppfxt_bench PRIVATE ppfxt::claims ppfxt::report benchmark::benchmark_main)
  if(TARGET ppfxt::symbolic)
    target_link_libraries(ppfxt_bench PRIVATE ppfxt::studies)
  endif()
  # The shipped scenarios the closed-loop benchmarks run (bench/controller_bench.cpp).
  target_compile_definitions(ppfxt_bench PRIVATE
                             PPFXT_BENCH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
  if(PPFXT_SLEEF_LIBRARY)
    target_link_libraries(ppfxt_bench PRIVATE ${PPFXT_SLEEF_LIBRARY})
  endif()
  # The SymPy peer of the eta kernels (eta_batch_bench.cpp), generated at build time by
  # sympy_peer.py with Debian's python3 and python3-sympy (scripts/setup.sh); without them the
  # peer's benchmarks are left out, and configure says so.
  find_program(PPFXT_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  set(sympy_rc 1)
  if(PPFXT_DEBIAN_PYTHON3)
    execute_process(COMMAND ${PPFXT_DEBIAN_PYTHON3} -c "import sympy" RESULT_VARIABLE sympy_rc
                    OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(sympy_rc EQUAL 0)
    set(peer ${PPFXT_GENERATED_DIR}/ppfxt/generated/sympy_peer.hpp)
    add_custom_command(
      OUTPUT ${peer}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PPFXT_GENERATED_DIR}/ppfxt/generated
      COMMAND ${PPFXT_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/sympy_peer.py ${peer}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sympy_peer.py
      COMMENT "sympy_peer.py: the SymPy cse peer of the eta kernels"
      VERBATIM)
    add_custom_target(ppfxt_sympy_peer DEPENDS ${peer})
    add_dependencies(ppfxt_bench ppfxt_sympy_peer)
    target_compile_definitions(ppfxt_bench PRIVATE PPFXT_HAVE_SYMPY_PEER=1)
    # The peer's distance from the kernels (bench/README.md).
    add_executable(ppfxt_peer_accuracy peer_accuracy.cpp)
    ppfxt_set_warnings(ppfxt_peer_accuracy)
    target_link_libraries(ppfxt_peer_accuracy PRIVATE ppfxt::generated)
    target_include_directories(ppfxt_peer_accuracy PRIVATE ${PROJECT_SOURCE_DIR})
    add_dependencies(ppfxt_peer_accuracy ppfxt_sympy_peer)
  else()
    message(STATUS "ppfxt_bench: no /usr/bin/python3 with sympy (python3-sympy): the SymPy peer "
                   "benchmarks are left out")
  endif()
endif()
