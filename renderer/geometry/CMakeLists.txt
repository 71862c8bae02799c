# tessera::geometry — triangle meshes: OBJ/glTF loaders, built-in shapes, transforms, validation.
add_library(tessera_geometry STATIC
  gltf_accessor.cpp
  gltf_loader.cpp
  load_util.cpp
  mesh_loader.cpp
  mesh_curvature.cpp
  mesh_measure.cpp
  mesh_merge.cpp
  mesh_normals.cpp
  mesh_transform.cpp
  mesh_validate.cpp
  obj_loader.cpp
  obj_numbers.cpp
  shapes.cpp
  control_mesh.cpp
  control_mesh_obj.cpp
  displacement.cpp
  subdivision.cpp
  subdivision_topology.cpp
)
add_library(tessera::geometry ALIAS tessera_geometry)
# Users include "geometry/mesh.h"; the sources also reach "core/error.h" through this root.
target_include_directories(tessera_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Debian's TinyGLTF is a prebuilt shared library (with stb_image and nlohmann_json inside):
# never define TINYGLTF_IMPLEMENTATION or the TINYGLTF_NO_* macros, which would change what the
# header declares. The imported targets add /usr/include as a plain (non-SYSTEM) directory,
# but that is the compiler's own system directory, so their headers' warnings stay silent.
target_link_libraries(tessera_geometry
  PUBLIC glm::glm tessera::texturing
  PRIVATE TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader tessera::opensubdiv)
tessera_warnings(tessera_geometry)

if(TESSERA_BUILD_TESTS)
  tessera_add_test(geometry_test
    LABELS unit
    SOURCES
      tests/gltf_loader_test.cpp
      tests/mesh_ops_test.cpp
      tests/obj_loader_test.cpp
      tests/shapes_test.cpp
      tests/validate_test.cpp
    LIBS tessera::geometry TinyGLTF::TinyGLTF)
endif()
