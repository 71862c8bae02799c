# Tests of tessera::bake (label bake): rasterisation and padding, and baked maps against the
# renderer's images.
tessera_add_test(bake_test LABELS bake unit SOURCES uv_raster_test.cpp bake_render_test.cpp bake_cli_test.cpp
  LIBS tessera_test_support tessera::bake OpenImageIO::OpenImageIO
    nlohmann_json::nlohmann_json)
target_compile_definitions(bake_test PRIVATE TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
