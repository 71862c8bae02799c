# Install rules and the CMake package config: find_package(tessera_texturing) then link
# tessera::texturing. Everything goes into the `tessera_texturing` install component.
include(CMakePackageConfigHelpers)

install(TARGETS tessera_texturing EXPORT tessera_texturingTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT tessera_texturing
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT tessera_texturing
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The OpenImageIO module next to the library; the package config adds its directory to the
# RUNPATH of programs that link the library, where the library's dlopen finds it.
install(TARGETS tessera_oiio
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT tessera_texturing)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/tessera
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT tessera_texturing)
set(TESSERA_TEXTURING_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tessera_texturing)
install(EXPORT tessera_texturingTargets NAMESPACE tessera::
  DESTINATION ${TESSERA_TEXTURING_CMAKE_DIR} COMPONENT tessera_texturing)
configure_package_config_file(
  ${CMAKE_CURRENT_SOURCE_DIR}/cmake/tessera_texturingConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tessera_texturingConfig.cmake
  INSTALL_DESTINATION ${TESSERA_TEXTURING_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_LIBDIR)
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/tessera_texturingConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/tessera_texturingConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/tessera_texturingConfigVersion.cmake
  DESTINATION ${TESSERA_TEXTURING_CMAKE_DIR} COMPONENT tessera_texturing)
