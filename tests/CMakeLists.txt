# Integration tests of the renderer (unit tests of each module live beside the module).
add_library(tessera_test_support STATIC test_support.cpp)
target_link_libraries(tessera_test_support PUBLIC tessera::renderer GTest::gtest OpenEXR::OpenEXR)
target_compile_definitions(tessera_test_support PUBLIC
  TESSERA_BINARY="$<TARGET_FILE:tessera>"
  TESSERA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(tessera_test_support tessera)
tessera_warnings(tessera_test_support)

tessera_add_test(furnace_test LABELS furnace SOURCES furnace_test.cpp LIBS tessera_test_support)
tessera_add_test(convergence_test LABELS convergence SOURCES convergence_test.cpp LIBS tessera_test_support)
tessera_add_test(determinism_test LABELS determinism SOURCES determinism_test.cpp LIBS tessera_test_support)
tessera_add_test(scene_errors_test LABELS scene-errors SOURCES scene_errors_test.cpp LIBS tessera_test_support)
tessera_add_test(renderer_unit_test LABELS unit
  SOURCES exr_output_test.cpp scene_parser_test.cpp distribution_test.cpp camera_test.cpp cli_test.cpp
    shading_test.cpp lambert_vertex_test.cpp aov_test.cpp spot_light_test.cpp scene_kinds_test.cpp
  LIBS tessera_test_support)
tessera_add_test(peer_cornell_test LABELS convergence SOURCES peer_cornell_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO)

# Further integration-test folders (one per feature area), each with its own CMakeLists.txt.
foreach(_sub geometry filtering)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_sub}/CMakeLists.txt)
    add_subdirectory(${_sub})
  endif()
endforeach()
tessera_add_test(differentials_test LABELS filtering unit SOURCES differentials_test.cpp LIBS tessera_test_support)
tessera_add_test(materials_render_test LABELS furnace unit SOURCES materials_render_test.cpp LIBS tessera_test_support)
tessera_add_test(embree_packets_test LABELS unit SOURCES embree_packets_test.cpp
  LIBS tessera::renderer tessera::geometry tessera::embree)
tessera_add_test(embree_quads_test LABELS unit SOURCES embree_quads_test.cpp
  LIBS tessera::renderer tessera::geometry tessera::embree)
