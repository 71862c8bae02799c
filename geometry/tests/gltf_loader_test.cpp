#include "tessera/geometry/gltf_loader.h"

#include "gltf_files.h"
#include "tessera/geometry/mesh_loader.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstring>

namespace tessera {
namespace {

using test::base64;
using test::ByteWriter;
using test::expectInputError;
using test::ScratchDir;
using test::substitute;

// A unit quad in XY: float positions/normals/uvs, normalised u8 RGBA colours, u16 indices.
struct QuadBuffer {
  ByteWriter w;
  size_t pos, nrm, uv, col, idx;
  explicit QuadBuffer(std::vector<uint16_t> indices = {0, 1, 2, 0, 2, 3}) {
    pos = w.put(std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    nrm = w.put(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
    uv = w.put(std::vector<float>{0, 0, 1, 0, 1, 1, 0, 1});
    col = w.put(
        std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 255, 51, 102, 153, 255});
    idx = w.put(indices);
  }
  // Substitutes the buffer's offsets and length into a JSON template.
  std::string apply(std::string json, const std::string& uri) const {
    json = substitute(json, "URI", uri);
    json = substitute(json, "LEN", std::to_string(w.bytes.size()));
    json = substitute(json, "POS", std::to_string(pos));
    json = substitute(json, "NRM", std::to_string(nrm));
    json = substitute(json, "UV", std::to_string(uv));
    json = substitute(json, "COL", std::to_string(col));
    return substitute(json, "IDX", std::to_string(idx));
  }
};

// Parent (translate 10 in x, scale 2) -> child (90 degrees about +Z) -> the quad, with a
// points primitive to skip, a material with texture and emission, and a node outside the scene.
constexpr const char* kHierarchyGltf = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0]}, {"nodes": [2]}],
  "nodes": [
    {"name": "parent", "translation": [10, 0, 0], "scale": [2, 2, 2], "children": [1]},
    {"name": "child", "rotation": [0, 0, 0.7071067811865476, 0.7071067811865476], "mesh": 0},
    {"name": "elsewhere", "mesh": 0}
  ],
  "meshes": [{"name": "quad", "primitives": [
    {"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "COLOR_0": 3},
     "indices": 4, "material": 0},
    {"attributes": {"POSITION": 0}, "mode": 0}
  ]}],
  "materials": [{"name": "paint",
    "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 1],
                             "baseColorTexture": {"index": 0}},
    "emissiveFactor": [1, 0.5, 0],
    "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}}],
  "textures": [{"source": 0}],
  "images": [{"uri": "tex/albedo%20map.png"}],
  "extensionsUsed": ["KHR_materials_emissive_strength"],
  "buffers": [{"uri": "@URI@", "byteLength": @LEN@}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": @LEN@}],
  "accessors": [
    {"bufferView": 0, "byteOffset": @POS@, "componentType": 5126, "count": 4, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 0, "byteOffset": @NRM@, "componentType": 5126, "count": 4, "type": "VEC3"},
    {"bufferView": 0, "byteOffset": @UV@, "componentType": 5126, "count": 4, "type": "VEC2"},
    {"bufferView": 0, "byteOffset": @COL@, "componentType": 5121, "normalized": true,
     "count": 4, "type": "VEC4"},
    {"bufferView": 0, "byteOffset": @IDX@, "componentType": 5123, "count": 6, "type": "SCALAR"}
  ]
})";

// Finds the vertex at `p` (within 1e-5), or -1.
int findVertex(const TriangleMesh& m, const glm::vec3& p) {
  for (size_t i = 0; i < m.positions.size(); ++i) {
    if (glm::distance(m.positions[i], p) < 1e-5f) return static_cast<int>(i);
  }
  return -1;
}

