// glTF instancing through the whole renderer: a mesh that several nodes place is stored once
// (one Embree instance per node) and renders like the same file with the mesh copied per node;
// rotated, non-uniformly scaled and mirrored instances shade with the copies' normals;
// emissive shared meshes become world-space copies (area lights); --stats-json reports the
// instances and the unique and instanced triangle counts.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "gltf_files.h"
#include "tessera/geometry/gltf_loader.h"
#include "tessera/geometry/shapes.h"
#include "tessera/renderer/render/render_job.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera {
namespace {

using test::TempDir;

// The placements of the tests: a root node (scaled, translated) whose children place the mesh
// as is, rotated 45 degrees about y with a non-uniform scale, and mirrored (negative x scale)
// and tilted. `meshOf(k)` is the mesh index child k uses.
std::string nodesJson(const std::function<int(int)>& meshOf) {
  const std::string k0 = std::to_string(meshOf(0)), k1 = std::to_string(meshOf(1)),
                    k2 = std::to_string(meshOf(2));
  return R"([{"children": [1, 2, 3], "scale": [0.9, 0.9, 0.9], "translation": [0, 0.1, 0]},
    {"mesh": )" +
         k0 + R"(, "translation": [-1.25, 0, 0]},
    {"mesh": )" +
         k1 + R"(, "rotation": [0, 0.3826834, 0, 0.9238795], "scale": [0.5, 1.3, 0.8]},
    {"mesh": )" +
         k2 + R"(, "translation": [1.25, 0.1, 0], "rotation": [0.258819, 0, 0, 0.9659258],
     "scale": [-0.6, 0.7, 0.6]}])";
}

// A glTF file of a UV sphere (positions, normals, uvs, u32 indices in a data-URI buffer):
// `meshes` glTF meshes all using the sphere's accessors, placed by `nodes`, with `material`.
std::string writeSphereGltf(const TempDir& dir, const std::string& name, int meshes,
                            const std::string& nodes, const std::string& material) {
  const TriangleMesh sphere = makeSphere(16, 10);
  std::vector<float> pos, nrm, uv;
  for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
    for (int c = 0; c < 3; ++c) pos.push_back(sphere.positions[i][c]);
    for (int c = 0; c < 3; ++c) nrm.push_back(sphere.normals[i][c]);
    for (int c = 0; c < 2; ++c) uv.push_back(sphere.uvs[i][c]);
  }
  std::vector<uint32_t> idx;
  for (const glm::uvec3& t : sphere.triangles) idx.insert(idx.end(), {t.x, t.y, t.z});
  test::ByteWriter w;
  const std::size_t o[4] = {w.put(pos), w.put(nrm), w.put(uv), w.put(idx)};
  const std::size_t len[4] = {pos.size() * 4, nrm.size() * 4, uv.size() * 4, idx.size() * 4};
  std::string views;
  for (int i = 0; i < 4; ++i) {
    views += std::string(i ? "," : "") + R"({"buffer": 0, "byteOffset": )" + std::to_string(o[i]) +
             R"(, "byteLength": )" + std::to_string(len[i]) + "}";
  }
  const std::string n = std::to_string(sphere.positions.size());
  std::string meshList;
  for (int m = 0; m < meshes; ++m) {
    meshList += std::string(m ? "," : "") +
                R"({"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                    "indices": 3, "material": 0}]})";
  }
  const std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
    "nodes": )" + nodes + R"(, "meshes": [)" +
                           meshList + R"(], "materials": [)" + material +
                           R"(], "buffers": [{"uri": "data:application/octet-stream;base64,)" +
                           test::base64(w.bytes) + R"(", "byteLength": )" +
                           std::to_string(w.bytes.size()) + R"(}], "bufferViews": [)" + views +
                           R"(], "accessors": [
      {"bufferView": 0, "componentType": 5126, "count": )" +
                           n + R"(, "type": "VEC3",
       "min": [-1, -1, -1], "max": [1, 1, 1]},
      {"bufferView": 1, "componentType": 5126, "count": )" +
                           n + R"(, "type": "VEC3"},
      {"bufferView": 2, "componentType": 5126, "count": )" +
                           n + R"(, "type": "VEC2"},
      {"bufferView": 3, "componentType": 5125, "count": )" +
                           std::to_string(idx.size()) + R"(, "type": "SCALAR"}]})";
  const std::string path = dir.file(name);
  std::ofstream(path) << json;
  return path;
}

