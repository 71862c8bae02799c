# `tessera texture compare` (linked into the tessera CLI) and its standalone
# executable; also the footprint sets and brute-force reference shared with the tests.
add_library(tessera_texture_compare STATIC
  compare_report.cpp
  footprint_set.cpp
  oiio_filter.cpp
  reference_filter.cpp
  test_texture.cpp
  texture_compare.cpp
)
add_library(tessera::texture_compare ALIAS tessera_texture_compare)
target_include_directories(tessera_texture_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)  # image_io_module.h: the TextureSystem entries
target_link_libraries(tessera_texture_compare
  PUBLIC tessera::texturing
  PRIVATE nlohmann_json::nlohmann_json)
tessera_warnings(tessera_texture_compare)

add_executable(tessera-texture-compare main.cpp)
target_link_libraries(tessera-texture-compare PRIVATE tessera_texture_compare)
tessera_warnings(tessera-texture-compare)
