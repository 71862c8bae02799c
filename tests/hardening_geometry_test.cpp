// Hardening of the mesh loaders (labels scene-errors, hardening): huge or hostile OBJ and glTF
// files, built here, either load (valid but large: a 200 000-corner face, a 10 000-deep glTF
// node chain) or make `tessera render` exit 2 naming the file and line or glTF object at fault
// — within a time and address-space bound, never by hanging or exhausting memory.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gltf_files.h"
#include "tessera/core/memory_budget.h"
#include "test_support.h"

namespace tessera::test {
namespace {

// Generous for a loaded 2-core CI machine (each run takes about a second alone), far below what a
// quadratic triangulation of the 200 000-corner face would take.
constexpr RunLimits kLimits{45, 4096};

// A scene around one mesh file, seen from +z.
std::string sceneFor(const std::string& file, const std::string& shapeExtra = "") {
  return R"({"camera": {"position": [0.3, 0.3, 3], "look_at": [0.3, 0.3, 0], "resolution": [16, 16]},
    "render": {"spp": 1}, "shapes": [{"type": "mesh", "file": ")" +
         file + "\"" + shapeExtra + "}]}";
}

LimitedResult renderScene(const TempDir& dir, const std::string& scene) {
  const std::string path = dir.write("scene.json", scene);
  return runTesseraLimited({"render", path, "-o", dir.file("out.exr"), "--quiet"}, kLimits);
}

void expectError(const LimitedResult& r, const std::vector<std::string>& parts) {
  ASSERT_FALSE(r.timedOut) << r.output;
  EXPECT_EQ(r.exitCode, 2) << r.output;
  for (const std::string& part : parts) {
    EXPECT_NE(r.output.find(part), std::string::npos) << "missing '" << part << "' in\n"
                                                      << r.output;
  }
}

void expectSuccess(const LimitedResult& r) {
  ASSERT_FALSE(r.timedOut) << r.output;
  EXPECT_EQ(r.exitCode, 0) << r.output;
}

// An OBJ file with one face through `corners` points of the circle (radius 1, in z = 0),
// counter-clockwise seen from +z; every second point pulled in to `inner` for a star.
std::string circleObj(size_t corners, double inner = 1.0) {
  std::string text;
  text.reserve(corners * 40);
  char line[96];
  for (size_t i = 0; i < corners; ++i) {
    const double a = 6.283185307179586 * double(i) / double(corners);
    const double r = i % 2 == 0 ? 1.0 : inner;
    std::snprintf(line, sizeof line, "v %.9g %.9g 0\n", r * std::cos(a), r * std::sin(a));
    text += line;
  }
  text += "f";
  for (size_t i = 1; i <= corners; ++i) {
    text += ' ';
    text += std::to_string(i);
  }
  return text + "\n";
}

TEST(HardeningGeometry, ObjConvexFaceOf200000CornersRenders) {
  TempDir dir;
  dir.write("circle.obj", circleObj(200000));
  expectSuccess(renderScene(dir, sceneFor("circle.obj")));
}

TEST(HardeningGeometry, ObjLargeConcaveFaceIsRefusedWithItsLine) {
  TempDir dir;
  dir.write("star.obj", "# a star\n" + circleObj(20000, 0.5));
  expectError(renderScene(dir, sceneFor("star.obj")),
              {"star.obj:20002:", "20000 vertices", "not convex", "at most 10000"});
}

TEST(HardeningGeometry, ObjFaceOf600000ReferencesIsRefused) {
  TempDir dir;
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
  for (int i = 0; i < 600000; ++i) {
    obj += ' ';
    obj += std::to_string(i % 3 + 1);
  }
  dir.write("refs.obj", obj + "\n");
  expectError(renderScene(dir, sceneFor("refs.obj")), {"refs.obj:4:", "600000 vertices"});
}

TEST(HardeningGeometry, ObjConcaveFaceOf300CornersIsEarClipped) {
  // More than 255 corners (tinyobjloader counts corners in a byte) and not convex.
  TempDir dir;
  dir.write("star.obj", circleObj(300, 0.6));
  expectSuccess(renderScene(dir, sceneFor("star.obj")));
}

TEST(HardeningGeometry, ObjMissingMaterialLibraryIsAnErrorUnlessOverridden) {
  TempDir dir;
  dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nmtllib gone.mtl\nusemtl red\nf 1 2 3\n");
  expectError(renderScene(dir, sceneFor("tri.obj")),
              {"tri.obj:4:", "material library 'gone.mtl' not found", dir.file("gone.mtl")});
  // The scene's own material replaces the file's: the library is not needed.
  const std::string overridden = R"({"camera": {"position": [0.3, 0.3, 3],
    "look_at": [0.3, 0.3, 0], "resolution": [16, 16]}, "render": {"spp": 1},
    "materials": {"grey": {"base_color": 0.5}},
    "shapes": [{"type": "mesh", "file": "tri.obj", "material": "grey"}]})";
  expectSuccess(renderScene(dir, overridden));
}

// A glTF file with one triangle (accessor 0: its positions, in buffer 0 from a data URI);
// `@NODES@`, `@ROOTS@` and `@ACCESSORS@` (more accessors after the first) are filled in.
std::string triangleGltf(const std::string& nodes, const std::string& roots = "0",
                         const std::string& accessors = "", const std::string& bufferViews = "") {
  ByteWriter bin;
  bin.put(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  std::string json = R"({"asset": {"version": "2.0"},
    "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,@DATA@"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}@VIEWS@],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}@ACCESSORS@],
    "meshes": [{"primitives": [{"attributes": {"POSITION": @POSITION@}}]}],
    "nodes": [@NODES@], "scenes": [{"nodes": [@ROOTS@]}], "scene": 0})";
  json = substitute(json, "DATA", base64(bin.bytes));
  json = substitute(json, "VIEWS", bufferViews.empty() ? "" : ", " + bufferViews);
  json = substitute(json, "ACCESSORS", accessors.empty() ? "" : ", " + accessors);
  json = substitute(json, "POSITION", accessors.empty() ? "0" : "1");
  json = substitute(json, "NODES", nodes);
  return substitute(json, "ROOTS", roots);
}

