# Unit tests of tessera::geometry (they may include its private headers in ../src).
tessera_add_test(geometry_test
  LABELS unit
  SOURCES
    gltf_loader_test.cpp
    mesh_ops_test.cpp
    obj_loader_test.cpp
    shapes_test.cpp
    validate_test.cpp
  LIBS tessera::geometry TinyGLTF::TinyGLTF)
tessera_add_test(subdivision_test LABELS unit
  SOURCES subdivision_test.cpp control_mesh_test.cpp
  LIBS tessera::geometry tessera::opensubdiv)
target_include_directories(geometry_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_include_directories(subdivision_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
