# tessera::bake — baking a shape's surface into texture maps (docs/baking.md): UV-space
# rasterisation and padding, the map kinds, the low-/high-poly scenes, map files. Depends on the
# renderer (its shading, masks and Embree scene), so that a baked map is what rendering shows.
add_library(tessera_bake STATIC
  src/bake.cpp
  src/bake_maps.cpp
  src/bake_output.cpp
  src/bake_scene.cpp
  src/uv_raster.cpp
)
add_library(tessera::bake ALIAS tessera_bake)
target_include_directories(tessera_bake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tessera_bake PUBLIC tessera::renderer PRIVATE TBB::tbb)
tessera_warnings(tessera_bake)
