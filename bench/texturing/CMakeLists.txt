# Google Benchmark targets for the texture filters: every filter at aspects 1, 4 and 16.
add_executable(bench_texture_filters bench_texture_filters.cpp)
target_link_libraries(bench_texture_filters PRIVATE tessera_texture_compare OpenImageIO::OpenImageIO benchmark::benchmark)
tessera_warnings(bench_texture_filters)
