# Builds eta_example against an installed ppfxt: either the CMake package
#   cmake -S examples/c -B build-c -DCMAKE_PREFIX_PATH=PREFIX
# or, with -DUSE_PKG_CONFIG=ON, the pkg-config file ppfxt_eta.pc
#   PKG_CONFIG_PATH=PREFIX/share/pkgconfig cmake -S examples/c -B build-c -DUSE_PKG_CONFIG=ON
# Only a C compiler is needed: the component kernels_c is ppfxt_eta.h alone.
cmake_minimum_required(VERSION 3.25)
project(ppfxt_c_example LANGUAGES C)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

option(USE_PKG_CONFIG "Find ppfxt_eta.h through pkg-config instead of find_package(ppfxt)" OFF)
add_executable(eta_example eta_example.c)
target_compile_options(eta_example PRIVATE -Wall -Wextra -Werror -pedantic)
if(USE_PKG_CONFIG)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(PPFXT_ETA REQUIRED IMPORTED_TARGET ppfxt_eta)
  target_link_libraries(eta_example PRIVATE PkgConfig::PPFXT_ETA)
else()
  find_package(ppfxt 0.1 REQUIRED COMPONENTS kernels_c)
  target_link_libraries(eta_example PRIVATE ppfxt::kernels_c)
endif()
