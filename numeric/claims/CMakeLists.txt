# ppfxt::claims: every claim of the paper, registered by all_claims.cpp. The sampled and
# certified claims (lemmas, remarks, the performance and barrier functions, Theorem 1 and its
# proof, Section IV) and the symbolic identity claims proven with GiNaC (identities*.cpp), with
# the model files' axioms (model_axioms.cpp over the trees of model_trees.cpp).
file(GLOB PPFXT_CLAIMS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ppfxt_claims STATIC ${PPFXT_CLAIMS_SOURCES})
add_library(ppfxt::claims ALIAS ppfxt_claims)
ppfxt_set_warnings(ppfxt_claims)
target_link_libraries(ppfxt_claims PUBLIC ppfxt::proof ppfxt::control ppfxt::engine ppfxt::symbolic
                                          nlohmann_json::nlohmann_json fmt::fmt)
