# tessera::geometry — triangle meshes: OBJ/glTF loaders, built-in shapes, transforms,
# validation, curvature; control meshes, OpenSubdiv tessellation and displacement.
add_library(tessera_geometry STATIC
  src/control_mesh.cpp
  src/control_mesh_obj.cpp
  src/displacement.cpp
  src/gltf_accessor.cpp
  src/gltf_loader.cpp
  src/gltf_materials.cpp
  src/gltf_scene.cpp
  src/load_util.cpp
  src/mesh_curvature.cpp
  src/mesh_loader.cpp
  src/mesh_measure.cpp
  src/mesh_merge.cpp
  src/mesh_normals.cpp
  src/mesh_tangents.cpp
  src/mesh_transform.cpp
  src/mesh_validate.cpp
  src/obj_loader.cpp
  src/obj_numbers.cpp
  src/polygon_triangulation.cpp
  src/shapes.cpp
  src/subdivision.cpp
  src/subdivision_budget.cpp
  src/subdivision_topology.cpp
)
add_library(tessera::geometry ALIAS tessera_geometry)
target_include_directories(tessera_geometry
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Debian's TinyGLTF is a prebuilt shared library (with stb_image and nlohmann_json inside):
# never define TINYGLTF_IMPLEMENTATION or the TINYGLTF_NO_* macros, which would change what the
# header declares. The imported targets add /usr/include as a plain (non-SYSTEM) directory,
# but that is the compiler's own system directory, so their headers' warnings stay silent.
target_link_libraries(tessera_geometry
  PUBLIC tessera::core glm::glm tessera::texturing
  PRIVATE TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader tessera::opensubdiv)
tessera_warnings(tessera_geometry)
