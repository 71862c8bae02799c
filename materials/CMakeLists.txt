# tessera::materials — BSDFs, layering, masks. Depends on core only (never on Embree, the
# texturing library, geometry or the renderer).
add_library(tessera_materials
  src/bsdf.cpp
  src/lambert_lobe.cpp
  src/ggx_reflection.cpp
  src/dielectric.cpp
  src/thin_dielectric.cpp
  src/clearcoat_lobe.cpp
  src/energy_compensation.cpp
  src/normal_mapping.cpp
  src/layering.cpp
  src/ambient_occlusion.cpp
)
add_library(tessera::materials ALIAS tessera_materials)
target_include_directories(tessera_materials PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tessera_materials PUBLIC tessera::core glm::glm)
tessera_warnings(tessera_materials)

# Its tests (materials/tests) are added by the top-level CMakeLists with every library's.
