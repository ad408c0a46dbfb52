# ppfxt::proof: the proof methods. Arb balls over the lemmas' templates, branch and bound,
# certificates and their verdicts, model expression trees as balls, eta as balls, T_exact by
# quadrature (settling_truth), Remark 1's margin.
file(GLOB PPFXT_PROOF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ppfxt_proof STATIC ${PPFXT_PROOF_SOURCES})
add_library(ppfxt::proof ALIAS ppfxt_proof)
ppfxt_set_warnings(ppfxt_proof)
target_link_libraries(ppfxt_proof PUBLIC ppfxt::engine ppfxt::lemmas ppfxt::arb Boost::headers
                                         fmt::fmt)
