// Baked maps against the renderer (label bake): AO on a plane under a box against the analytic
// form factor; a flattened layered material's albedo, re-rendered as one textured layer,
// against the layered material's albedo AOV; a normal map baked from a displaced high-poly,
// applied to the low-poly, against the high-poly's normal AOV; the same maps for 1 and 2
// threads. Maps are small (32..128 texels) to keep the suite fast.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "tessera/bake/bake.h"
#include "tessera/bake/bake_output.h"
#include "tessera/bake/bake_scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_images.h"
#include "test_support.h"

namespace tessera::bake {
namespace {

using test::TempDir;

BakeResult bakeFile(const std::string& scenePath, int shape, std::vector<BakeMapKind> maps,
                    const BakeSettings& settings, int from = -1) {
  const SceneDesc desc = parseSceneFile(scenePath);
  BakeScenes scenes = buildBakeScenes(desc, shape, from, tex::FilterOptions{});
  BakeRequest r;
  r.scene = &scenes.scene;
  r.shape = scenes.shape;
  r.objectToWorld = scenes.objectToWorld;
  r.highPoly.scene = scenes.highPoly.get();
  r.maps = std::move(maps);
  r.settings = settings;
  return bakeShape(r);
}

Film renderFile(const std::string& path) {
  const Scene scene = buildScene(parseSceneFile(path), tex::FilterOptions{});
  RenderStats stats;
  return renderScene(scene, stats);
}

// Form factor from a point to a parallel rectangle a x b whose corner is at height c straight
// above it (Howell, "A Catalog of Radiation Heat Transfer Configuration Factors", B-3).
double cornerFormFactor(double a, double b, double c) {
  const double A = a / c, B = b / c;
  const double sa = std::sqrt(1.0 + A * A), sb = std::sqrt(1.0 + B * B);
  return (A / sa * std::atan(B / sa) + B / sb * std::atan(A / sb)) / (2.0 * M_PI);
}

// The unoccluded cosine-weighted fraction at (x, z) on the ground below a box whose bottom
// face is [-w, w]^2 at height c (|x|, |z| < w: every ray that misses the bottom face escapes).
double analyticAo(double x, double z, double w, double c) {
  double f = 0.0;
  for (double a : {w - x, w + x})
    for (double b : {w - z, w + z}) f += cornerFormFactor(a, b, c);
  return 1.0 - f;
}

TEST(BakeAo, APlaneUnderABoxMatchesTheFormFactorWithinFourStandardErrors) {
  TempDir dir;
  // Ground [-2, 2]^2 (u = (x + 2) / 4, v = (z + 2) / 4); a box [-0.5, 0.5]^2 x [0.5, 1].
  const std::string scene = dir.write("ao.json", R"({
    "camera": {"position": [0, 3, 4], "look_at": [0, 0, 0]},
    "shapes": [
      {"type": "quad", "transform": {"scale": 4}},
      {"type": "box", "transform": {"position": [0, 0.75, 0], "scale": [1, 0.5, 1]}}
    ]})");
  BakeSettings s;
  s.resolution = 32;
  s.aoRays = 64;
  s.aoRadius = 1000.0f;
  s.seed = 5;
  const BakeResult r = bakeFile(scene, 0, {BakeMapKind::Ao}, s);
  const std::vector<float>& ao = r.maps[0].texels;
  double sumDiff = 0.0, variance = 0.0;
  int texels = 0;
  for (int y = 0; y < s.resolution; ++y) {
    for (int x = 0; x < s.resolution; ++x) {
      const double px = 4.0 * (x + 0.5) / s.resolution - 2.0,
                   pz = 4.0 * (y + 0.5) / s.resolution - 2.0;
      if (std::abs(px) > 0.45 || std::abs(pz) > 0.45) continue;
      const double p = analyticAo(px, pz, 0.5, 0.5);
      sumDiff += ao[y * s.resolution + x] - p;
      variance += p * (1.0 - p) / s.aoRays;  // a mean of aoRays Bernoulli(p) rays
      ++texels;
    }
  }
  ASSERT_GT(texels, 30);
  const double meanDiff = sumDiff / texels, standardError = std::sqrt(variance) / texels;
  EXPECT_LT(std::abs(meanDiff), 4.0 * standardError)
      << "mean AO error " << meanDiff << " over " << texels << " texels";
  // Far from the box the ground is open (the rays that could reach the box are few).
  EXPECT_GT(ao[1 * s.resolution + 1], 0.9f);
}

TEST(BakeAo, TheMapDoesNotDependOnTheThreadCount) {
  TempDir dir;
  const std::string scene = dir.write("ao.json", R"({
    "shapes": [
      {"type": "quad", "transform": {"scale": 4}},
      {"type": "box", "transform": {"position": [0, 0.75, 0]}}
    ]})");
  BakeSettings s;
  s.resolution = 48;
  s.aoRays = 8;
  s.threads = 1;
  const BakeResult one = bakeFile(scene, 0, {BakeMapKind::Ao, BakeMapKind::Albedo}, s);
  s.threads = 2;
  const BakeResult two = bakeFile(scene, 0, {BakeMapKind::Ao, BakeMapKind::Albedo}, s);
  EXPECT_EQ(one.maps[0].texels, two.maps[0].texels);
  EXPECT_EQ(one.maps[1].texels, two.maps[1].texels);
}

