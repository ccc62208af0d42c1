# cmake --install: the CLI, the plug-in ABI header, the GLSL shaders the reference draws with
# (embedded in the CLI; installed for plug-in authors to read), the example plug-ins, and a CMake
# package (find_package(pcphong) -> pcphong::plugin) with a pkg-config file. cpack -G DEB packs the
# same tree as a Debian package.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS pcphong RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(PCPHONG_MANPAGE)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pcphong.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
install(FILES include/pcphong/renderer_plugin.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pcphong)
install(FILES shaders/phong.vert shaders/phong.frag shaders/phong_lighting.glsl shaders/gouraud.vert shaders/gouraud.frag DESTINATION ${CMAKE_INSTALL_DATADIR}/pcphong/shaders)
install(TARGETS flat_colour affine_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/pcphong/plugins)
install(FILES examples/flat_colour/flat_colour_plugin.c examples/flat_colour/CMakeLists.txt
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples/flat_colour)

# The package is the header alone: architecture-independent, so it lives under share/.
set(PCPHONG_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/pcphong)
install(TARGETS pcphong_plugin EXPORT pcphongTargets)
install(EXPORT pcphongTargets NAMESPACE pcphong:: DESTINATION ${PCPHONG_CMAKE_DIR})
configure_package_config_file(cmake/pcphongConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/pcphongConfig.cmake
                              INSTALL_DESTINATION ${PCPHONG_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pcphongConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pcphongConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/pcphongConfigVersion.cmake
        DESTINATION ${PCPHONG_CMAKE_DIR})
configure_file(cmake/pcphong.pc.in ${CMAKE_CURRENT_BINARY_DIR}/pcphong.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pcphong.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

set(CPACK_PACKAGE_NAME pcphong)
set(CPACK_PACKAGE_VENDOR pcphong)
set(CPACK_PACKAGE_CONTACT "pcphong maintainers <pcphong@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Perspective-correct Phong interpolation models, checked against Mesa pixel by pixel")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the libraries the CLI links, found by dpkg-shlibdeps
# Loaded at run time, so dpkg-shlibdeps cannot see them: Mesa's EGL and llvmpipe (the reference),
# and OSMesa (--backend osmesa, dlopen'ed).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libosmesa6")
include(CPack)
