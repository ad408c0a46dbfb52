# ppfxt::control (installed): the plant (1), the reference (42), the differentiator (33)-(34),
# the controllers (32)-(37) and command-filtered backstepping, the closed-loop simulation, the
# scenario loader, the Section IV runner, V (38) and (40) along a run, and Monte Carlo campaigns
# with their typed summary. It needs the lemmas, the generated kernels, ppfxt::engine (seeded
# draws, shards, worker threads), Boost's headers, fmt and toml++: no claim, no Arb, no GiNaC, no
# output format, so a downstream program can link it from the installed package.
file(GLOB PPFXT_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB PPFXT_CONTROL_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
# lane_step_isa.cpp is compiled once per instruction set, below.
list(REMOVE_ITEM PPFXT_CONTROL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/lane_step_isa.cpp)
add_library(ppfxt_control STATIC ${PPFXT_CONTROL_SOURCES})
add_library(ppfxt::control ALIAS ppfxt_control)
ppfxt_set_warnings(ppfxt_control)
target_sources(ppfxt_control PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}
               FILES ${PPFXT_CONTROL_HEADERS})
target_link_libraries(ppfxt_control
                      PUBLIC ppfxt::lemmas ppfxt::engine $<BUILD_INTERFACE:ppfxt::generated>
                             $<INSTALL_INTERFACE:ppfxt::kernels> Boost::headers
                      PRIVATE fmt::fmt tomlplusplus::tomlplusplus)
set_target_properties(ppfxt_control PROPERTIES EXPORT_NAME control)
# The source tree's copy of the shipped Section IV scenarios, the last place shipped_scenarios.cpp
# looks (after the PPFXT_SCENARIO_DIR environment variable and the installed copy).
target_compile_definitions(ppfxt_control PRIVATE PPFXT_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
# The campaigns' lane step (control/lane_step.hpp), one object per instruction set, entered only
# on a processor that has it (control/lane_simulation.cpp). -ffp-contract=off: no fused
# multiply-add the scalar step does not do.
foreach(isa IN ITEMS avx2 avx512)
  add_library(ppfxt_lane_step_${isa} OBJECT lane_step_isa.cpp)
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
