cmake_minimum_required(VERSION 3.25)
project(ppfxt VERSION 0.1.0 DESCRIPTION "Verification suite for a prescribed-performance fixed-time control paper"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(PPFXT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PPFXT_BUILD_BENCH "Build the Google Benchmark executable" ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(PpfxtWarnings)
include(PpfxtDependencies)
include(GNUInstallDirs)
# Installed headers keep the source layout (lemmas/, numeric/control/, ppfxt/generated/,
# ppfxt_eta.h) under one folder of their own, like Eigen's include/eigen3.
set(PPFXT_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/ppfxt)

# Where the build-time generated code (ppfxt-codegen output) lands; never committed.
set(PPFXT_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)

add_subdirectory(lemmas)
add_subdirectory(symbolic)
add_subdirectory(numeric)
add_subdirectory(studies)
add_subdirectory(app)
# cmake --install: the ppfxt command, the headers, ppfxt::control, the CMake package
# (find_package(ppfxt)) and the pkg-config file of ppfxt_eta.h.
include(PpfxtInstall)
# The shipped scenarios, for ppfxt simulate and the downstream examples (examples/cpp).
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ppfxt/scenarios
        FILES_MATCHING PATTERN "*.toml")
if(PPFXT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PPFXT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
