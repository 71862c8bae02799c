# Google Benchmark targets, one folder per module. Speed is measured here, never in tests.
foreach(_sub texturing materials renderer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_sub}/CMakeLists.txt)
    add_subdirectory(${_sub})
  endif()
endforeach()
# The software rasterizer's two traversals: time per triangle and per texel (docs/raster.md).
add_executable(bench_raster bench_raster.cpp)
target_link_libraries(bench_raster PRIVATE tessera::raster benchmark::benchmark)
tessera_warnings(bench_raster)