const char* kPlastic =
    R"({"pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.5, 0.3, 1], "metallicFactor": 0,
        "roughnessFactor": 0.4}})";
const char* kGlowing = R"({"emissiveFactor": [1, 1, 1]})";

// The instanced file (one mesh, three nodes) and the flattened one (three copies of the mesh).
std::string instancedFile(const TempDir& dir, const char* material = kPlastic) {
  return writeSphereGltf(dir, "instanced.gltf", 1, nodesJson([](int) { return 0; }), material);
}
std::string flattenedFile(const TempDir& dir, const char* material = kPlastic) {
  return writeSphereGltf(dir, "flattened.gltf", 3, nodesJson([](int k) { return k; }), material);
}

// The spheres in front of the camera over a floor (a world-space quad: plain and instanced
// hits share ray packets), lit by a point light that casts shadows.
std::string sceneJson(const std::string& gltf, int spp = 8, const std::string& material = "",
                      const std::string& transform = "") {
  return R"({
    "camera": {"type": "perspective", "position": [0, 1.2, 4.5], "look_at": [0, 0, 0],
               "up": [0, 1, 0], "fov_y": 40, "resolution": [48, 32]},
    "render": {"spp": )" +
         std::to_string(spp) + R"(, "max_depth": 4, "seed": 7},
    "materials": {"floor": {"base_color": 0.5},
      "worn": {"type": "layered", "layers": [{"base_color": 0.5},
               {"base_color": [0.6, 0.1, 0.1], "mask": {"type": "curvature", "scale": 0.4}}]}},
    "shapes": [{"type": "mesh", "file": ")" +
         gltf + (material.empty() ? "" : R"(", "material": ")" + material) + "\"" +
         (transform.empty() ? "" : R"(, "transform": )" + transform) + R"(},
               {"type": "quad", "material": "floor",
                "transform": {"position": [0, -0.9, 0], "scale": [8, 1, 8]}}],
    "lights": [{"type": "point", "position": [1.5, 3, 2.5], "intensity": [25, 25, 25]}]
  })";
}

Scene build(const std::string& json) {
  const SceneDesc desc = parseScene(parseJsonText(json, "test.json"), "test.json", "");
  return buildScene(desc, tex::FilterOptions{});
}

const std::size_t kSphereTriangles = makeSphere(16, 10).triangles.size();

TEST(GltfInstancing, LoaderKeepsSharedMeshesOnce) {
  TempDir dir;
  const InstancedGltf gltf = loadGltfInstanced(instancedFile(dir));
  ASSERT_EQ(gltf.prototypes.size(), 1u);
  EXPECT_EQ(gltf.prototypes[0].triangles.size(), kSphereTriangles);
  EXPECT_TRUE(gltf.flat.triangles.empty());
  ASSERT_EQ(gltf.instances.size(), 3u);
  // Node order; the root's scale and translation come first: child 0 sits at 0.9 * -1.25.
  EXPECT_NEAR(gltf.instances[0].objectToWorld[3][0], -1.125f, 1e-6f);
  EXPECT_NEAR(gltf.instances[0].objectToWorld[3][1], 0.1f, 1e-6f);
  EXPECT_LT(glm::determinant(glm::mat3(gltf.instances[2].objectToWorld)), 0.0f);  // mirrored
  EXPECT_EQ(gltf.materials.size(), 1u);
  // Three meshes placed once each: all flat, as loadGltf gives them.
  const InstancedGltf flat = loadGltfInstanced(flattenedFile(dir));
  EXPECT_TRUE(flat.prototypes.empty());
  EXPECT_TRUE(flat.instances.empty());
  const TriangleMesh copied = loadGltf(flattenedFile(dir));
  EXPECT_EQ(flat.flat.positions, copied.positions);
  EXPECT_EQ(flat.flat.triangles, copied.triangles);
  // loadGltf still copies a shared mesh per node, bit for bit as the flattened file.
  const TriangleMesh instancedCopies = loadGltf(instancedFile(dir));
  EXPECT_EQ(instancedCopies.positions, copied.positions);
  EXPECT_EQ(instancedCopies.normals, copied.normals);
  EXPECT_EQ(instancedCopies.triangles, copied.triangles);
}

