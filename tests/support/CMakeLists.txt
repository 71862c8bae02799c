# Helpers shared by the renderer's, the CLI's and the integration tests: render a JSON scene,
# run the tessera binary, temporary folders.
add_library(tessera_test_support STATIC test_support.cpp)
target_include_directories(tessera_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_test_support PUBLIC tessera::renderer GTest::gtest OpenEXR::OpenEXR)
target_compile_definitions(tessera_test_support PUBLIC
  TESSERA_BINARY="$<TARGET_FILE:tessera>"
  TESSERA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(tessera_test_support tessera)
tessera_warnings(tessera_test_support)