// A quad facing the camera (+Z) filling the frame, with `material`; textures from `textures`.
std::string facingQuadScene(const std::string& textures, const std::string& material,
                            const std::string& shape = R"("type": "quad")") {
  return R"({
    "camera": {"position": [0, 0, 2.5], "look_at": [0, 0, 0], "fov_y": 30, "resolution": [48, 48]},
    "render": {"spp": 4, "seed": 1},
    "output": {"aovs": ["albedo", "normal"]},
    "textures": {)" +
         textures + R"(},
    "materials": {"m": )" +
         material + R"(},
    "shapes": [{)" +
         shape + R"(, "material": "m",
                "transform": {"rotation_deg": [90, 0, 0], "scale": 2}}],
    "lights": [{"type": "directional", "direction": [0, 0, -1], "irradiance": 1}]})";
}

// Largest and mean absolute difference of two films' `aov` channels.
void compareAov(const Film& a, const Film& b, Aov aov, double& maxDiff, double& meanDiff) {
  maxDiff = meanDiff = 0.0;
  for (int c = 0; c < 3; ++c) {
    const auto pa = a.plane(aov, c), pb = b.plane(aov, c);
    for (std::size_t i = 0; i < pa.size(); ++i) {
      const double d = std::abs(pa[i] - pb[i]);
      maxDiff = std::max(maxDiff, d);
      meanDiff += d / (3.0 * pa.size());
    }
  }
}

TEST(BakeAlbedo, AFlattenedLayerStackRendersAsTheLayeredMaterial) {
  TempDir dir;
  // A smooth texture: r and g ramps, b a slow wave.
  const std::vector<unsigned char> png = test::makePng(dir, 32, [](int x, int y) {
    const double b = 0.5 + 0.4 * std::sin(0.2 * (x + y));
    return std::array<unsigned char, 3>{static_cast<unsigned char>(8 * x),
                                        static_cast<unsigned char>(8 * y),
                                        static_cast<unsigned char>(255 * b)};
  });
  std::ofstream(dir.file("smooth.png"), std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  const std::string smooth = R"("smooth": {"file": "smooth.png", "color_space": "linear"})";
  const std::string layered = R"({"type": "layered", "layers": [
      {"type": "principled", "base_color": "smooth", "roughness": 0.6},
      {"type": "diffuse", "base_color": [0.8, 0.2, 0.1],
       "mask": {"type": "texture", "texture": "smooth", "channel": "r", "contrast": 1.5}},
      {"type": "principled", "base_color": [0.1, 0.5, 0.9],
       "mask": {"type": "texture", "texture": "smooth", "channel": "g", "threshold": 0.5,
                "softness": 0.4}}]})";
  const std::string original = dir.write("layered.json", facingQuadScene(smooth, layered));
  BakeSettings s;
  s.resolution = 128;
  const BakeResult r = bakeFile(original, 0, {BakeMapKind::Albedo}, s);
  writeBakedMap(dir.file("albedo.exr"), r.maps[0], r.resolution, MapFileFormat::Exr);
  const std::string flat = dir.write(
      "flat.json", facingQuadScene(R"("baked": {"file": "albedo.exr", "color_space": "linear"})",
                                   R"({"base_color": "baked"})"));
  double maxDiff = 0.0, meanDiff = 0.0;
  compareAov(renderFile(original), renderFile(flat), Aov::Albedo, maxDiff, meanDiff);
  // The two differ only by the bilinear interpolation of the 128^2 bake (and the filters'
  // footprints) of a smooth function.
  EXPECT_LT(maxDiff, 0.02);
  EXPECT_LT(meanDiff, 0.003);
}

