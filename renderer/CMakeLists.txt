# The renderer: scene loading, Embree, camera, integrator, film, output, CLI.
# Dependencies flow one way: renderer -> materials -> texturing.
add_subdirectory(geometry)

add_library(tessera_renderer
  scene/json_reader.cpp
  scene/scene_parser.cpp
  scene/material_parser.cpp
  scene/layer_mask.cpp
  scene/transform_parser.cpp
  scene/scene_builder.cpp
  scene/light_types.cpp
  scene/shape_types.cpp
  scene/texture_types.cpp
  render/camera.cpp
  render/distribution.cpp
  render/environment_light.cpp
  render/lights.cpp
  render/light_sampler.cpp
  render/embree_scene.cpp
  render/differentials.cpp
  render/aov.cpp
  render/shading.cpp
  render/path_integrator.cpp
  render/render_job.cpp
  io/atomic_output.cpp
  io/image_output.cpp
  cli/cli_args.cpp
  cli/progress_reporter.cpp
  cli/default_scene.cpp
  cli/render_command.cpp
  cli/compare_filters_command.cpp
  cli/reference_cache.cpp
  cli/scene_inputs.cpp
  cli/version.cpp
  cli/contact_sheet.cpp
  render/image_metrics.cpp
)
add_library(tessera::renderer ALIAS tessera_renderer)
set_source_files_properties(cli/version.cpp PROPERTIES
  COMPILE_DEFINITIONS TESSERA_VERSION="${PROJECT_VERSION}")
target_include_directories(tessera_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_renderer
  PUBLIC tessera::materials tessera::texturing tessera::geometry glm::glm nlohmann_json::nlohmann_json
  PRIVATE tessera::embree TBB::tbb OpenImageIO::OpenImageIO OpenEXR::OpenEXR Threads::Threads)
tessera_warnings(tessera_renderer)

add_executable(tessera cli/main.cpp)
target_link_libraries(tessera PRIVATE tessera_renderer tessera_texture_compare)
tessera_warnings(tessera)
