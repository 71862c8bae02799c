# tessera::raster — a software rasterizer of triangles with perspective-correct attributes
# (docs/raster.md): triangle setup and clipping, two traversals with one coverage rule
# (scanline with a division per pixel; the thesis' constant-depth lines with a division per
# line), a framebuffer with a depth buffer, texture lookups with analytic footprints. Depends
# only on the texturing library and glm: never on Embree or the path tracer.
add_library(tessera_raster STATIC
  src/framebuffer.cpp
)
add_library(tessera::raster ALIAS tessera_raster)
target_include_directories(tessera_raster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tessera_raster PUBLIC tessera::texturing glm::glm)
tessera_warnings(tessera_raster)
