# Unit tests of tessera::geometry (they may include its private headers in ../src).
tessera_add_test(geometry_test
  LABELS unit
  SOURCES
    gltf_loader_test.cpp
    mesh_ops_test.cpp
    mesh_tangents_test.cpp
    obj_loader_test.cpp
    polygon_triangulation_test.cpp
    shapes_test.cpp
    validate_test.cpp
  LIBS tessera::geometry TinyGLTF::TinyGLTF)
tessera_add_test(gltf_materials_test LABELS gltf unit
  SOURCES gltf_materials_test.cpp gltf_alpha_materials_test.cpp gltf_extensions_test.cpp
  LIBS tessera::geometry)
tessera_add_test(gltf_scene_parts_test LABELS gltf unit
  SOURCES gltf_scene_test.cpp
  LIBS tessera::geometry)
tessera_add_test(subdivision_test LABELS unit
  SOURCES subdivision_test.cpp control_mesh_test.cpp
  LIBS tessera::geometry tessera::opensubdiv)
target_include_directories(geometry_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src
  ${CMAKE_SOURCE_DIR}/tests/support)
target_include_directories(gltf_materials_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_include_directories(gltf_scene_parts_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_include_directories(subdivision_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
