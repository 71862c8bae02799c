# The `tessera` program: each command a thin layer over the libraries (tessera_cli, which the
# tests call directly), and main.cpp dispatching to them.
add_library(tessera_cli STATIC
  src/bake_command.cpp
  src/cli_args.cpp
  src/compare_filters_command.cpp
  src/contact_sheet.cpp
  src/default_scene.cpp
  src/preview_command.cpp
  src/preview_gbuffer.cpp
  src/merge_command.cpp
  src/progress_reporter.cpp
  src/reference_cache.cpp
  src/render_command.cpp
  src/render_stats_json.cpp
  src/render_interrupt.cpp
  src/render_partial.cpp
  src/scene_inputs.cpp
  src/texture_codec_command.cpp
  src/texture_tx_command.cpp
  src/texture_set_command.cpp
  src/version.cpp
)
add_library(tessera::cli ALIAS tessera_cli)
set_source_files_properties(src/version.cpp PROPERTIES
  COMPILE_DEFINITIONS TESSERA_VERSION="${PROJECT_VERSION}")
target_include_directories(tessera_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tessera_cli
  PUBLIC tessera::renderer tessera::bake tessera::raster
  PRIVATE tessera_texture_compare nlohmann_json::nlohmann_json)
tessera_warnings(tessera_cli)

add_executable(tessera src/main.cpp)
target_link_libraries(tessera PRIVATE tessera_cli tessera_texture_compare)
tessera_warnings(tessera)
