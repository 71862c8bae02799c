# tessera::core — what every Tessera library but the embeddable texturing one shares:
# the InputError type and the small math header (constants, luminance, fast reciprocal
# square root, sampling warps). Header-only.
add_library(tessera_core INTERFACE)
add_library(tessera::core ALIAS tessera_core)
target_include_directories(tessera_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tessera_core INTERFACE glm::glm)