TEST(LoadGltf, DataUriHierarchyColoursAndMaterial) {
  ScratchDir dir;
  const QuadBuffer buf;
  dir.write("tex/albedo map.png", "not really a png");
  const std::string path = dir.write(
      "quad.gltf",
      buf.apply(kHierarchyGltf, "data:application/octet-stream;base64," + base64(buf.w.bytes)));
  std::vector<std::string> warnings;
  const TriangleMesh m = loadGltf(path, &warnings);

  // Only the default scene's quad: the points primitive is skipped with a warning.
  ASSERT_EQ(m.triangles.size(), 2u);
  ASSERT_EQ(m.positions.size(), 4u);
  bool warnedPoints = false;
  for (const std::string& w : warnings) warnedPoints |= w.find("mode 0") != std::string::npos;
  EXPECT_TRUE(warnedPoints);

  // world = T(10,0,0) S(2) Rz(90): (x, y, z) -> (10 - 2y, 2x, 2z).
  const int v1 = findVertex(m, {10, 2, 0});  // from (1, 0, 0)
  const int v2 = findVertex(m, {8, 2, 0});   // from (1, 1, 0)
  const int v3 = findVertex(m, {8, 0, 0});   // from (0, 1, 0)
  ASSERT_GE(v1, 0);
  ASSERT_GE(v2, 0);
  ASSERT_GE(v3, 0);
  ASSERT_GE(findVertex(m, {10, 0, 0}), 0);
  ASSERT_EQ(m.normals.size(), 4u);
  for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::distance(n, {0, 0, 1}), 0.0f, 1e-6f);
  // UVs unchanged (glTF is already top-left); u8 colours normalised, alpha dropped.
  EXPECT_EQ(m.uvs[static_cast<size_t>(v2)], glm::vec2(1, 1));
  EXPECT_EQ(m.colors[static_cast<size_t>(v1)], glm::vec3(0, 1, 0));
  EXPECT_NEAR(glm::distance(m.colors[static_cast<size_t>(v3)], {0.2f, 0.4f, 0.6f}), 0, 1e-6);

  // The winding still agrees with the normals.
  const glm::uvec3 t = m.triangles[0];
  EXPECT_GT(glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]).z,
            0.0f);

  ASSERT_EQ(m.importedMaterials.size(), 1u);
  const ImportedMaterial& mat = m.importedMaterials[0];
  EXPECT_EQ(mat.name, "paint");
  EXPECT_EQ(mat.diffuse, glm::vec3(0.5f, 0.25f, 1.0f));
  EXPECT_EQ(mat.emission, glm::vec3(4.0f, 2.0f, 0.0f));
  EXPECT_EQ(mat.baseColorMap.path, dir.file("tex/albedo map.png"));
  EXPECT_EQ(m.triangleMaterial, (std::vector<int32_t>{0, 0}));
}

// One triangle, non-indexed, from a side .bin file, instanced by a mirroring matrix node and a
// translated node.
constexpr const char* kMirrorGltf = R"({
  "asset": {"version": "2.0"},
  "scenes": [{"nodes": [0, 1]}],
  "nodes": [
    {"matrix": [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "mesh": 0},
    {"translation": [0, 0, 5], "mesh": 0}
  ],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
  "buffers": [{"uri": "tri.bin", "byteLength": @LEN@}],
  "bufferViews": [{"buffer": 0, "byteLength": @LEN@}],
  "accessors": [
    {"bufferView": 0, "byteOffset": @POS@, "componentType": 5126, "count": 3, "type": "VEC3"},
    {"bufferView": 0, "byteOffset": @NRM@, "componentType": 5126, "count": 3, "type": "VEC3"}
  ]
})";

// Loads `json` (kMirrorGltf or kTangentGltf) with its side file tri.bin: one triangle at the
// origin facing +z, and the tangents (T = +x, w = +1) when the template has a TAN accessor.
TriangleMesh loadSideBinTriangle(const ScratchDir& dir, const char* json) {
  ByteWriter w;
  const size_t pos = w.put(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  const size_t nrm = w.put(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1});
  const size_t tan = w.put(std::vector<float>{1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1});
  dir.write("tri.bin", w.str());
  std::string text = substitute(json, "LEN", std::to_string(w.bytes.size()));
  text = substitute(substitute(text, "POS", std::to_string(pos)), "NRM", std::to_string(nrm));
  return loadMesh(dir.write("tri.gltf", substitute(text, "TAN", std::to_string(tan))));
}

