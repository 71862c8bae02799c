# Google Benchmark targets for the texture filters: every filter at aspects 1, 4 and 16.
add_executable(bench_texture_filters bench_texture_filters.cpp)
target_link_libraries(bench_texture_filters PRIVATE tessera_texture_compare OpenImageIO::OpenImageIO benchmark::benchmark)
tessera_warnings(bench_texture_filters)
# Height-field tracing for parallax mapping: fetches and time per ray of each method.
add_executable(bench_parallax bench_parallax.cpp)
target_include_directories(bench_parallax PRIVATE ${CMAKE_SOURCE_DIR}/texturing/tests)
target_link_libraries(bench_parallax PRIVATE tessera::texturing benchmark::benchmark)
tessera_warnings(bench_parallax)
