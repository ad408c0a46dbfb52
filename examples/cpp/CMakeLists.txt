# Builds controller_example against an installed ppfxt:
#   cmake -S examples/cpp -B build-cpp -DCMAKE_PREFIX_PATH=PREFIX
#   build-cpp/controller_example PREFIX/share/ppfxt/scenarios/sim1.toml
cmake_minimum_required(VERSION 3.25)
project(ppfxt_cpp_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(ppfxt 0.1 REQUIRED COMPONENTS control)
add_executable(controller_example controller_example.cpp)
target_compile_options(controller_example PRIVATE -Wall -Wextra -Werror)
target_link_libraries(controller_example PRIVATE ppfxt::control)
