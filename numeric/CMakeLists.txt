# ppfxt::control (installed as ppfxt::control): the plant (1), the reference (42), the
# differentiator, the controllers (32)-(37) and command-filtered backstepping, the closed-loop
# simulation and the scenario loader. It needs only the lemmas, the generated kernels, Boost's
# headers, fmt and toml++: no claim, no Arb, no GiNaC, so a downstream program can link it from
# the installed package. The Section IV runner (control/section4.cpp) draws figures through
# numeric/report and stays in ppfxt::numeric.
set(PPFXT_CONTROL_SOURCES
    control/cfb_controller.cpp control/controller.cpp control/lane_simulation.cpp
    control/montecarlo_range.cpp control/plant.cpp control/scenario.cpp control/simulation.cpp
    control/step_recorder.cpp)
# measurement_noise.hpp draws through the header-only part of engine/sampler.hpp (SampleStream).
set(PPFXT_CONTROL_HEADERS
    control/cfb_controller.hpp control/controller.hpp control/differentiator.hpp
    control/measurement_noise.hpp control/model_law.hpp control/montecarlo_range.hpp
    control/montecarlo_spec.hpp control/plant.hpp control/reference.hpp control/scenario.hpp
    control/signed_power.hpp control/simulation.hpp control/lane_simulation.hpp
    control/lane_step.hpp control/step_recorder.hpp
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
# The campaigns' lane step (control/lane_step.hpp), one object per instruction set, entered only
# on a processor that has it (control/lane_simulation.cpp). -ffp-contract=off: no fused
# multiply-add the scalar step does not do.
foreach(isa IN ITEMS avx2 avx512)
  add_library(ppfxt_lane_step_${isa} OBJECT control/lane_step_isa.cpp)
  ppfxt_set_warnings(ppfxt_lane_step_${isa})
  target_link_libraries(ppfxt_lane_step_${isa} PRIVATE ppfxt::lemmas ppfxt::generated
                                                       Boost::headers)
  target_include_directories(ppfxt_lane_step_${isa} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(ppfxt_lane_step_${isa} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()
target_compile_definitions(ppfxt_lane_step_avx2 PRIVATE PPFXT_LANE_WIDTH=4)
target_compile_options(ppfxt_lane_step_avx2 PRIVATE -mavx2 -mfma -ffp-contract=off)
target_compile_definitions(ppfxt_lane_step_avx512 PRIVATE PPFXT_LANE_WIDTH=8)
target_compile_options(ppfxt_lane_step_avx512 PRIVATE -mavx512f -mavx2 -mfma -ffp-contract=off)
target_sources(ppfxt_control PRIVATE $<TARGET_OBJECTS:ppfxt_lane_step_avx2>
                                     $<TARGET_OBJECTS:ppfxt_lane_step_avx512>)
install(TARGETS ppfxt_control EXPORT ppfxtTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        FILE_SET HEADERS DESTINATION ${PPFXT_INSTALL_INCLUDEDIR})

# ppfxt::numeric: samplers, claims and checkers, rechecks, ODE ground truth, the Section IV
# runner, interval certification, reports; and ppfxt::control above. Does not link GiNaC: the
# derivative code it runs comes from the build-time generated header (ppfxt::generated).
file(GLOB_RECURSE PPFXT_NUMERIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(TRANSFORM PPFXT_CONTROL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM PPFXT_NUMERIC_SOURCES ${PPFXT_CONTROL_SOURCES}
     ${CMAKE_CURRENT_SOURCE_DIR}/control/lane_step_isa.cpp)
# numeric/claim_files/ is a library of its own (it reads GiNaC expressions): ppfxt::claim_files.
list(FILTER PPFXT_NUMERIC_SOURCES EXCLUDE REGEX "/claim_files/")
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
if(TARGET ppfxt::symbolic)
  add_subdirectory(claim_files)
endif()
