# ppfxt_add_test_suite(name DIR dir LIBS libs...): one GoogleTest executable per tests/ subfolder,
# made of every *_test.cpp in it (the files mirror the sources: numeric/x.cpp <-> x_test.cpp).
function(ppfxt_add_test_suite name)
  cmake_parse_arguments(ARG "" "DIR;EXCLUDE" "LIBS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${ARG_DIR}/*_test.cpp)
  if(ARG_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "${ARG_EXCLUDE}")
  endif()
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  ppfxt_set_warnings(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE PPFXT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             PPFXT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()
