# ppfxt::lemmas: header-only templates, the paper's formulas written once. Installed with the
# package (ppfxt::lemmas) under ${PPFXT_INSTALL_INCLUDEDIR}/lemmas.
add_library(ppfxt_lemmas INTERFACE)
add_library(ppfxt::lemmas ALIAS ppfxt_lemmas)
target_include_directories(ppfxt_lemmas INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ppfxt_lemmas INTERFACE Boost::headers)
target_compile_features(ppfxt_lemmas INTERFACE cxx_std_20)
file(GLOB PPFXT_LEMMA_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
target_sources(ppfxt_lemmas INTERFACE FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}
               FILES ${PPFXT_LEMMA_HEADERS})
set_target_properties(ppfxt_lemmas PROPERTIES EXPORT_NAME lemmas)
install(TARGETS ppfxt_lemmas EXPORT ppfxtTargets
        FILE_SET HEADERS DESTINATION ${PPFXT_INSTALL_INCLUDEDIR})
