// Encoded maps through the whole program: files made by `tessera texture encode`, loaded by a
// scene's "encoding" and rendered, against the same scene with the source maps — a normal-xy
// normal map within the codec's angle bound, ORM packing bit-identical — and the commands' exit
// codes and messages on bad input.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tessera/renderer/render/aov.h"
#include "test_support.h"

namespace tessera {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using test::TempDir;

constexpr double kPi = 3.14159265358979323846;

void writePng(const std::string& path, int w, int h, int channels,
              const std::vector<unsigned char>& pixels) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, OIIO::ImageSpec(w, h, channels, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  out->close();
}

void encode(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"texture", "encode"};
  all.insert(all.end(), args.begin(), args.end());
  const test::CommandResult r = test::runTessera(all);
  ASSERT_EQ(r.exitCode, 0) << r.output;
}

// A quad seen from above, one sample per pixel, so that both renders read the same texels.
std::string quadScene(const std::string& textures, const std::string& material) {
  return R"({
    "camera": {"position": [0, 1.2, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov_y": 40,
               "resolution": [24, 24]},
    "render": {"spp": 1, "max_depth": 2, "seed": 3},
    "output": {"aovs": ["beauty", "normal", "occlusion"]},
    "textures": {)" +
         textures + R"(},
    "materials": {"m": )" +
         material + R"(},
    "shapes": [{"type": "quad", "material": "m"}],
    "lights": [{"type": "directional", "direction": [-0.3, -1, -0.2], "irradiance": 3}]
  })";
}

double angleDeg(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(static_cast<double>(glm::length(glm::cross(a, b))),
                    static_cast<double>(glm::dot(a, b))) *
         180.0 / kPi;
}

TEST(CodecRender, NormalXyRendersAsItsRgbSourceWithinTheCodecBound) {
  TempDir dir;
  // A 16 x 16 8-bit normal map of tilts up to about 50 degrees (z >= 0.64).
  std::vector<unsigned char> rgb;
  double bound = 0;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const float tx = 0.7f * std::sin(0.9f * x), ty = 0.6f * std::cos(0.7f * y + 0.3f * x);
      const glm::vec3 n = glm::normalize(glm::vec3(tx, ty, 1.0f));
      for (int c = 0; c < 3; ++c)
        rgb.push_back(static_cast<unsigned char>(std::lround((n[c] + 1.0f) * 0.5f * 255.0f)));
      // The bound of the codec test (texturing/tests/map_codec_test.cpp) for the stored normal.
      const glm::vec3 s =
          glm::normalize(glm::vec3(rgb[rgb.size() - 3], rgb[rgb.size() - 2], rgb[rgb.size() - 1]) *
                             (2.0f / 255.0f) -
                         1.0f);
      const double d = 1.0 / 255.0;
      const double dz = d * (2.0 * std::abs(s.x) + 2.0 * std::abs(s.y) + 2.0 * d) / s.z;
      bound = std::max(bound, 2.0 * std::asin(std::sqrt(2.0 * d * d + dz * dz) / 2.0));
    }
  }
  writePng(dir.file("normal.png"), 16, 16, 3, rgb);
  encode({"--codec", "normal-xy", dir.file("normal.png"), "-o", dir.file("normal-xy.png")});
  const std::string material = R"({"type": "diffuse", "base_color": 0.7, "normal_map": "n"})";
  const Film reference = test::renderJson(
      quadScene(R"("n": {"file": ")" + dir.file("normal.png") + R"(", "color_space": "linear",
               "filter": "point"})",
                material));
  const Film encoded = test::renderJson(
      quadScene(R"("n": {"file": ")" + dir.file("normal-xy.png") + R"(", "encoding": "normal-xy",
               "filter": "point"})",
                material));
  const double boundDeg = bound * 180.0 / kPi + 0.01;  // + float rounding of the frames
  double worst = 0;
  int tilted = 0;
  for (std::size_t i = 0; i < reference.beauty.size(); ++i) {
    const glm::vec3 a = reference.vec3(Aov::Normal, i), b = encoded.vec3(Aov::Normal, i);
    ASSERT_GT(glm::length(a), 0.5f) << "pixel " << i << " missed the quad";
    worst = std::max(worst, angleDeg(a, b));
    if (angleDeg(a, glm::vec3(0, 1, 0)) > 5.0) ++tilted;
  }
  EXPECT_LE(worst, boundDeg);
  EXPECT_GT(tilted, 100);  // the map really tilts the normals
}

