# Texturing tests. Label `filtering`: correctness of textures and filters (all of them); `unit`
# as well: the plain unit tests (not the accuracy sweep against the brute-force reference nor
# the `texture compare` tool runs); `parallax`: height fields and their tracing; `codec`: the map codecs; `streaming`: textures read through the tile cache; `package`: install + find_package from an outside project.
set(_tex_src ${CMAKE_CURRENT_SOURCE_DIR}/../src)

tessera_add_test(texturing_texture_test LABELS filtering unit
  SOURCES texture_test.cpp LIBS tessera::texturing)
tessera_add_test(texturing_image_loading_test LABELS filtering unit
  SOURCES image_loading_test.cpp LIBS tessera::texturing OpenImageIO::OpenImageIO)
tessera_add_test(texturing_image_io_test LABELS filtering unit
  SOURCES image_io_test.cpp LIBS tessera::texturing)
tessera_add_test(texturing_texel_storage_test LABELS filtering unit
  SOURCES texel_storage_test.cpp LIBS tessera_texture_compare OpenImageIO::OpenImageIO)
# Streamed textures through the tile cache (label `streaming` too).
tessera_add_test(texturing_texture_cache_test LABELS filtering unit streaming
  SOURCES texture_cache_test.cpp LIBS tessera::texturing OpenImageIO::OpenImageIO)
tessera_add_test(texturing_texture_memory_test LABELS filtering unit hardening
  SOURCES texture_memory_test.cpp LIBS tessera::texturing)
tessera_add_test(texturing_png_chunks_test LABELS filtering unit hardening
  SOURCES png_chunks_test.cpp LIBS tessera::texturing OpenImageIO::OpenImageIO)
find_package(PNG REQUIRED)
# The PNG reader against OpenImageIO's (label `png` too): it includes the library's src/ and
# writes its PNGs with libpng.
tessera_add_test(texturing_png_reader_test LABELS filtering unit png hardening
  SOURCES png_reader_test.cpp LIBS tessera::texturing PNG::PNG)
target_include_directories(texturing_png_reader_test PRIVATE ${_tex_src})
# The GIF header check, also called directly (it includes the library's src/).
tessera_add_test(texturing_gif_header_test LABELS filtering unit hardening
  SOURCES gif_header_test.cpp LIBS tessera::texturing OpenImageIO::OpenImageIO)
target_include_directories(texturing_gif_header_test PRIVATE ${_tex_src})
tessera_add_test(texturing_exr_header_test LABELS filtering unit hardening
  SOURCES exr_header_test.cpp LIBS tessera::texturing OpenImageIO::OpenImageIO)
tessera_add_test(texturing_filter_modes_test LABELS filtering unit
  SOURCES filter_modes_test.cpp LIBS tessera::texturing)
tessera_add_test(texturing_filter_behaviour_test LABELS filtering unit
  SOURCES filter_behaviour_test.cpp LIBS tessera::texturing)
tessera_add_test(texturing_filter_accuracy_test LABELS filtering
  SOURCES filter_accuracy_test.cpp LIBS tessera_texture_compare)
tessera_add_test(texturing_weight_map_test LABELS filtering unit
  SOURCES weight_map_test.cpp LIBS tessera::texturing OpenImageIO::OpenImageIO)
target_include_directories(texturing_weight_map_test PRIVATE ${_tex_src})
tessera_add_test(texturing_stochastic_ewa_test LABELS filtering unit convergence chi2
  SOURCES stochastic_ewa_test.cpp LIBS tessera::texturing)
target_include_directories(texturing_stochastic_ewa_test PRIVATE ${_tex_src})
tessera_add_test(texturing_height_field_test LABELS unit parallax
  SOURCES height_field_test.cpp LIBS tessera::texturing)
tessera_add_test(texturing_map_codec_test LABELS codec unit
  SOURCES map_codec_test.cpp LIBS tessera::texturing)
tessera_add_test(texturing_height_blend_test LABELS unit parallax
  SOURCES height_blend_test.cpp LIBS tessera::texturing)
tessera_add_test(texturing_compare_tool_test LABELS filtering
  SOURCES compare_tool_test.cpp
  LIBS tessera_texture_compare OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)

# A sanitized static library needs the sanitizer runtimes in the program that links it.
set(_tessera_package_link_flags "")
if(TESSERA_SANITIZE OR TESSERA_FUZZ)
  list(JOIN _tessera_sanitize_checks " " _tessera_package_link_flags)
endif()
add_test(NAME texturing_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package
    -DEMBED_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/../examples/embed.cpp
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-work
    -DBUILD_TYPE=Release
    "-DLINKER_FLAGS=${_tessera_package_link_flags}"
    -DIMAGE=${CMAKE_SOURCE_DIR}/scenes/assets/bricks_height.png
    -DINSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.cmake)
set_tests_properties(texturing_package PROPERTIES LABELS package TIMEOUT 120)
