# ppfxt::studies: each command's work as a library function that takes typed options and returns
# a typed result (the scenario with its model laws bound, a simulation, a campaign, a settling
# bound, a verification), between the claims and the command line: app/ parses flags, calls one
# function and prints (docs/design.md section 1).
file(GLOB PPFXT_STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ppfxt_studies STATIC ${PPFXT_STUDIES_SOURCES})
add_library(ppfxt::studies ALIAS ppfxt_studies)
ppfxt_set_warnings(ppfxt_studies)
target_link_libraries(ppfxt_studies PUBLIC ppfxt::claims ppfxt::report ppfxt::control
                                           ppfxt::symbolic fmt::fmt)
