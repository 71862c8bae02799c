// glTF material extensions through the whole renderer: the imported principled material
// carries transmission, ior, thin-walled, the tinted F0 and the clear coat; a transmissive pane
// in front of an emitter lets its light through (an opaque one does not); a clear coat gives a
// rough red base a sharp white highlight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gltf_files.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera {
namespace {

using test::ImageSource;
using test::TempDir;
using test::TexturedQuad;

// The glTF quad ([-1, 1]^2 in z = 0, facing +z) seen head-on from z = 3; `extra` adds shapes,
// materials and lights.
std::string sceneJson(const std::string& meshFile, const std::string& extra, int resolution,
                      int spp) {
  return R"({
    "camera": {"type": "perspective", "position": [0, 0, 3], "look_at": [0, 0, 0],
               "up": [0, 1, 0], "fov_y": 45, "resolution": [)" +
         std::to_string(resolution) + ", " + std::to_string(resolution) + R"(]},
    "render": {"spp": )" +
         std::to_string(spp) + R"(, "max_depth": 4, "seed": 1},
    "shapes": [{"type": "mesh", "file": ")" +
         meshFile + "\"}" + extra + "}";
}

TexturedQuad quadWith(const std::string& material) {
  TexturedQuad q;
  q.materials = {material};
  return q;
}

TEST(GltfExtensionsRender, ImportedMaterialCarriesTheExtensions) {
  TempDir dir;
  const std::string file =
      quadWith(R"({"pbrMetallicRoughness": {"metallicFactor": 0, "roughnessFactor": 0.4},
        "extensions": {"KHR_materials_transmission": {"transmissionFactor": 0.75},
                       "KHR_materials_ior": {"ior": 2.0},
                       "KHR_materials_specular": {"specularFactor": 0.5,
                                                  "specularColorFactor": [1, 0.5, 2]},
                       "KHR_materials_clearcoat": {"clearcoatFactor": 0.6,
                                                   "clearcoatRoughnessFactor": 0.1}}})")
          .write(dir.path(), "ext", ImageSource::DataUri);
  const std::string json = sceneJson(file, "]", 8, 1);
  const Scene scene = buildScene(parseScene(parseJsonText(json, "test.json"), "test.json", ""), {});
  ASSERT_EQ(scene.materials.size(), 1u);
  const Material& m = scene.materials[0];
  EXPECT_TRUE(m.transmissive);
  EXPECT_FALSE(m.usesTextures);
  const SurfaceInputs& s = m.layers.at(0);
  EXPECT_EQ(s.transmission, 0.75f);
  EXPECT_EQ(s.ior, 2.0f);
  EXPECT_TRUE(s.thinWalled);  // no KHR_materials_volume
  // F0 = min(F0(ior) specularColor, 1) specularFactor, F0(2) = 1/9: specular x min(tint, 1).
  EXPECT_EQ(s.specular.value, 0.5f);
  EXPECT_NEAR(s.specularTint.value.x, 1.0f / 9.0f, 1e-7f);
  EXPECT_NEAR(s.specularTint.value.y, 0.5f / 9.0f, 1e-7f);
  EXPECT_NEAR(s.specularTint.value.z, 2.0f / 9.0f, 1e-7f);
  EXPECT_FLOAT_EQ(s.clearcoat.value, 0.6f);
  EXPECT_FLOAT_EQ(s.clearcoatRoughness.value, 0.1f);
}

// Mean beauty luminance over the centre half of the image (inside the pane).
double centreMean(const Film& film) {
  double sum = 0.0;
  int n = 0;
  for (int y = film.height / 4; y < 3 * film.height / 4; ++y) {
    for (int x = film.width / 4; x < 3 * film.width / 4; ++x) {
      sum += test::luminance(film.beauty[film.index(x, y)]);
      ++n;
    }
  }
  return sum / n;
}

// A white emitter behind the pane (z = -1, facing the camera), nothing else lighting the scene.
Film paneInFrontOfEmitter(const TempDir& dir, const std::string& stem,
                          const std::string& material) {
  const std::string file = quadWith(material).write(dir.path(), stem, ImageSource::DataUri);
  const std::string extra = R"(,
      {"type": "quad", "material": "light",
       "transform": {"position": [0, 0, -1], "look_at": [0, 0, 3], "scale": 6}}],
    "materials": {"light": {"type": "emissive", "emission": [1, 1, 1]}})";
  return test::renderJson(sceneJson(file, extra, 16, 8));
}

TEST(GltfExtensionsRender, TransmissionLetsTheLightBehindThrough) {
  TempDir dir;
  const std::string base = R"("pbrMetallicRoughness": {"metallicFactor": 0,
                                                         "roughnessFactor": 0})";
  const Film opaque = paneInFrontOfEmitter(dir, "opaque", "{" + base + "}");
  const Film thin = paneInFrontOfEmitter(
      dir, "thin",
      "{" + base + R"(, "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1}}})");
  const Film solid = paneInFrontOfEmitter(
      dir, "solid",
      "{" + base + R"(, "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
                                       "KHR_materials_volume": {"thicknessFactor": 0.1}}})");
  const double o = centreMean(opaque), t = centreMean(thin), s = centreMean(solid);
  std::printf("[gltf-ext] pane in front of an emitter: opaque %.4f thin %.4f solid %.4f\n", o, t,
              s);
  EXPECT_LT(o, 0.02);  // nothing lights its front
  // A smooth thin sheet passes 1 - F (F = 0.04 at normal incidence) straight through.
  EXPECT_GT(t, 0.85);
  EXPECT_LT(t, 1.0);
  // A solid's single interface refracts the light into the (unclosed) object: radiance there is
  // (1 - F) / ior^2 = 0.96 / 2.25 = 0.427 of the emitter's (radiance transport, no volume exit).
  EXPECT_GT(s, 0.38);
  EXPECT_LT(s, 0.45);
}

