// Normal maps on a glTF primitive without TANGENT, through the whole renderer: the tangents
// generated at load make a quad whose right half mirrors the left half's UVs shade as its
// mirror image, the map tilting each half towards its own +u and both towards image up.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "gltf_files.h"
#include "tessera/renderer/render/render_job.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using test::TempDir;

// A 4 x 4 PNG of one colour.
std::vector<unsigned char> flatPng(const TempDir& dir, unsigned char r, unsigned char g,
                                   unsigned char b) {
  std::vector<unsigned char> rgb;
  for (int i = 0; i < 16; ++i) rgb.insert(rgb.end(), {r, g, b});
  const std::string path = dir.file("normal.png");
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, OIIO::ImageSpec(4, 4, 3, OIIO::TypeDesc::UINT8)));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb.data()));
  out->close();
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A quad over [-1, 1]^2 in z = 0 facing +z, no TANGENT: u runs 0 -> 1 from x = -1 to the seam
// x = 0 and back to 0 at x = 1 (v = 0 at the top); the seam vertices are shared by both
// halves. Its material's normal map is `png`.
std::string mirroredQuadGlb(const std::string& path, const std::vector<unsigned char>& png) {
  test::ByteWriter w;
  const size_t pos =
      w.put(std::vector<float>{-1, 1, 0, 0, 1, 0, 1, 1, 0, -1, -1, 0, 0, -1, 0, 1, -1, 0});
  const size_t nrm =
      w.put(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
  const size_t uv = w.put(std::vector<float>{0, 0, 1, 0, 0, 0, 0, 1, 1, 1, 0, 1});
  const size_t idx = w.put(std::vector<uint16_t>{0, 3, 4, 0, 4, 1, 1, 4, 5, 1, 5, 2});
  const size_t image = w.put(png);
  const auto view = [](size_t offset, size_t length) {
    return R"({"buffer": 0, "byteOffset": )" + std::to_string(offset) + R"(, "byteLength": )" +
           std::to_string(length) + "}";
  };
  const std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                "indices": 3, "material": 0}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1],
                                            "metallicFactor": 0, "roughnessFactor": 1},
                   "normalTexture": {"index": 0}}],
    "textures": [{"source": 0}],
    "images": [{"bufferView": 4, "mimeType": "image/png"}],
    "buffers": [{"byteLength": )" +
                           std::to_string(w.bytes.size()) +
                           R"(}],
    "bufferViews": [)" + view(pos, 72) +
                           "," + view(nrm, 72) + "," + view(uv, 48) + "," + view(idx, 24) + "," +
                           view(image, png.size()) + R"(],
    "accessors": [
      {"bufferView": 0, "componentType": 5126, "count": 6, "type": "VEC3",
       "min": [-1, -1, 0], "max": [1, 1, 0]},
      {"bufferView": 1, "componentType": 5126, "count": 6, "type": "VEC3"},
      {"bufferView": 2, "componentType": 5126, "count": 6, "type": "VEC2"},
      {"bufferView": 3, "componentType": 5123, "count": 12, "type": "SCALAR"}]})";
  test::writeGlbFile(path, json, w.bytes);
  return path;
}

constexpr int kSize = 32;

Film renderQuad(const std::string& file) {
  const std::string json = R"({
    "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45,
               "resolution": [32, 32]},
    "render": {"spp": 8, "max_depth": 1, "seed": 5},
    "shapes": [{"type": "mesh", "file": ")" +
                           file +
                           R"("}],
    "lights": [{"type": "point", "position": [0, 0, 1.5], "intensity": [2, 2, 2]}]
  })";
  const SceneDesc desc = parseScene(parseJsonText(json, "test.json"), "test.json", "");
  RenderStats stats;
  return renderScene(buildScene(desc, tex::FilterOptions{}), stats);
}

// Tangent-space normal (0.4, 0.3, 0.866): tilted towards +u and towards image up (+v up).
TEST(GltfNormalMap, MirroredUvHalvesShadeAsMirrorImages) {
  TempDir dir;
  const std::string file = mirroredQuadGlb(dir.file("mirrored.glb"), flatPng(dir, 179, 166, 238));
  const Scene scene = buildScene(parseScene(parseJsonText(R"({"camera": {"position": [0, 0, 3],
        "look_at": [0, 0, 0]}, "shapes": [{"type": "mesh", "file": ")" +
                                                              file + R"("}]})",
                                                          "test.json"),
                                            "test.json", ""),
                                 tex::FilterOptions{});
  ASSERT_EQ(scene.shapes.at(0).mesh.tangents.size(), 8u);  // generated, seam vertices split
  const Film film = renderQuad(file);
  int compared = 0;
  for (int y = 6; y < kSize - 6; ++y) {
    for (int x = 6; x < kSize / 2 - 1; ++x) {
      const std::size_t left = film.index(x, y), right = film.index(kSize - 1 - x, y);
      const glm::vec3 nl = film.vec3(Aov::Normal, left), nr = film.vec3(Aov::Normal, right);
      EXPECT_GT(nl.x, 0.3f) << x << "," << y;   // left: +u is +x
      EXPECT_LT(nr.x, -0.3f) << x << "," << y;  // right: +u is -x
      EXPECT_GT(nl.y, 0.2f) << x << "," << y;   // both: image up is +y
      EXPECT_GT(nr.y, 0.2f) << x << "," << y;
      EXPECT_NEAR(nl.x, -nr.x, 1e-4f) << x << "," << y;
      EXPECT_NEAR(nl.y, nr.y, 1e-4f) << x << "," << y;
      const float a = test::luminance(film.beauty[left]);
      const float b = test::luminance(film.beauty[right]);
      EXPECT_NEAR(a, b, 0.03f * std::max(a, b)) << x << "," << y;
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
}

}  // namespace
}  // namespace tessera
