# tessera::renderer — scene parsing and building, the Embree scene, camera, lights, the path
# integrator, the film and image output. Embree is private: only src/render/embree_scene.cpp
# includes it.
add_library(tessera_renderer STATIC
  src/io/atomic_output.cpp
  src/io/image_output.cpp
  src/io/partial_exr.cpp
  src/io/output_file.cpp
  src/render/alpha.cpp
  src/render/aov.cpp
  src/render/camera.cpp
  src/render/differentials.cpp
  src/render/distribution.cpp
  src/render/embree_scene.cpp
  src/render/environment_light.cpp
  src/render/image_metrics.cpp
  src/render/light_sampler.cpp
  src/render/mapped_lookup.cpp
  src/render/lights.cpp
  src/render/memory_estimate.cpp
  src/render/lambert_lanes.cpp
  src/render/path_integrator.cpp
  src/render/path_packet.cpp
  src/render/first_hit_aovs.cpp
  src/render/pixel_rect.cpp
  src/render/render_job.cpp
  src/render/sampler.cpp
  src/render/layer_heights.cpp
  src/render/parallax.cpp
  src/render/normal_map_frame.cpp
  src/render/shading.cpp
  src/render/surface_hit.cpp
  src/scene/decal.cpp
  src/scene/json_reader.cpp
  src/scene/layer_mask.cpp
  src/scene/light_types.cpp
  src/scene/material_import.cpp
  src/scene/material_parser.cpp
  src/scene/gltf_scene_import.cpp
  src/scene/scene_builder.cpp
  src/scene/scene_emitters.cpp
  src/scene/scene_limits.cpp
  src/scene/environment_map.cpp
  src/scene/json_duplicate_keys.cpp
  src/scene/scene_parser.cpp
  src/scene/image_prefetch.cpp
  src/scene/parallax_heights.cpp
  src/scene/scene_textures.cpp
  src/scene/scene_texture_sets.cpp
  src/scene/shape_types.cpp
  src/scene/texture_set.cpp
  src/scene/texture_mapping.cpp
  src/scene/texture_types.cpp
  src/scene/transform_parser.cpp
  src/scene/variety.cpp
)
add_library(tessera::renderer ALIAS tessera_renderer)
# The vectorised Lambert vertex: its square roots and selects vectorise only where neither errno
# nor floating-point traps are kept (no result changes; nothing reads errno or the FP flags).
set_source_files_properties(src/render/lambert_lanes.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fno-trapping-math")
target_include_directories(tessera_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tessera_renderer
  PUBLIC tessera::core tessera::materials tessera::texturing tessera::geometry glm::glm
    nlohmann_json::nlohmann_json
  PRIVATE tessera::embree TBB::tbb OpenEXR::OpenEXR Threads::Threads)
tessera_warnings(tessera_renderer)
