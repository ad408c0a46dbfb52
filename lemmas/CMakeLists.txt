# ppfxt::lemmas: header-only templates, the paper's formulas written once.
add_library(ppfxt_lemmas INTERFACE)
add_library(ppfxt::lemmas ALIAS ppfxt_lemmas)
target_include_directories(ppfxt_lemmas INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(ppfxt_lemmas INTERFACE Boost::headers)
target_compile_features(ppfxt_lemmas INTERFACE cxx_std_20)