// Angle in degrees between two films' normal AOVs at each pixel.
// The mean and the 95th percentile of per-pixel angles.
struct AngleSummary {
  double mean = 0.0, p95 = 0.0;
};
AngleSummary summarize(std::vector<double> angles) {
  std::sort(angles.begin(), angles.end());
  AngleSummary s;
  for (double a : angles) s.mean += a / angles.size();
  s.p95 = angles[angles.size() * 95 / 100];
  return s;
}

std::vector<double> normalAngles(const Film& a, const Film& b) {
  std::vector<double> angles;
  for (std::size_t i = 0; i < a.beauty.size(); ++i) {
    glm::dvec3 na, nb;
    for (int c = 0; c < 3; ++c) {
      na[c] = a.plane(Aov::Normal, c)[i];
      nb[c] = b.plane(Aov::Normal, c)[i];
    }
    const double cosine = glm::dot(glm::normalize(na), glm::normalize(nb));
    angles.push_back(std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / M_PI);
  }
  return angles;
}

// The control plane scenes/assets/plane_grid.obj (8 x 8 quads), subdivided and displaced by a
// smooth bump texture, is the high-poly; the same file as triangles the low-poly.
TEST(BakeNormal, ANormalMapBakedFromTheDisplacedHighPolyRendersItsNormals) {
  TempDir dir;
  const std::vector<unsigned char> png = test::makePng(dir, 64, [](int x, int y) {
    const double h = 0.5 + 0.45 * std::sin(2.0 * M_PI * x / 32.0) * std::cos(2.0 * M_PI * y / 32.0);
    const auto v = static_cast<unsigned char>(std::lround(255.0 * h));
    return std::array<unsigned char, 3>{v, v, v};
  });
  std::ofstream(dir.file("bumps.png"), std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  const std::string grid = std::string(TESSERA_SOURCE_DIR) + "/scenes/assets/plane_grid.obj";
  const std::string bumps = R"("bumps": {"file": "bumps.png", "color_space": "linear"})";
  const std::string high =
      dir.write("high.json", facingQuadScene(bumps, R"({"base_color": [0.5, 0.5, 0.5]})",
                                             R"("type": "mesh", "file": ")" + grid + R"(",
        "subdivision": {"scheme": "catmull-clark", "max_edge_pixels": 0.5, "max_level": 7},
        "displacement": [{"texture": "bumps", "channel": "r", "scale": 0.04, "midlevel": 0.5}])"));
  BakeSettings s;
  s.resolution = 128;
  s.cage = 0.1f;
  const BakeResult r = bakeFile(high, 0, {BakeMapKind::Normal, BakeMapKind::Height}, s);
  writeBakedMap(dir.file("normal.exr"), r.maps[0], r.resolution, MapFileFormat::Exr);
  const std::string low = dir.write(
      "low.json", facingQuadScene(R"("baked": {"file": "normal.exr", "color_space": "linear"})",
                                  R"({"base_color": [0.5, 0.5, 0.5], "normal_map": "baked"})",
                                  R"("type": "mesh", "file": ")" + grid + R"(")"));
  const AngleSummary baked = summarize(normalAngles(renderFile(high), renderFile(low)));
  // Stated bound: mean under 0.5 degree, 95 % of pixels under 1.5 degrees (measured: 0.2 and
  // 0.6; the bumps tilt the normal by up to about 20 degrees).
  EXPECT_LT(baked.mean, 0.5);
  EXPECT_LT(baked.p95, 1.5);
  // Without the map the low-poly is off by several degrees: the bound is meaningful.
  const std::string plain =
      dir.write("plain.json", facingQuadScene("", R"({"base_color": [0.5, 0.5, 0.5]})",
                                              R"("type": "mesh", "file": ")" + grid + R"(")"));
  EXPECT_GT(summarize(normalAngles(renderFile(high), renderFile(plain))).mean, 5.0);
  // The height map spans the displacement: +-0.45 x 0.04 in object space, scaled by 2, is
  // +-0.036 of the cage's 0.1 around 0.5 (0.5 +- 0.18).
  float lo = 1.0f, hi = 0.0f;
  for (float h : r.maps[1].texels) lo = std::min(lo, h), hi = std::max(hi, h);
  EXPECT_NEAR(lo, 0.32f, 0.02f);
  EXPECT_NEAR(hi, 0.68f, 0.02f);
}

// Without a high-poly source, "normal" is the flattened stack's: two layers with different
// normal maps blended by a smooth mask, baked and re-rendered as one normal-mapped layer.
TEST(BakeNormal, TheFlattenedStacksNormalRendersAsTheLayeredMaterial) {
  TempDir dir;
  auto wave = [&](const std::string& name, double fx, double fy) {
    const std::vector<unsigned char> png = test::makePng(dir, 64, [&](int x, int y) {
      const double sx = 0.25 * std::sin(2.0 * M_PI * fx * x / 64.0);
      const double sy = 0.25 * std::cos(2.0 * M_PI * fy * y / 64.0);
      const glm::dvec3 n = glm::normalize(glm::dvec3(sx, sy, 1.0));
      auto q = [](double c) { return static_cast<unsigned char>(std::lround(127.5 * (c + 1.0))); };
      return std::array<unsigned char, 3>{q(n.x), q(n.y), q(n.z)};
    });
    std::ofstream(dir.file(name), std::ios::binary)
        .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  };
  wave("n1.png", 2, 1);
  wave("n2.png", 1, 3);
  const std::string textures = R"("n1": {"file": "n1.png", "color_space": "linear"},
      "n2": {"file": "n2.png", "color_space": "linear"})";
  const std::string layered = R"({"type": "layered", "layers": [
      {"type": "diffuse", "base_color": [0.5, 0.5, 0.5], "normal_map": "n1"},
      {"type": "diffuse", "base_color": [0.5, 0.5, 0.5], "normal_map": "n2",
       "mask": {"type": "texture", "texture": "n1", "channel": "g"}}]})";
  const std::string original = dir.write("layered.json", facingQuadScene(textures, layered));
  BakeSettings s;
  s.resolution = 128;
  const BakeResult r = bakeFile(original, 0, {BakeMapKind::Normal}, s);
  writeBakedMap(dir.file("normal.exr"), r.maps[0], r.resolution, MapFileFormat::Exr);
  const std::string flat = dir.write(
      "flat.json", facingQuadScene(R"("baked": {"file": "normal.exr", "color_space": "linear"})",
                                   R"({"base_color": [0.5, 0.5, 0.5], "normal_map": "baked"})"));
  const AngleSummary baked = summarize(normalAngles(renderFile(original), renderFile(flat)));
  // Stated bound: mean under 0.2 degree, 95 % under 0.5 (measured 0.03 and 0.07; without any
  // normal map the quad is 7.4 degrees off on average).
  EXPECT_LT(baked.mean, 0.2);
  EXPECT_LT(baked.p95, 0.5);
  const std::string plain =
      dir.write("plain.json", facingQuadScene("", R"({"base_color": [0.5, 0.5, 0.5]})"));
  EXPECT_GT(summarize(normalAngles(renderFile(original), renderFile(plain))).mean, 5.0);
}