TEST(CodecRender, OrmRendersBitIdenticalToItsThreeMaps) {
  TempDir dir;
  std::mt19937 rng(11);
  const char* names[] = {"occlusion", "roughness", "metal"};
  for (const char* name : names) {
    std::vector<unsigned char> grey(16 * 16);
    for (unsigned char& v : grey) v = static_cast<unsigned char>(rng() % 256);
    writePng(dir.file(std::string(name) + ".png"), 16, 16, 1, grey);
  }
  encode({"--codec", "orm", dir.file("occlusion.png"), dir.file("roughness.png"),
          dir.file("metal.png"), "-o", dir.file("orm.png")});
  const std::string material = R"({"type": "principled", "base_color": [0.8, 0.5, 0.3],
      "roughness": "r", "metallic": "m", "occlusion": "o"})";
  const auto texture = [&](const std::string& name, const std::string& file,
                           const std::string& extra) {
    return "\"" + name + "\": {\"file\": \"" + dir.file(file) + "\", \"color_space\": \"linear\"" +
           extra + "}";
  };
  const Film reference = test::renderJson(quadScene(texture("o", "occlusion.png", "") + "," +
                                                        texture("r", "roughness.png", "") + "," +
                                                        texture("m", "metal.png", ""),
                                                    material));
  const Film encoded = test::renderJson(quadScene(
      texture("o", "orm.png", R"(, "encoding": {"codec": "orm", "map": "occlusion"})") + "," +
          texture("r", "orm.png", R"(, "encoding": {"codec": "orm", "map": "roughness"})") + "," +
          texture("m", "orm.png", R"(, "encoding": {"codec": "orm", "map": "metal"})"),
      material));
  // The RGB texture as stored, channels picked by the material.
  const Film channels =
      test::renderJson(quadScene(texture("orm", "orm.png", R"(, "encoding": "orm")"),
                                 R"({"type": "principled", "base_color": [0.8, 0.5, 0.3],
          "roughness": {"texture": "orm", "channel": "g"},
          "metallic": {"texture": "orm", "channel": "b"},
          "occlusion": {"texture": "orm", "channel": 0}})"));
  for (std::size_t i = 0; i < reference.beauty.size(); ++i) {
    ASSERT_EQ(reference.beauty[i], encoded.beauty[i]) << "pixel " << i;
    ASSERT_EQ(reference.plane(Aov::Occlusion)[i], encoded.plane(Aov::Occlusion)[i]);
    ASSERT_EQ(reference.plane(Aov::Occlusion)[i], channels.plane(Aov::Occlusion)[i]);
    ASSERT_EQ(reference.beauty[i], channels.beauty[i]) << "pixel " << i;
  }
}

TEST(CodecRender, Pack44NibblesLoadAsTheirFourBitMaps) {
  TempDir dir;
  std::vector<unsigned char> a(8 * 8), b(8 * 8);
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = static_cast<unsigned char>(17 * (i % 16));  // 4-bit data: exact
    b[i] = static_cast<unsigned char>(17 * ((i * 5) % 16));
  }
  writePng(dir.file("a.png"), 8, 8, 1, a);
  writePng(dir.file("b.png"), 8, 8, 1, b);
  encode({"--codec", "pack44", dir.file("a.png"), dir.file("b.png"), "-o", dir.file("p.png")});
  const std::string material = R"({"type": "principled", "roughness": "r", "metallic": "m"})";
  const Film reference = test::renderJson(quadScene(R"("r": {"file": ")" + dir.file("a.png") +
                                                        R"(", "color_space": "linear"},
         "m": {"file": ")" + dir.file("b.png") + R"(", "color_space": "linear"})",
                                                    material));
  const Film packed =
      test::renderJson(quadScene(R"("r": {"file": ")" + dir.file("p.png") +
                                     R"(", "encoding": {"codec": "pack44", "nibble": "high"}},
         "m": {"file": ")" + dir.file("p.png") +
                                     R"(", "encoding": {"codec": "pack44", "nibble": "low"}})",
                                 material));
  for (std::size_t i = 0; i < reference.beauty.size(); ++i)
    ASSERT_EQ(reference.beauty[i], packed.beauty[i]) << "pixel " << i;
}

TEST(CodecRender, BadInputExitsTwoNamingIt) {
  TempDir dir;
  writePng(dir.file("grey.png"), 4, 4, 1, std::vector<unsigned char>(16, 100));
  writePng(dir.file("small.png"), 2, 2, 1, std::vector<unsigned char>(4, 100));
  const std::string grey = dir.file("grey.png"), out = dir.file("out.png");
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const Case cases[] = {
      {{"encode", grey, "-o", out}, "--codec: missing"},
      {{"encode", "--codec", "webp", grey, "-o", out}, "unknown codec 'webp'"},
      {{"encode", "--codec", "pack44", grey, "-o", out}, "takes 2 input maps, got 1"},
      {{"encode", "--codec", "pack44", grey, dir.file("small.png"), "-o", out}, "small.png: 2 x 2"},
      {{"encode", "--codec", "orm", grey, grey, dir.file("nope.png"), "-o", out}, "nope.png"},
      {{"encode", "--codec", "normal-xy", grey, "-o", out}, "needs at least 3"},
      {{"encode", "--codec", "ycbcr420", "--bits", "12", grey, "-o", out}, "--bits"},
      {{"encode", "--codec", "ycbcr420", "--matrix", "bt2020", grey, "-o", out}, "--matrix"},
      {{"encode", "--codec", "orm", grey, grey, grey, "-o", dir.file("x.jpg")}, "x.jpg"},
      {{"encode", "--codec", "orm", grey, grey, grey}, "-o: orm writes 1 file, got 0"},
      {{"encode", "--codec", "orm", "--frobnicate", grey}, "unknown option '--frobnicate'"},
      {{"decode", grey, "-o", out}, "name the codec"},
      {{"decode", "--codec", "ycbcr420", grey, "-o", out}, "TesseraCodec"},
      {{"decode", "--codec", "pack44", grey, "-o", out}, "pack44 writes 2 files, got 1"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"texture"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const test::CommandResult r = test::runTessera(args);
    EXPECT_EQ(r.exitCode, 2) << c.expected << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  }
  // A scene naming a bad encoding is exit 2 at its JSON path.
  const std::string scene =
      dir.write("scene.json", quadScene(R"("t": {"file": ")" + grey + R"(", "encoding": "pack44"})",
                                        R"({"type": "diffuse", "base_color": "t"})"));
  const test::CommandResult r = test::runTessera({"render", scene, "-o", dir.file("o.exr")});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("textures.t.encoding"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nibble"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tessera
