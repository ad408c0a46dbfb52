# ppfxt::symbolic: GiNaC expressions of the paper's formulas, their derivations (eta1, eta2 of
# (31)), the code generator and the ppfxt-codegen executable run at build time to write the
# kernels numeric/ includes (ppfxt::generated: ${PPFXT_GENERATED_DIR}/ppfxt/generated/
# eta_kernels.hpp and ppfxt_eta.h), and the users' model files (reading, their own grammar,
# kernels compiled at run time). Only the lemmas below it: the claims that use GiNaC are in
# numeric/claims.
file(GLOB PPFXT_SYMBOLIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PPFXT_SYMBOLIC_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ppfxt_codegen_main.cpp)
add_library(ppfxt_symbolic STATIC ${PPFXT_SYMBOLIC_SOURCES})
add_library(ppfxt::symbolic ALIAS ppfxt_symbolic)
ppfxt_set_warnings(ppfxt_symbolic)
target_link_libraries(ppfxt_symbolic PUBLIC ppfxt::lemmas PkgConfig::GINAC
                                            nlohmann_json::nlohmann_json)
# model.cpp reads model files (TOML); model_runtime.cpp loads compiled kernels (dlopen).
target_link_libraries(ppfxt_symbolic PRIVATE tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS})
# The run-time kernel cache's key covers the ppfxt version (only that file sees it).
set_source_files_properties(model_runtime.cpp PROPERTIES COMPILE_DEFINITIONS
                                                         PPFXT_VERSION="${PROJECT_VERSION}")

add_executable(ppfxt-codegen ppfxt_codegen_main.cpp)
ppfxt_set_warnings(ppfxt-codegen)
target_link_libraries(ppfxt-codegen PRIVATE ppfxt_symbolic)

set(PPFXT_GENERATED_CPP ${PPFXT_GENERATED_DIR}/ppfxt/generated/eta_kernels.hpp)
set(PPFXT_GENERATED_C ${PPFXT_GENERATED_DIR}/ppfxt_eta.h)
set(PPFXT_GENERATED_NAIVE ${PPFXT_GENERATED_DIR}/ppfxt/generated/naive_eta_kernels.hpp)
set(PPFXT_GENERATED_C ${PPFXT_GENERATED_C} PARENT_SCOPE)
add_custom_command(
  OUTPUT ${PPFXT_GENERATED_CPP} ${PPFXT_GENERATED_C} ${PPFXT_GENERATED_NAIVE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PPFXT_GENERATED_DIR}/ppfxt/generated
  COMMAND ppfxt-codegen ${PPFXT_GENERATED_CPP} ${PPFXT_GENERATED_C} ${PPFXT_GENERATED_NAIVE}
  DEPENDS ppfxt-codegen
  COMMENT "ppfxt-codegen: generating eta kernels of (31)"
  VERBATIM)
add_custom_target(ppfxt_generated_files
                  DEPENDS ${PPFXT_GENERATED_CPP} ${PPFXT_GENERATED_C} ${PPFXT_GENERATED_NAIVE})
add_library(ppfxt_generated INTERFACE)
add_library(ppfxt::generated ALIAS ppfxt_generated)
target_include_directories(ppfxt_generated INTERFACE ${PPFXT_GENERATED_DIR})
target_link_libraries(ppfxt_generated INTERFACE ppfxt::lemmas)
# The vector math of the batch kernels (ppfxt_eta_<UBF>_<PF>_n, the SIMD layer in the generated
# headers): glibc's libmvec (4-ulp functions; measured faster than SLEEF here in 11 of 12
# pairs, and within the kernels' bound: bench/README.md, tests/symbolic/codegen_batch_test.cpp),
# SLEEF's 1-ulp functions, or OFF (the batch functions loop over the scalar kernel).
set(PPFXT_ETA_SIMD "LIBMVEC" CACHE STRING "Vector math of the batch eta kernels: LIBMVEC, SLEEF or OFF")
set_property(CACHE PPFXT_ETA_SIMD PROPERTY STRINGS LIBMVEC SLEEF OFF)
if(PPFXT_ETA_SIMD STREQUAL "SLEEF")
  find_library(PPFXT_SLEEF_LIBRARY sleef REQUIRED)
  target_compile_definitions(ppfxt_generated INTERFACE PPFXT_ETA_SIMD=2)
  target_link_libraries(ppfxt_generated INTERFACE ${PPFXT_SLEEF_LIBRARY})
elseif(PPFXT_ETA_SIMD STREQUAL "LIBMVEC")
  target_compile_definitions(ppfxt_generated INTERFACE PPFXT_ETA_SIMD=1)
  target_link_libraries(ppfxt_generated INTERFACE m)
elseif(NOT PPFXT_ETA_SIMD STREQUAL "OFF")
  message(FATAL_ERROR "PPFXT_ETA_SIMD must be LIBMVEC, SLEEF or OFF, not '${PPFXT_ETA_SIMD}'")
endif()
add_dependencies(ppfxt_generated ppfxt_generated_files)

# Installed package: the generated kernels as header-only targets, installed under
# ${PPFXT_INSTALL_INCLUDEDIR} with the layout of ${PPFXT_GENERATED_DIR}:
#   ppfxt::kernels_c  ppfxt_eta.h alone (self-contained C99: <math.h> and libm)
#   ppfxt::kernels    also the C++ kernels ppfxt/generated/eta_kernels.hpp and ppfxt::lemmas
add_library(ppfxt_kernels_c INTERFACE)
add_library(ppfxt::kernels_c ALIAS ppfxt_kernels_c)
target_sources(ppfxt_kernels_c INTERFACE FILE_SET HEADERS BASE_DIRS ${PPFXT_GENERATED_DIR}
               FILES ${PPFXT_GENERATED_C})
if(UNIX AND NOT APPLE)
  target_link_libraries(ppfxt_kernels_c INTERFACE m)
endif()
add_dependencies(ppfxt_kernels_c ppfxt_generated_files)
add_library(ppfxt_kernels INTERFACE)
add_library(ppfxt::kernels ALIAS ppfxt_kernels)
target_sources(ppfxt_kernels INTERFACE FILE_SET HEADERS BASE_DIRS ${PPFXT_GENERATED_DIR}
               FILES ${PPFXT_GENERATED_CPP})
target_link_libraries(ppfxt_kernels INTERFACE ppfxt_kernels_c ppfxt::lemmas)
set_target_properties(ppfxt_kernels_c PROPERTIES EXPORT_NAME kernels_c)
set_target_properties(ppfxt_kernels PROPERTIES EXPORT_NAME kernels)
install(TARGETS ppfxt_kernels_c ppfxt_kernels EXPORT ppfxtTargets
        FILE_SET HEADERS DESTINATION ${PPFXT_INSTALL_INCLUDEDIR})
