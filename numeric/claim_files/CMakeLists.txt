# ppfxt::claim_files: the claim files of `ppfxt check` (a paper's own inequalities, identities and
# constants): their reading in the model files' grammar and their checks with the samplers,
# rechecks, Arb branch and bound and GiNaC residuals of the built-in claims.
file(GLOB PPFXT_CLAIM_FILES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ppfxt_claim_files STATIC ${PPFXT_CLAIM_FILES_SOURCES})
add_library(ppfxt::claim_files ALIAS ppfxt_claim_files)
ppfxt_set_warnings(ppfxt_claim_files)
target_link_libraries(ppfxt_claim_files PUBLIC ppfxt::claims ppfxt::proof ppfxt::engine ppfxt::symbolic
                      PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
