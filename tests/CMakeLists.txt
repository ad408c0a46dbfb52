ppfxt_add_test_suite(ppfxt_lemmas_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/lemmas LIBS ppfxt::lemmas ppfxt::numeric)
if(TARGET ppfxt::symbolic)
  ppfxt_add_test_suite(ppfxt_symbolic_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/symbolic
                       LIBS ppfxt::symbolic ppfxt::numeric)
endif()
ppfxt_add_test_suite(ppfxt_numeric_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/numeric LIBS ppfxt::numeric)
ppfxt_add_test_suite(ppfxt_app_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/app LIBS ppfxt::app)
if(TARGET ppfxt_app_tests)
  # The CLI tests run the real executable.
  add_dependencies(ppfxt_app_tests ppfxt)
  target_compile_definitions(ppfxt_app_tests PRIVATE PPFXT_EXE="$<TARGET_FILE:ppfxt>")
endif()
