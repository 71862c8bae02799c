# tessera::texturing — image textures, MIP pyramids and the texture filters (point, bilinear,
# trilinear, EWA and the thesis' EWA with weight maps). Depends only on OpenImageIO and libpng:
# never on Embree, glm, the renderer or the materials. OpenImageIO is linked only into the module
# libtessera_oiio.so, which the library opens with dlopen on the first image it reads or writes
# (src/image_io_module.cpp), so that programs touching no image file never load it.
include(GNUInstallDirs)

add_library(tessera_texturing STATIC
  src/color_space.cpp
  src/ewa_filter.cpp
  src/ewa_stochastic.cpp
  src/exr_header.cpp
  src/gif_header.cpp
  src/filter_mode.cpp
  src/footprint_ellipse.cpp
  src/footprint_lod.cpp
  src/height_field.cpp
  src/height_trace.cpp
  src/image_io.cpp
  src/image_io_module.cpp
  src/image_loader.cpp
  src/interpolating_filters.cpp
  src/map_codec.cpp
  src/map_codec_io.cpp
  src/map_codec_ycbcr.cpp
  src/map_quality.cpp
  src/mip_pyramid.cpp
  src/png_chunks.cpp
  src/png_reader.cpp
  src/sample.cpp
  src/texel_codec.cpp
  src/texel_memory.cpp
  src/texture.cpp
  src/texture_cache.cpp
  src/weight_map.cpp
  src/weight_map_cache.cpp
  src/weight_map_io.cpp
)
add_library(tessera::texturing ALIAS tessera_texturing)
set_target_properties(tessera_texturing PROPERTIES EXPORT_NAME texturing)
target_include_directories(tessera_texturing
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(tessera_texturing PUBLIC cxx_std_20)
# libpng (Debian libpng-dev) reads PNG textures without OpenImageIO (src/png_reader.cpp).
find_package(PNG REQUIRED)
target_link_libraries(tessera_texturing PUBLIC Threads::Threads PRIVATE ${CMAKE_DL_LIBS} PNG::PNG)
tessera_warnings(tessera_texturing)
# Where an installed module is looked for, relative to the program and absolute.
set_source_files_properties(src/image_io_module.cpp PROPERTIES COMPILE_DEFINITIONS
  "TESSERA_INSTALL_LIBDIR=\"${CMAKE_INSTALL_LIBDIR}\";TESSERA_INSTALL_FULL_LIBDIR=\"${CMAKE_INSTALL_FULL_LIBDIR}\"")

# The OpenImageIO module: build/lib/libtessera_oiio.so, next to the library; only its entry
# point is exported.
add_library(tessera_oiio MODULE src/oiio_module.cpp src/oiio_streaming.cpp)
target_include_directories(tessera_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tessera_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(tessera_oiio PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
tessera_warnings(tessera_oiio)
add_dependencies(tessera_texturing tessera_oiio)

include(cmake/TexturingInstall.cmake)

add_subdirectory(tools)

add_executable(tessera-texture-embed-example examples/embed.cpp)
target_link_libraries(tessera-texture-embed-example PRIVATE tessera::texturing)
tessera_warnings(tessera-texture-embed-example)

# Its tests (texturing/tests) are added by the top-level CMakeLists with every library's.