TEST(LoadGltf, SideBinNonIndexedMirroredInstances) {
  ScratchDir dir;
  const TriangleMesh m = loadSideBinTriangle(dir, kMirrorGltf);

  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_TRUE(m.uvs.empty());
  EXPECT_TRUE(m.colors.empty());
  EXPECT_TRUE(m.importedMaterials.empty());
  EXPECT_EQ(m.triangleMaterial, (std::vector<int32_t>{-1, -1}));
  EXPECT_GE(findVertex(m, {-1, 0, 0}), 0);
  EXPECT_GE(findVertex(m, {1, 0, 5}), 0);
  // Both instances: geometric normal (from the winding) agrees with the shading normal.
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 ng =
        glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
    for (int k = 0; k < 3; ++k) EXPECT_GT(glm::dot(ng, m.normals[t[k]]), 0.0f);
  }
}

// TANGENT (with NORMAL): read with its sign, transformed with the node, its sign flipped by a
// mirroring node, so that w cross(N, T) is always the node-transformed bitangent.
constexpr const char* kTangentGltf = R"({
  "asset": {"version": "2.0"},
  "scenes": [{"nodes": [0, 1]}],
  "nodes": [
    {"matrix": [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "mesh": 0},
    {"rotation": [0, 0, 0.7071067811865476, 0.7071067811865476], "translation": [0, 0, 5],
     "mesh": 0}
  ],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TANGENT": 2}}]}],
  "buffers": [{"uri": "tri.bin", "byteLength": @LEN@}],
  "bufferViews": [{"buffer": 0, "byteLength": @LEN@}],
  "accessors": [
    {"bufferView": 0, "byteOffset": @POS@, "componentType": 5126, "count": 3, "type": "VEC3"},
    {"bufferView": 0, "byteOffset": @NRM@, "componentType": 5126, "count": 3, "type": "VEC3"},
    {"bufferView": 0, "byteOffset": @TAN@, "componentType": 5126, "count": 3, "type": "VEC4"}
  ]
})";

TEST(LoadGltf, TangentsFollowTheNodeTransformAndMirroring) {
  ScratchDir dir;
  const TriangleMesh m = loadSideBinTriangle(dir, kTangentGltf);
  ASSERT_EQ(m.tangents.size(), m.positions.size());
  // Object space: T = +x, B = cross(+z, +x) = +y. The mirror (x -> -x) keeps B = +y, the
  // rotation (90 degrees about z) turns it to -x.
  const int mirrored = findVertex(m, {-1, 0, 0}), rotated = findVertex(m, {0, 1, 5});
  ASSERT_GE(mirrored, 0);
  ASSERT_GE(rotated, 0);
  const auto bitangent = [&](int v) {
    return m.tangents[v].w * glm::cross(m.normals[v], glm::vec3(m.tangents[v]));
  };
  EXPECT_LT(glm::distance(glm::vec3(m.tangents[mirrored]), glm::vec3(-1, 0, 0)), 1e-6f);
  EXPECT_EQ(m.tangents[mirrored].w, -1.0f);
  EXPECT_LT(glm::distance(bitangent(mirrored), glm::vec3(0, 1, 0)), 1e-6f);
  EXPECT_LT(glm::distance(glm::vec3(m.tangents[rotated]), glm::vec3(0, 1, 0)), 1e-6f);
  EXPECT_EQ(m.tangents[rotated].w, 1.0f);
  EXPECT_LT(glm::distance(bitangent(rotated), glm::vec3(-1, 0, 0)), 1e-6f);
}

