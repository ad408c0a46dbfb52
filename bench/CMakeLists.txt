# ppfxt_bench: Google Benchmark, one source file per benchmarked subject.
file(GLOB PPFXT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(PPFXT_BENCH_SOURCES)
  add_executable(ppfxt_bench ${PPFXT_BENCH_SOURCES})
  ppfxt_set_warnings(ppfxt_bench)
  target_link_libraries(ppfxt_bench PRIVATE ppfxt::numeric benchmark::benchmark_main)
  # The shipped scenarios the closed-loop benchmarks run (bench/controller_bench.cpp).
  target_compile_definitions(ppfxt_bench PRIVATE
                             PPFXT_BENCH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
endif()