TEST(GltfInstancing, MixedFileHasFlatPartAndPrototype) {
  TempDir dir;
  // Child 0 places mesh 1 (once); children 1 and 2 share mesh 0.
  const std::string path = writeSphereGltf(
      dir, "mixed.gltf", 2, nodesJson([](int k) { return k == 0 ? 1 : 0; }), kPlastic);
  const InstancedGltf gltf = loadGltfInstanced(path);
  ASSERT_EQ(gltf.prototypes.size(), 1u);
  EXPECT_EQ(gltf.instances.size(), 2u);
  EXPECT_EQ(gltf.flat.triangles.size(), kSphereTriangles);
  const Scene scene = build(sceneJson(path));
  ASSERT_EQ(scene.shapes.size(), 3u);  // flat part, prototype, floor
  EXPECT_TRUE(scene.shapes[0].instances.empty());
  EXPECT_EQ(scene.shapes[1].instances.size(), 2u);
  const SceneTriangleCounts counts = countTriangles(scene);
  EXPECT_EQ(counts.unique, 2 * kSphereTriangles + 2);
  EXPECT_EQ(counts.rendered, 3 * kSphereTriangles + 2);
}

// Mean absolute difference of two films' beauty over the mean of the second.
double relativeDifference(const Film& a, const Film& b) {
  double diff = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < a.beauty.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      diff += std::abs(double(a.beauty[i][c]) - double(b.beauty[i][c]));
      sum += std::abs(double(b.beauty[i][c]));
    }
  }
  return diff / sum;
}

TEST(GltfInstancing, SceneStoresTheMeshOnceAndRendersLikeCopies) {
  TempDir dir;
  const Scene instanced = build(sceneJson(instancedFile(dir)));
  const Scene copies = build(sceneJson(flattenedFile(dir)));
  // Memory: the instanced scene holds the sphere's triangles once, placed three times.
  ASSERT_EQ(instanced.shapes.size(), 2u);
  EXPECT_EQ(instanced.shapes[0].instances.size(), 3u);
  EXPECT_EQ(instanced.shapes[0].mesh.triangles.size(), kSphereTriangles);
  EXPECT_EQ(instanced.shapes[0].mesh.positions.size(), makeSphere(16, 10).positions.size());
  ASSERT_EQ(copies.shapes.size(), 2u);
  EXPECT_TRUE(copies.shapes[0].instances.empty());
  EXPECT_EQ(copies.shapes[0].mesh.triangles.size(), 3 * kSphereTriangles);
  const SceneTriangleCounts ci = countTriangles(instanced), cc = countTriangles(copies);
  EXPECT_EQ(ci.unique, kSphereTriangles + 2);
  EXPECT_EQ(ci.instances, 3u);
  EXPECT_EQ(ci.instanced, 3 * kSphereTriangles);
  EXPECT_EQ(ci.rendered, cc.rendered);
  EXPECT_EQ(cc.instances, 0u);
  // Same bounds: every instance's vertices are placed with transformMesh's arithmetic.
  EXPECT_EQ(instanced.boundsMin, copies.boundsMin);
  EXPECT_EQ(instanced.boundsMax, copies.boundsMax);

  // The same image up to float rounding: the placed vertices, normals and hence the shading
  // inputs are the copies' bit for bit, but Embree intersects an instance in object space (the
  // ray taken through the inverse transform), so t and the barycentrics differ in the last
  // bits, and so do the hit points and the paths from there (measured: 2.5e-7 relative; an
  // unplaced normal gives 0.15).
  RenderStats stats;
  const Film a = renderScene(instanced, stats);
  const Film b = renderScene(copies, stats);
  EXPECT_LT(relativeDifference(a, b), 1e-5);
  // Normals of the rotated, non-uniformly scaled and mirrored instances: the copies'.
  int hits = 0;
  for (std::size_t i = 0; i < a.beauty.size(); ++i) {
    const glm::vec3 na = a.vec3(Aov::Normal, i), nb = b.vec3(Aov::Normal, i);
    if (glm::length(nb) < 0.5f) continue;
    ++hits;
    EXPECT_GT(glm::dot(na, nb), 0.99999f) << "pixel " << i;
  }
  EXPECT_GT(hits, static_cast<int>(a.beauty.size()) / 2);
}

