# The installed package (cmake --install build --prefix PREFIX):
#   PREFIX/bin/ppfxt
#   PREFIX/include/ppfxt/{ppfxt_eta.h, ppfxt/generated/eta_kernels.hpp, lemmas/, numeric/engine/, numeric/control/}
#   PREFIX/lib/libppfxt_control.a, libppfxt_engine.a
#   PREFIX/lib/cmake/ppfxt/   find_package(ppfxt [COMPONENTS kernels_c lemmas kernels engine control])
#   PREFIX/share/pkgconfig/ppfxt_eta.pc   pkg-config --cflags --libs ppfxt_eta (the C header)
# The targets put themselves in the export set ppfxtTargets where they are defined (lemmas/,
# symbolic/, numeric/*/CMakeLists.txt).
include(CMakePackageConfigHelpers)

set(PPFXT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ppfxt)
install(EXPORT ppfxtTargets NAMESPACE ppfxt:: DESTINATION ${PPFXT_INSTALL_CMAKEDIR}
        FILE ppfxtTargets.cmake)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ppfxtConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/ppfxtConfig.cmake
                              INSTALL_DESTINATION ${PPFXT_INSTALL_CMAKEDIR})
# Before 1.0 a minor version may change the interface (SemVer): only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ppfxtConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ppfxtConfig.cmake ${PROJECT_BINARY_DIR}/ppfxtConfigVersion.cmake
        DESTINATION ${PPFXT_INSTALL_CMAKEDIR})

# The pkg-config file names its prefix relative to its own folder (${pcfiledir}), so the
# package works from whatever --prefix cmake --install was given.
set(PPFXT_PKGCONFIG_DIR ${CMAKE_INSTALL_DATADIR}/pkgconfig)
file(RELATIVE_PATH PPFXT_PKGCONFIG_TO_PREFIX /prefix/${PPFXT_PKGCONFIG_DIR} /prefix)
string(REGEX REPLACE "/$" "" PPFXT_PKGCONFIG_TO_PREFIX "${PPFXT_PKGCONFIG_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/ppfxt_eta.pc.in ${PROJECT_BINARY_DIR}/ppfxt_eta.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/ppfxt_eta.pc DESTINATION ${PPFXT_PKGCONFIG_DIR})
