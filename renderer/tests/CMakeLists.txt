# Unit tests of tessera::renderer (several render small scenes through tests/support).
tessera_add_test(renderer_unit_test LABELS unit
  SOURCES exr_output_test.cpp scene_parser_test.cpp distribution_test.cpp camera_test.cpp
    shading_test.cpp lambert_vertex_test.cpp aov_test.cpp spot_light_test.cpp spot_disk_test.cpp
    texture_transform_test.cpp
    scene_kinds_test.cpp
    sampler_test.cpp
  LIBS tessera_test_support)
tessera_add_test(parallax_render_test LABELS unit parallax
  SOURCES parallax_test.cpp layered_parallax_test.cpp
  LIBS tessera_test_support)
tessera_add_test(differentials_test LABELS filtering unit SOURCES differentials_test.cpp
  LIBS tessera_test_support)
tessera_add_test(materials_render_test LABELS furnace unit SOURCES materials_render_test.cpp
  LIBS tessera_test_support)
tessera_add_test(film_test LABELS unit SOURCES film_test.cpp LIBS tessera::renderer)
tessera_add_test(image_metrics_test LABELS filtering unit SOURCES image_metrics_test.cpp
  LIBS tessera_test_support)
# These two drive Embree directly, beside the renderer's Embree scene.
tessera_add_test(embree_packets_test LABELS unit SOURCES embree_packets_test.cpp
  LIBS tessera::renderer tessera::geometry tessera::embree)
tessera_add_test(embree_quads_test LABELS unit SOURCES embree_quads_test.cpp
  LIBS tessera::renderer tessera::geometry tessera::embree)
tessera_add_test(embree_alpha_test LABELS unit gltf SOURCES embree_alpha_test.cpp
  LIBS tessera::renderer tessera::geometry)
# Per-layer normal maps of a layered material, blended as surface gradients.
tessera_add_test(layer_normals_test LABELS unit SOURCES layer_normals_test.cpp
  LIBS tessera_test_support)
# The Variety map: seeds, per-cell bounds, zero amplitude, footprint rotation.
tessera_add_test(variety_test LABELS unit variety SOURCES variety_test.cpp
  LIBS tessera_test_support)
tessera_add_test(texture_mapping_test LABELS unit mapping SOURCES texture_mapping_test.cpp
  LIBS tessera_test_support)
tessera_add_test(decal_test LABELS unit decals SOURCES decal_test.cpp LIBS tessera_test_support)
