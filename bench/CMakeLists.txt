# ppfxt_bench: Google Benchmark, one source file per benchmarked subject.
file(GLOB PPFXT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(PPFXT_BENCH_SOURCES)
  add_executable(ppfxt_bench ${PPFXT_BENCH_SOURCES})
  ppfxt_set_warnings(ppfxt_bench)
  target_link_libraries(ppfxt_bench PRIVATE ppfxt::numeric benchmark::benchmark_main)
endif()