// Builds a .glb with tinygltf's writer: a quad drawn by u32 indices, and one triangle of it
// again by u8 indices with a second material.
std::string writeGlb(const ScratchDir& dir) {
  ByteWriter w;
  const size_t pos = w.put(std::vector<float>{0, 0, 0, 2, 0, 0, 2, 0, -2, 0, 0, -2});
  const size_t idx32 = w.put(std::vector<uint32_t>{0, 1, 2, 0, 2, 3});
  const size_t idx8 = w.put(std::vector<uint8_t>{0, 2, 3});
  tinygltf::Model model;
  model.asset.version = "2.0";
  tinygltf::Buffer buffer;
  buffer.data = w.bytes;
  model.buffers.push_back(buffer);
  // One view per accessor (index views must not be shared with vertex data).
  const auto addAccessor = [&](size_t offset, size_t bytes, int componentType, size_t count,
                               int type) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = bytes;
    model.bufferViews.push_back(view);
    tinygltf::Accessor acc;
    acc.bufferView = static_cast<int>(model.bufferViews.size() - 1);
    acc.componentType = componentType;
    acc.count = count;
    acc.type = type;
    model.accessors.push_back(acc);
    return static_cast<int>(model.accessors.size() - 1);
  };
  const int posAcc = addAccessor(pos, 48, TINYGLTF_COMPONENT_TYPE_FLOAT, 4, TINYGLTF_TYPE_VEC3);
  model.accessors.back().minValues = {0, 0, -2};
  model.accessors.back().maxValues = {2, 0, 0};
  const int i32 =
      addAccessor(idx32, 24, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, 6, TINYGLTF_TYPE_SCALAR);
  const int i8 =
      addAccessor(idx8, 3, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, 3, TINYGLTF_TYPE_SCALAR);
  tinygltf::Mesh mesh;
  for (const auto& [indices, material] : {std::pair{i32, 0}, std::pair{i8, 1}}) {
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = posAcc;
    prim.indices = indices;
    prim.material = material;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    mesh.primitives.push_back(prim);
  }
  model.meshes.push_back(mesh);
  for (const char* name : {"floor", "glow"}) {
    tinygltf::Material mat;
    mat.name = name;
    mat.pbrMetallicRoughness.baseColorFactor = {0.1, 0.2, 0.3, 1.0};
    mat.emissiveFactor = {0, name[0] == 'g' ? 1.0 : 0.0, 0};
    model.materials.push_back(mat);
  }
  tinygltf::Node node;
  node.mesh = 0;
  node.translation = {0, 1, 0};
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  const std::string path = dir.file("floor.glb");
  tinygltf::TinyGLTF writer;
  EXPECT_TRUE(writer.WriteGltfSceneToFile(&model, path, false, true, false, true));
  return path;
}

TEST(LoadGltf, BinaryGlbWithU32AndU8Indices) {
  ScratchDir dir;
  const std::string path = writeGlb(dir);
  const TriangleMesh m = loadGltf(path);
  ASSERT_EQ(m.triangles.size(), 3u);
  ASSERT_EQ(m.positions.size(), 8u);  // the two primitives each bring their vertices
  EXPECT_GE(findVertex(m, {2, 1, -2}), 0);
  EXPECT_TRUE(m.normals.empty());
  EXPECT_EQ(m.triangleMaterial, (std::vector<int32_t>{0, 0, 1}));
  ASSERT_EQ(m.importedMaterials.size(), 2u);
  EXPECT_EQ(m.importedMaterials[1].name, "glow");
  EXPECT_EQ(m.importedMaterials[1].emission, glm::vec3(0, 1, 0));
  EXPECT_NEAR(glm::distance(m.importedMaterials[0].diffuse, {0.1f, 0.2f, 0.3f}), 0, 1e-6);
  // Winding (0, 2 at -z, ...) seen from +Y is counter-clockwise: geometric normal +Y.
  const glm::uvec3 t = m.triangles[0];
  EXPECT_GT(glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]).y,
            0.0f);
}

// Sparse accessor moving vertex 2, normalised u16 RGB colours, an embedded (data URI) image.
constexpr const char* kSparseGltf = R"({
  "asset": {"version": "2.0"},
  "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1}, "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
  "textures": [{"source": 0}],
  "images": [{"uri": "data:image/png;base64,AAAA"}],
  "buffers": [{"uri": "@URI@", "byteLength": @LEN@}],
  "bufferViews": [{"buffer": 0, "byteLength": @LEN@}],
  "accessors": [
    {"bufferView": 0, "byteOffset": @POS@, "componentType": 5126, "count": 3, "type": "VEC3",
     "sparse": {"count": 1,
                "indices": {"bufferView": 0, "byteOffset": @SI@, "componentType": 5125},
                "values": {"bufferView": 0, "byteOffset": @SV@}}},
    {"bufferView": 0, "byteOffset": @COL@, "componentType": 5123, "normalized": true,
     "count": 3, "type": "VEC3"}
  ]
})";

