cmake_minimum_required(VERSION 3.22)
project(tessera VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(TESSERA_BUILD_TESTS "Build the CTest suite" ON)
option(TESSERA_BUILD_BENCH "Build Google Benchmark targets" ON)
option(TESSERA_BUILD_FUZZ "Build the fuzz targets (fuzz/): libFuzzer binaries with TESSERA_FUZZ, else corpus-replay tests" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer on everything (`make sanitize`, build-sanitize/):
# undefined behaviour aborts instead of only printing, so a finding fails its test.
option(TESSERA_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer build (`make fuzz`, build-fuzz/, clang only): the libraries get coverage
# instrumentation and both sanitizers, the fuzz targets link libFuzzer's main.
option(TESSERA_FUZZ "Build the fuzz targets as libFuzzer binaries (clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(TesseraSanitizers)
include(TesseraDependencies)
include(TesseraWarnings)

if(TESSERA_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

# The libraries, each depending only on those above it (docs/ARCHITECTURE.md), then the CLI.
add_subdirectory(texturing)  # tessera::texturing (embeddable, installable)
add_subdirectory(raster)     # tessera::raster: software rasterizer (texturing + glm only)
add_subdirectory(core)       # tessera::core: errors, shared math
add_subdirectory(materials)  # tessera::materials
add_subdirectory(geometry)   # tessera::geometry
add_subdirectory(renderer)   # tessera::renderer
add_subdirectory(bake)       # tessera::bake: texture maps baked from a shape's surface
add_subdirectory(cli)        # the `tessera` program

# Every library keeps its unit tests in its own tests/ folder; tests/ holds the integration
# tests of the whole program and the helpers they share.
if(TESSERA_BUILD_TESTS)
  add_subdirectory(tests/support)
  foreach(_lib texturing raster materials geometry renderer bake cli)
    add_subdirectory(${_lib}/tests)
  endforeach()
  add_subdirectory(tests)
endif()
if(TESSERA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TESSERA_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