// --from: a quad tilted by 10 degrees about Z above a flat one. Every texel's normal is the
// tilt in the flat quad's UV frame (tangent +X along u, bitangent -Z against v); the AO rays do
// not see the source.
TEST(BakeNormal, AnotherShapeAsTheSourceGivesItsNormalInTheLowPolyFrame) {
  TempDir dir;
  const std::string scene = dir.write("from.json", R"({
    "shapes": [
      {"type": "quad", "transform": {"scale": 2}},
      {"type": "quad", "transform": {"position": [0, 0.05, 0], "rotation_deg": [0, 0, 10],
                                     "scale": 3}}
    ]})");
  BakeSettings s;
  s.resolution = 16;
  s.cage = 0.5f;
  s.aoRays = 16;
  const BakeResult r = bakeFile(scene, 0, {BakeMapKind::Normal, BakeMapKind::Ao}, s, 1);
  const float tilt = glm::radians(10.0f);
  const glm::vec3 expected = 0.5f * (glm::vec3(-std::sin(tilt), 0.0f, std::cos(tilt)) + 1.0f);
  for (int i = 0; i < s.resolution * s.resolution; ++i) {
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(r.maps[0].texels[3 * i + c], expected[c], 1e-4f) << i;
    ASSERT_EQ(r.maps[1].texels[i], 1.0f) << "the source is not in the AO scene";
  }
}

}  // namespace
}  // namespace tessera::bake