TEST(HardeningGeometry, GltfNodeChain10000DeepRenders) {
  std::string nodes;
  for (int i = 0; i < 10000; ++i) {
    nodes += i == 0 ? "" : ", ";
    nodes += i + 1 < 10000 ? R"({"children": [)" + std::to_string(i + 1) + "]}"
                           : R"({"mesh": 0, "translation": [0, 0, 0.001]})";
  }
  TempDir dir;
  dir.write("chain.gltf", triangleGltf(nodes));
  expectSuccess(renderScene(dir, sceneFor("chain.gltf", R"(, "import_lights": true)")));
  // Rendered on its own, the file's cameras and lights are looked for along the chain too.
  const LimitedResult direct =
      runTesseraLimited({"render", dir.file("chain.gltf"), "-o", dir.file("direct.exr"), "--quiet",
                         "--spp", "1", "--resolution", "16x16"},
                        kLimits);
  expectSuccess(direct);
}

TEST(HardeningGeometry, GltfNodeCyclesAndSharedChildrenAreRefused) {
  TempDir dir;
  dir.write("cycle.gltf",
            triangleGltf(R"({"children": [1]}, {"children": [2]}, {"children": [1], "mesh": 0})"));
  expectError(renderScene(dir, sceneFor("cycle.gltf")), {"cycle.gltf", "cycle through node 1"});
  // Node 2 under both 0 and 1: doubling that at every level would be exponential.
  dir.write("shared.gltf", triangleGltf(R"({"children": [1, 2]}, {"children": [2]}, {"mesh": 0})"));
  expectError(renderScene(dir, sceneFor("shared.gltf")),
              {"shared.gltf", "node 2 is reached twice"});
}

TEST(HardeningGeometry, GltfAccessorWithoutBufferViewIsNotAllocated) {
  // 2^28 VEC4 elements claimed by a few hundred bytes, nothing behind them.
  TempDir dir;
  const std::string huge = R"({"componentType": 5126, "count": 268435456, "type": "VEC3"})";
  dir.write("zeros.gltf", triangleGltf(R"({"mesh": 0})", "0", huge));
  expectError(renderScene(dir, sceneFor("zeros.gltf")),
              {"zeros.gltf", "accessors[1]", "no buffer view"});
  // With sparse values the same count is valid glTF; its memory is counted before allocation.
  const std::string sparse = R"({"componentType": 5126, "count": 268435456, "type": "VEC3",
      "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": 5125},
                 "values": {"bufferView": 0}}})";
  const std::string more = R"(, "NORMAL": 1, "TEXCOORD_0": 2, "TEXCOORD_1": 2, "COLOR_0": 1)";
  const std::string tex = R"({"componentType": 5126, "count": 268435456, "type": "VEC2",
      "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": 5125},
                 "values": {"bufferView": 0}}})";
  std::string file = triangleGltf(R"({"mesh": 0})", "0", sparse + ", " + tex);
  file = file.replace(file.find(R"("POSITION": 1)"), 13, R"("POSITION": 1)" + more);
  dir.write("sparse.gltf", file);
  const uint64_t estimate = uint64_t{268435456} * (3 * 8 * 3 + 2 * 8 * 2 + 4 + 68 + 16);
  if (memoryLimit() >= estimate) GTEST_SKIP() << "the memory limit is larger than the estimate";
  expectError(renderScene(dir, sceneFor("sparse.gltf")),
              {"sparse.gltf", "mesh 0 primitive 0", "needs", "memory limit"});
}

