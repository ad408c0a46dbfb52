# ppfxt::report: the output formats, written in one place each. The verify/certify report
# (report.hpp: verification.json, report.md, digests), JSON text with 17 significant digits,
# a Monte Carlo campaign's JSON (montecarlo_json.hpp), a Section IV run's summary, CSV and
# figures (scenario_output.hpp) and gnuplot.
file(GLOB PPFXT_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ppfxt_report STATIC ${PPFXT_REPORT_SOURCES})
add_library(ppfxt::report ALIAS ppfxt_report)
ppfxt_set_warnings(ppfxt_report)
target_link_libraries(ppfxt_report PUBLIC ppfxt::engine ppfxt::control nlohmann_json::nlohmann_json
                                          fmt::fmt)
if(GNUPLOT)
  target_compile_definitions(ppfxt_report PUBLIC PPFXT_GNUPLOT="${GNUPLOT}")
endif()