// Max over the image of the green channel, and its pixel.
float maxGreen(const Film& film, int& at) {
  float best = -1.0f;
  for (std::size_t i = 0; i < film.beauty.size(); ++i) {
    if (film.beauty[i].y > best) {
      best = film.beauty[i].y;
      at = static_cast<int>(i);
    }
  }
  return best;
}

// A rough red base shows only a broad, faint Fresnel sheen in green (its base reflects no green);
// a clear coat adds a sharp highlight of the point light at the mirror point, the image centre.
TEST(GltfExtensionsRender, ClearcoatGivesARoughRedBaseASharpHighlight) {
  TempDir dir;
  const std::string base =
      R"("pbrMetallicRoughness": {"baseColorFactor": [0.8, 0, 0, 1], "metallicFactor": 0,
                                  "roughnessFactor": 1})";
  const std::string light = R"(],
    "lights": [{"type": "point", "position": [0, 0, 2.5], "intensity": [4, 4, 4]}])";
  auto render = [&](const std::string& stem, const std::string& material) {
    const std::string file = quadWith(material).write(dir.path(), stem, ImageSource::DataUri);
    return test::renderJson(sceneJson(file, light, 32, 16));
  };
  const Film plain = render("plain", "{" + base + "}");
  const Film coated = render("coated", "{" + base + R"(, "extensions": {"KHR_materials_clearcoat": {
          "clearcoatFactor": 1, "clearcoatRoughnessFactor": 0.3}}})");
  int plainAt = 0, coatedAt = 0;
  const float plainPeak = maxGreen(plain, plainAt), coatedPeak = maxGreen(coated, coatedAt);
  const glm::vec3 corner = coated.beauty[coated.index(4, 4)];
  std::printf("[gltf-ext] green peak: plain %.4f, coated %.4f at (%d, %d); coated corner %.4f\n",
              plainPeak, coatedPeak, coatedAt % coated.width, coatedAt / coated.width, corner.y);
  EXPECT_GT(coatedPeak, 5.0f * plainPeak);
  // The highlight sits at the mirror point (the centre) and is sharp: the green at a corner of
  // the pane is a small fraction of it.
  EXPECT_LE(std::abs(coatedAt % coated.width - coated.width / 2), 2);
  EXPECT_LE(std::abs(coatedAt / coated.width - coated.height / 2), 2);
  EXPECT_LT(corner.y, 0.1f * coatedPeak);
  // Red, from the base, is still there under the coat, a little dimmer (energy taken by the coat).
  const glm::vec3 plainCorner = plain.beauty[plain.index(4, 4)];
  EXPECT_GT(corner.x, 0.5f * plainCorner.x);
  EXPECT_LT(corner.x, plainCorner.x);
}

}  // namespace
}  // namespace tessera