// The shape's own transform goes after the nodes': one combined matrix per instance, two
// successive transforms for the copies (rounded in between), so agreement is to float rounding.
TEST(GltfInstancing, ShapeTransformPlacesInstancesLikeCopies) {
  TempDir dir;
  const std::string transform =
      R"({"position": [0.2, -0.1, 0.3], "rotation_deg": [0, 25, 10], "scale": [1.1, 0.8, 1]})";
  const Scene instanced = build(sceneJson(instancedFile(dir), 8, "", transform));
  const Scene copies = build(sceneJson(flattenedFile(dir), 8, "", transform));
  ASSERT_EQ(instanced.shapes[0].instances.size(), 3u);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(instanced.boundsMin[c], copies.boundsMin[c], 1e-5f);
    EXPECT_NEAR(instanced.boundsMax[c], copies.boundsMax[c], 1e-5f);
  }
  RenderStats stats;
  EXPECT_LT(relativeDifference(renderScene(instanced, stats), renderScene(copies, stats)), 1e-4);
}

TEST(GltfInstancing, EmissiveSharedMeshBecomesWorldSpaceCopies) {
  TempDir dir;
  const Scene instanced = build(sceneJson(instancedFile(dir, kGlowing)));
  const Scene copies = build(sceneJson(flattenedFile(dir, kGlowing)));
  ASSERT_EQ(instanced.shapes.size(), 2u);
  EXPECT_TRUE(instanced.shapes[0].instances.empty());
  EXPECT_EQ(instanced.shapes[0].mesh.triangles.size(), 3 * kSphereTriangles);
  EXPECT_EQ(instanced.emitters.size(), copies.emitters.size());
  EXPECT_EQ(instanced.emitters.size(), 3 * kSphereTriangles);
  RenderStats stats;
  EXPECT_LT(relativeDifference(renderScene(instanced, stats), renderScene(copies, stats)), 1e-5);
}

TEST(GltfInstancing, CurvatureMaskedSharedMeshBecomesWorldSpaceCopies) {
  TempDir dir;
  const Scene scene = build(sceneJson(instancedFile(dir), 8, "worn"));
  ASSERT_EQ(scene.shapes.size(), 2u);
  EXPECT_TRUE(scene.shapes[0].instances.empty());
  EXPECT_EQ(scene.shapes[0].mesh.triangles.size(), 3 * kSphereTriangles);
  EXPECT_EQ(scene.shapes[0].curvature.size(), scene.shapes[0].mesh.positions.size());
}

TEST(GltfInstancing, StatsJsonReportsInstancesAndTriangles) {
  TempDir dir;
  const std::string scene = dir.write("scene.json", sceneJson(instancedFile(dir), 1));
  const test::CommandResult r = test::runTessera(
      {"render", scene, "-o", dir.file("out.exr"), "--stats-json", dir.file("stats.json")});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(dir.file("stats.json"));
  const nlohmann::json stats = nlohmann::json::parse(in);
  EXPECT_EQ(stats.at("instances").get<std::size_t>(), 3u);
  EXPECT_EQ(stats.at("unique_triangles").get<std::size_t>(), kSphereTriangles + 2);
  EXPECT_EQ(stats.at("instanced_triangles").get<std::size_t>(), 3 * kSphereTriangles);
  EXPECT_EQ(stats.at("triangles").get<std::size_t>(), 3 * kSphereTriangles + 2);
}

}  // namespace
}  // namespace tessera
