# Integration tests of the whole renderer: statistical checks of the estimator, determinism,
# scene errors, peers, watertightness, the filter comparison and the example scenes' images.
tessera_add_test(furnace_test LABELS furnace SOURCES furnace_test.cpp LIBS tessera_test_support)
tessera_add_test(convergence_test LABELS convergence SOURCES convergence_test.cpp
  LIBS tessera_test_support)
tessera_add_test(determinism_test LABELS determinism SOURCES determinism_test.cpp
  LIBS tessera_test_support tessera::cli)
tessera_add_test(scene_errors_test LABELS scene-errors SOURCES scene_errors_test.cpp
  LIBS tessera_test_support)
tessera_add_test(hardening_parser_test LABELS scene-errors hardening SOURCES hardening_parser_test.cpp
  LIBS tessera_test_support)
tessera_add_test(hardening_memory_test LABELS scene-errors hardening
  SOURCES hardening_memory_test.cpp LIBS tessera_test_support tessera::cli
  OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
# texturing/tests/png_test_bytes.h, included by its path from the source root.
target_include_directories(hardening_memory_test PRIVATE ${PROJECT_SOURCE_DIR})
tessera_add_test(hardening_geometry_test LABELS scene-errors hardening
  SOURCES hardening_geometry_test.cpp LIBS tessera_test_support)
tessera_add_test(emitter_shadow_test LABELS convergence SOURCES emitter_shadow_test.cpp
  LIBS tessera_test_support)
tessera_add_test(peer_cornell_test LABELS convergence SOURCES peer_cornell_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO)
add_subdirectory(peer_cycles)
add_subdirectory(blender)
tessera_add_test(gltf_materials_render_test LABELS gltf SOURCES gltf_materials_render_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO)
tessera_add_test(gltf_scene_render_test LABELS gltf SOURCES gltf_scene_render_test.cpp
  LIBS tessera_test_support tessera::cli)
tessera_add_test(gltf_instancing_test LABELS gltf SOURCES gltf_instancing_test.cpp
  LIBS tessera_test_support)
tessera_add_test(gltf_extensions_render_test LABELS gltf SOURCES gltf_extensions_render_test.cpp
  LIBS tessera_test_support)
tessera_add_test(gltf_texture_maps_test LABELS gltf SOURCES gltf_texture_maps_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO)
tessera_add_test(gltf_emission_test LABELS gltf SOURCES gltf_emission_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO)
tessera_add_test(watertight_test LABELS watertight SOURCES watertight_test.cpp
  LIBS tessera::renderer tessera::geometry)
# `tessera compare-filters` on the scenes in scenes/filtering/ (docs/filtering.md).
tessera_add_test(filtering_compare_test LABELS filtering SOURCES compare_filters_test.cpp
  LIBS tessera_test_support tessera::cli)
# The example scenes' images, bit for bit, against tests/golden/image-hashes.txt: a change that
# must not alter any pixel keeps them; one that alters images on purpose re-records them
# (scripts/image-hashes.sh record build/bin/tessera) in the same commit, saying why. Skipped on
# another CPU model (the fast reciprocal square root differs in the last bits across vendors).
add_test(NAME golden_images
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/image-hashes.sh check $<TARGET_FILE:tessera>)
set_tests_properties(golden_images PROPERTIES LABELS golden SKIP_RETURN_CODE 77 TIMEOUT 300)
# The hot render loop built for AVX2 and for the baseline ISA (core/isa.h): the same images, bit
# for bit, rendered on two emulated CPUs (QEMU user mode; skipped without qemu-x86_64).
add_test(NAME isa_clones
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/isa_clones.sh $<TARGET_FILE:tessera>)
set_tests_properties(isa_clones PROPERTIES LABELS "determinism;isa" SKIP_RETURN_CODE 77
  TIMEOUT 300)
tessera_add_test(gltf_alpha_render_test LABELS gltf SOURCES gltf_alpha_render_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO)
tessera_add_test(gltf_normal_map_render_test LABELS gltf SOURCES gltf_normal_map_render_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO)
# Map codecs through the program: encode, load by "encoding", render (docs/texturing.md).
tessera_add_test(codec_render_test LABELS codec SOURCES codec_render_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO)
# Interrupting a render (SIGINT/SIGTERM) and writing output files (docs/robustness.md).
tessera_add_test(hardening_signals_test LABELS scene-errors hardening
  SOURCES hardening_signals_test.cpp
  LIBS tessera_test_support tessera::cli OpenImageIO::OpenImageIO)
tessera_add_test(hardening_output_test LABELS scene-errors hardening
  SOURCES hardening_output_test.cpp LIBS tessera_test_support)
# Render regions: bit-identical to the whole frame, EXR data/display windows, bad regions.
tessera_add_test(render_region_test LABELS determinism scene-errors SOURCES render_region_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO)
# Texture sets: recognition of real-world file names, scene "texture_set", `tessera texture-set`.
tessera_add_test(texture_set_test LABELS texture-set SOURCES texture_set_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
# Streamed textures: texture make-tx, renders through the tile cache, their memory.
tessera_add_test(streaming_render_test LABELS streaming SOURCES streaming_render_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
# Partial renders, tessera merge, checkpoints and --resume (docs/scale-out.md).
tessera_add_test(merge_test LABELS merge SOURCES merge_test.cpp
  LIBS tessera_test_support tessera::cli)
# The Slurm farm on a real single-node Slurm brought up by the test (root; skipped, exit 77,
# without slurm-wlm and munge or where the daemons cannot start).
add_test(NAME slurm_farm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_farm_test.sh
  $<TARGET_FILE:tessera>)
set_tests_properties(slurm_farm PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 300)