TEST(LoadGltf, SparsePositionsU16ColoursAndEmbeddedImage) {
  ScratchDir dir;
  ByteWriter w;
  const size_t pos = w.put(std::vector<float>{0, 0, 0, 1, 0, 0, 5, 5, 5});
  const size_t si = w.put(std::vector<uint32_t>{2});
  const size_t sv = w.put(std::vector<float>{0, 1, 0});
  const size_t col = w.put(std::vector<uint16_t>{65535, 0, 0, 0, 65535, 0, 0, 0, 65535});
  std::string json = kSparseGltf;
  for (const auto& [key, value] : {std::pair<std::string, size_t>{"POS", pos},
                                   {"SI", si},
                                   {"SV", sv},
                                   {"COL", col},
                                   {"LEN", w.bytes.size()}}) {
    json = substitute(json, key, std::to_string(value));
  }
  json = substitute(json, "URI", "data:application/octet-stream;base64," + base64(w.bytes));
  std::vector<std::string> warnings;
  const TriangleMesh m = loadGltf(dir.write("sparse.gltf", json), &warnings);
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(m.colors[1], glm::vec3(0, 1, 0));
  ASSERT_EQ(m.importedMaterials.size(), 1u);
  // The data URI's image keeps its (here undecodable) bytes; the texturing library decodes.
  const ImportedTexture& map = m.importedMaterials[0].baseColorMap;
  ASSERT_NE(map.bytes, nullptr);
  EXPECT_EQ(*map.bytes, (std::vector<unsigned char>{0, 0, 0}));
  EXPECT_TRUE(map.path.empty());
  EXPECT_EQ(map.name, dir.file("sparse.gltf") + "#image0");
  EXPECT_EQ(m.importedMaterials[0].diffuse, glm::vec3(1.0f));  // glTF's default base colour
  EXPECT_TRUE(m.importedMaterials[0].principled);
}

TEST(LoadGltf, Errors) {
  ScratchDir dir;
  const std::string missing = dir.file("absent.gltf");
  expectInputError([&] { loadGltf(missing); }, {missing, "not found"});

  const std::string garbage = dir.write("garbage.gltf", "{ this is not json");
  expectInputError([&] { loadGltf(garbage); }, {garbage, "cannot parse glTF"});

  // Index 7 on a 4-vertex primitive.
  const QuadBuffer bad({0, 1, 2, 0, 2, 7});
  const std::string uri = "data:application/octet-stream;base64," + base64(bad.w.bytes);
  const std::string range = dir.write("range.gltf", bad.apply(kHierarchyGltf, uri));
  expectInputError([&] { loadGltf(range); },
                   {range, "index 5 is 7 but the primitive has 4 vertices"});

  // Side buffer missing.
  const QuadBuffer good;
  const std::string nobin = dir.write("nobin.gltf", good.apply(kHierarchyGltf, "gone.bin"));
  expectInputError([&] { loadGltf(nobin); }, {nobin, "cannot parse glTF"});

  // Only a points primitive.
  std::string points = good.apply(kHierarchyGltf, uri);
  const size_t first = points.find("\"indices\": 4, \"material\": 0}");
  points.replace(first, std::strlen("\"indices\": 4, \"material\": 0}"), "\"mode\": 0}");
  const std::string pointsPath = dir.write("points.gltf", points);
  expectInputError([&] { loadGltf(pointsPath); }, {pointsPath, "no triangle primitives"});

  // Accessor reading past the end of its buffer view.
  std::string overrun = good.apply(kHierarchyGltf, uri);
  const size_t count = overrun.find("\"count\": 6");
  overrun.replace(count, std::strlen("\"count\": 6"), "\"count\": 600");
  const std::string overrunPath = dir.write("overrun.gltf", overrun);
  expectInputError([&] { loadGltf(overrunPath); }, {overrunPath});
}

}  // namespace
}  // namespace tessera
