# ppfxt::engine: how claims are run. The claim vocabulary (claim.hpp: ids, verdicts, evidence,
# the registry), counter-based seeded sampling (sampler.hpp), high-precision rechecks, shards and
# their mergeable states, worker threads. Below every other numeric floor; installed, because
# ppfxt::control's measurement noise draws through its SampleStream.
file(GLOB PPFXT_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB PPFXT_ENGINE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(ppfxt_engine STATIC ${PPFXT_ENGINE_SOURCES})
add_library(ppfxt::engine ALIAS ppfxt_engine)
ppfxt_set_warnings(ppfxt_engine)
target_sources(ppfxt_engine PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}
               FILES ${PPFXT_ENGINE_HEADERS})
target_link_libraries(ppfxt_engine PUBLIC ppfxt::lemmas Boost::headers nlohmann_json::nlohmann_json
                                          Threads::Threads)
set_target_properties(ppfxt_engine PROPERTIES EXPORT_NAME engine)
install(TARGETS ppfxt_engine EXPORT ppfxtTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        FILE_SET HEADERS DESTINATION ${PPFXT_INSTALL_INCLUDEDIR})
