# The ppfxt command line (CLI11): one source file per subcommand (cmd_<name>.cpp), compiled into
# ppfxt_app (so tests can call them) and linked with main.cpp into build/bin/ppfxt.
file(GLOB PPFXT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PPFXT_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/mpi_main.cpp)
add_library(ppfxt_app STATIC ${PPFXT_APP_SOURCES})
add_library(ppfxt::app ALIAS ppfxt_app)
ppfxt_set_warnings(ppfxt_app)
target_link_libraries(ppfxt_app PUBLIC ppfxt::studies ppfxt::claims ppfxt::claim_files ppfxt::report
                                       ppfxt::symbolic CLI11::CLI11 fmt::fmt)
target_compile_definitions(ppfxt_app PUBLIC PPFXT_VERSION="${PROJECT_VERSION}")
add_executable(ppfxt main.cpp)
ppfxt_set_warnings(ppfxt)
target_link_libraries(ppfxt PRIVATE ppfxt::app)
install(TARGETS ppfxt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ppfxt-mpi (app/mpi_main.cpp): verify and montecarlo split across the ranks of an MPI job,
# built when an MPI implementation is found (Debian: libopenmpi-dev, openmpi-bin).
option(PPFXT_WITH_MPI "Build ppfxt-mpi when MPI is found" ON)
if(PPFXT_WITH_MPI)
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    add_executable(ppfxt-mpi mpi_main.cpp)
    ppfxt_set_warnings(ppfxt-mpi)
    target_link_libraries(ppfxt-mpi PRIVATE ppfxt::app MPI::MPI_C)
    # The C API only: mpi.h would otherwise pull in the C++ bindings (a library not linked).
    target_compile_definitions(ppfxt-mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
    install(TARGETS ppfxt-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  else()
    message(STATUS "ppfxt: no MPI found, ppfxt-mpi is not built")
  endif()
endif()
