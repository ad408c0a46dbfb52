# ppfxt::control (installed as ppfxt::control): the plant (1), the reference (42), the
# differentiator, the controllers (32)-(37) and command-filtered backstepping, the closed-loop
# simulation and the scenario loader. It needs only the lemmas, the generated kernels, Boost's
# headers, fmt and toml++: no claim, no Arb, no GiNaC, so a downstream program can link it from
# the installed package. The Section IV runner (control/section4.cpp) draws figures through
# numeric/report and stays in ppfxt::numeric.
set(PPFXT_CONTROL_SOURCES
    control/cfb_controller.cpp control/controller.cpp control/montecarlo_range.cpp
    control/plant.cpp control/scenario.cpp control/simulation.cpp)
# measurement_noise.hpp draws through the header-only part of engine/sampler.hpp (SampleStream).
set(PPFXT_CONTROL_HEADERS
    control/cfb_controller.hpp control/controller.hpp control/differentiator.hpp
    control/measurement_noise.hpp control/model_law.hpp control/montecarlo_range.hpp
    control/montecarlo_spec.hpp control/plant.hpp control/reference.hpp control/scenario.hpp
    control/signed_power.hpp control/simulation.hpp
    engine/sampler.hpp)
add_library(ppfxt_control STATIC ${PPFXT_CONTROL_SOURCES})
add_library(ppfxt::control ALIAS ppfxt_control)
ppfxt_set_warnings(ppfxt_control)
target_sources(ppfxt_control PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}
               FILES ${PPFXT_CONTROL_HEADERS})
target_link_libraries(ppfxt_control
                      PUBLIC ppfxt::lemmas $<BUILD_INTERFACE:ppfxt::generated>
                             $<INSTALL_INTERFACE:ppfxt::kernels> Boost::headers
                      PRIVATE fmt::fmt tomlplusplus::tomlplusplus)
set_target_properties(ppfxt_control PROPERTIES EXPORT_NAME control)
install(TARGETS ppfxt_control EXPORT ppfxtTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        FILE_SET HEADERS DESTINATION ${PPFXT_INSTALL_INCLUDEDIR})

# ppfxt::numeric: samplers, claims and checkers, rechecks, ODE ground truth, the Section IV
# runner, interval certification, reports; and ppfxt::control above. Does not link GiNaC: the
# derivative code it runs comes from the build-time generated header (ppfxt::generated).
file(GLOB_RECURSE PPFXT_NUMERIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(TRANSFORM PPFXT_CONTROL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM PPFXT_NUMERIC_SOURCES ${PPFXT_CONTROL_SOURCES})
add_library(ppfxt_numeric STATIC ${PPFXT_NUMERIC_SOURCES})
add_library(ppfxt::numeric ALIAS ppfxt_numeric)
ppfxt_set_warnings(ppfxt_numeric)
target_link_libraries(ppfxt_numeric PUBLIC ppfxt::control ppfxt::lemmas ppfxt::arb Boost::headers
                                           Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt
                                           tomlplusplus::tomlplusplus Threads::Threads)
if(TARGET ppfxt::generated)
  target_link_libraries(ppfxt_numeric PUBLIC ppfxt::generated)
endif()
target_compile_definitions(ppfxt_numeric PUBLIC PPFXT_VERSION="${PROJECT_VERSION}")
# The source tree's copy of the shipped Section IV scenarios, the last place
# numeric/control/shipped_scenarios.cpp looks (after PPFXT_SCENARIO_DIR and the installed copy).
target_compile_definitions(ppfxt_numeric PRIVATE PPFXT_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
if(GNUPLOT)
  target_compile_definitions(ppfxt_numeric PUBLIC PPFXT_GNUPLOT="${GNUPLOT}")
endif()
