# ppfxt::numeric: samplers, claims and checkers, rechecks, ODE ground truth, controller and
# closed-loop simulation, interval certification. Does not link GiNaC: the derivative code it
# runs comes from the build-time generated header (ppfxt::generated).
file(GLOB_RECURSE PPFXT_NUMERIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ppfxt_numeric STATIC ${PPFXT_NUMERIC_SOURCES})
add_library(ppfxt::numeric ALIAS ppfxt_numeric)
ppfxt_set_warnings(ppfxt_numeric)
target_link_libraries(ppfxt_numeric PUBLIC ppfxt::lemmas ppfxt::arb Boost::headers Eigen3::Eigen
                                           nlohmann_json::nlohmann_json fmt::fmt
                                           tomlplusplus::tomlplusplus Threads::Threads)
if(TARGET ppfxt::generated)
  target_link_libraries(ppfxt_numeric PUBLIC ppfxt::generated)
endif()
target_compile_definitions(ppfxt_numeric PUBLIC PPFXT_VERSION="${PROJECT_VERSION}")
# The shipped Section IV scenarios the closed-loop claims run (numeric/claims/closed_loop.cpp);
# the environment variable PPFXT_SCENARIO_DIR overrides it at run time.
target_compile_definitions(ppfxt_numeric PRIVATE PPFXT_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
if(GNUPLOT)
  target_compile_definitions(ppfxt_numeric PUBLIC PPFXT_GNUPLOT="${GNUPLOT}")
endif()