TEST(HardeningGeometry, GltfAccessorAndBufferViewRangesAreChecked) {
  TempDir dir;
  const auto expectRefused = [&](const std::string& name, const std::string& accessors,
                                 const std::string& views, const std::vector<std::string>& parts) {
    dir.write(name, triangleGltf(R"({"mesh": 0})", "0", accessors, views));
    std::vector<std::string> all = {name};
    all.insert(all.end(), parts.begin(), parts.end());
    expectError(renderScene(dir, sceneFor(name)), all);
  };
  // More elements than the view holds.
  expectRefused("count.gltf",
                R"({"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"})", "",
                {"accessors[1]", "extend past the end of bufferViews[0]"});
  // A view past the end of its buffer.
  expectRefused("view.gltf",
                R"({"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"})",
                R"({"buffer": 0, "byteOffset": 12, "byteLength": 36})",
                {"accessors[1]", "bufferViews[1]", "past the end of buffers[0]"});
  // A stride that walks past the view.
  expectRefused(
      "stride.gltf", R"({"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"})",
      R"({"buffer": 0, "byteLength": 36, "byteStride": 16})", {"accessors[1]", "bufferViews[1]"});
  // Sparse: more substitutions than elements, an index past the end.
  expectRefused("sparse_count.gltf", R"({"bufferView": 0, "componentType": 5126, "count": 3,
      "type": "VEC3", "sparse": {"count": 4, "indices": {"bufferView": 0, "componentType": 5125},
      "values": {"bufferView": 0}}})",
                "", {"accessors[1]", "sparse.count 4"});
  expectRefused("sparse_index.gltf", R"({"bufferView": 0, "componentType": 5126, "count": 3,
      "type": "VEC3", "sparse": {"count": 1, "values": {"bufferView": 0},
      "indices": {"bufferView": 0, "byteOffset": 12, "componentType": 5125}}})",
                "", {"accessors[1]", "sparse index 0 is 1065353216"});
}

TEST(HardeningGeometry, GltfIndicesOutOfRangeAreRefused) {
  TempDir dir;
  ByteWriter bin;
  bin.put(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  bin.put(std::vector<uint32_t>{0, 1, 7});
  std::string json = R"({"asset": {"version": "2.0"},
    "buffers": [{"byteLength": 48, "uri": "data:application/octet-stream;base64,@DATA@"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})";
  dir.write("index.gltf", substitute(json, "DATA", base64(bin.bytes)));
  expectError(renderScene(dir, sceneFor("index.gltf")),
              {"index.gltf", "index 2 is 7 but the primitive has 3 vertices"});
}

TEST(HardeningGeometry, SubdividedControlFacesAreBounded) {
  // OpenSubdiv's limit surface of one 2000-sided face would take minutes and gigabytes.
  TempDir dir;
  dir.write("disk.obj", circleObj(2000));
  expectError(renderScene(dir, sceneFor("disk.obj", R"(, "subdivision": {"level": 1})")),
              {"shapes[0].subdivision: control face 0 has 2000 vertices", "at most 256"});
  dir.write("disk.obj", circleObj(256));
  expectSuccess(renderScene(dir, sceneFor("disk.obj", R"(, "subdivision": {"level": 1})")));
}

TEST(HardeningGeometry, GltfImageBufferViewPastItsBufferIsRefused) {
  // tinygltf hands the loader an embedded image's bytes without checking the view's length.
  TempDir dir;
  ByteWriter bin;
  bin.put(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0});
  const std::string json = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 40}],
    "bufferViews": [{"buffer": 0, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 36, "byteLength": 1000000000}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
    "images": [{"bufferView": 1, "mimeType": "image/png"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})";
  writeGlbFile(dir.file("image.glb"), json, bin.bytes);
  expectError(renderScene(dir, sceneFor("image.glb")),
              {"image.glb", "images[0]", "bufferViews[1]", "past the end of buffers[0]"});
}

TEST(HardeningGeometry, SubdivisionMemoryIsCheckedBeforeTessellation) {
  // 400 quads at level 12 with a raised triangle budget: 2e9 triangles would need far more than
  // the memory limit.
  std::string obj;
  for (int y = 0; y <= 20; ++y) {
    for (int x = 0; x <= 20; ++x)
      obj += "v " + std::to_string(x) + " " + std::to_string(y) + " 0\n";
  }
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x) {
      const int v = y * 21 + x + 1;
      obj += "f " + std::to_string(v) + " " + std::to_string(v + 1) + " " + std::to_string(v + 22) +
             " " + std::to_string(v + 21) + "\n";
    }
  }
  TempDir dir;
  dir.write("grid.obj", obj);
  const uint64_t estimate = uint64_t{2'000'000'000} * 16;
  if (memoryLimit() >= estimate) GTEST_SKIP() << "the memory limit is larger than the estimate";
  expectError(renderScene(dir, sceneFor("grid.obj", R"(, "subdivision": {"level": 12,
      "triangle_budget": 2000000000})")),
              {"shapes[0].subdivision: the tessellation", "needs", "memory limit"});
}

}  // namespace
}  // namespace tessera::test
