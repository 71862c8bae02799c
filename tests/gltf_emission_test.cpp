// glTF emissive textures through the whole renderer: emission = emissiveFactor x
// emissiveTexture (sRGB) x KHR_materials_emissive_strength, evaluated where a path hits the
// emitter and where next-event estimation samples a point on it. A camera sees the texture on
// the emitter; an emitter whose texture is black on one half lights a plane with exactly half
// the irradiance (by mirror symmetry), within four standard errors.
#include <gtest/gtest.h>

#include <cmath>

#include "gltf_files.h"
#include "tessera/renderer/render/aov.h"
#include "test_images.h"
#include "test_support.h"

namespace tessera {
namespace {

using test::ImageSource;
using test::TempDir;
using test::TexturedQuad;

// An 8 x 8 emissive texture: black where x < 4 (the quad's left half, u < 0.5), white
// elsewhere; or white everywhere.
std::vector<unsigned char> emissionPng(const TempDir& dir, bool halfBlack) {
  return test::makePng(dir, 8, [halfBlack](int x, int) {
    const unsigned char v = halfBlack && x < 4 ? 0 : 255;
    return std::array<unsigned char, 3>{v, v, v};
  });
}

// The glTF quad emitting emissiveFactor 0.5 x strength 2 x the texture (none: the factor).
std::string emitterFile(const TempDir& dir, const std::string& stem, bool textured,
                        bool halfBlack) {
  TexturedQuad q;
  if (textured) {
    q.images = {emissionPng(dir, halfBlack)};
    q.textures = {R"({"source": 0})"};
  }
  q.materials = {std::string(R"({"pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1]},
      "emissiveFactor": [0.5, 0.5, 0.5],)") +
                 (textured ? R"("emissiveTexture": {"index": 0},)" : "") +
                 R"("extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2}}})"};
  return q.write(dir.path(), stem, ImageSource::BufferView);
}

TEST(GltfEmission, CameraSeesTheEmissiveTexture) {
  TempDir dir;
  const std::string file = emitterFile(dir, "seen", true, true);
  const Film film = test::renderJson(R"({
    "camera": {"type": "perspective", "position": [0, 0, 3], "look_at": [0, 0, 0],
               "up": [0, 1, 0], "fov_y": 30, "resolution": [16, 16]},
    "render": {"spp": 4, "max_depth": 1, "seed": 1},
    "shapes": [{"type": "mesh", "file": ")" +
                                     file + R"("}]
  })");
  // The quad fills the frame: the left half of the image is the black half of the texture.
  for (int y = 2; y < 14; ++y) {
    EXPECT_LT(test::luminance(film.beauty[film.index(3, y)]), 1e-4) << y;
    EXPECT_NEAR(test::luminance(film.beauty[film.index(12, y)]), 1.0, 1e-3) << y;
  }
}

// The mean pixel value of a camera looking down at a white diffuse floor (y = 0) from below
// the emitter quad (facing down at y = 1.5, x and z in [-1, 1]): a mean of irradiance / pi
// over a region symmetric about x = 0. Direct light only: next-event estimation and emitter
// hits combined by MIS. (At height 1 the shadow rays of floor points within 1 of the origin
// would end exactly on the emitter: their origin offset, 1e-4 along the normal, cancels the
// relative 1e-4 by which they are shortened, and most would count as occluded.)
double floorMean(const std::string& emitter, int seed) {
  const Film film = test::renderJson(R"({
    "camera": {"type": "perspective", "position": [0, 0.5, 0], "look_at": [0, 0, 0],
               "up": [0, 0, 1], "fov_y": 90, "resolution": [16, 16]},
    "render": {"spp": 8, "max_depth": 1, "seed": )" +
                                     std::to_string(seed) + R"(},
    "materials": {"white": {"type": "diffuse", "base_color": [1, 1, 1]}},
    "shapes": [
      {"type": "quad", "material": "white", "transform": {"scale": 8}},
      {"type": "mesh", "file": ")" + emitter +
                                     R"(",
       "transform": {"position": [0, 1.5, 0], "rotation_deg": [90, 0, 0]}}]
  })");
  double sum = 0.0;
  for (const glm::vec3& c : film.beauty) sum += c.x;
  return sum / static_cast<double>(film.beauty.size());
}

TEST(GltfEmission, HalfBlackTextureGivesHalfTheIrradiance) {
  TempDir dir;
  const std::string half = emitterFile(dir, "half", true, true);
  const std::string full = emitterFile(dir, "full", false, false);
  // Mirror symmetry about x = 0: the lit half of the emitter gives the symmetric region
  // exactly half of what the whole emitter gives. Paired renders (same seed) of
  // d = half - full / 2; its mean over independent seeds must be 0 within 4 standard errors.
  constexpr int kSeeds = 12;
  double sum = 0.0, sum2 = 0.0, fullSum = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const double f = floorMean(full, seed);
    const double d = floorMean(half, seed) - 0.5 * f;
    sum += d;
    sum2 += d * d;
    fullSum += f;
  }
  const double mean = sum / kSeeds;
  const double variance = (sum2 - kSeeds * mean * mean) / (kSeeds - 1);
  const double standardError = std::sqrt(variance / kSeeds);
  EXPECT_GT(fullSum / kSeeds, 0.05);  // the floor is lit
  EXPECT_GT(standardError, 0.0);
  EXPECT_LT(std::abs(mean), 4.0 * standardError)
      << "mean " << mean << " standard error " << standardError;
  // Ignoring the texture in either estimator (hits or light samples) would be far off.
  EXPECT_LT(standardError, 0.05 * fullSum / kSeeds);
}

TEST(GltfEmission, EmissiveTextureWithoutFactorEmitsNothing) {
  TempDir dir;
  TexturedQuad q;
  q.images = {emissionPng(dir, false)};
  q.textures = {R"({"source": 0})"};
  q.materials = {R"({"emissiveTexture": {"index": 0}})"};  // emissiveFactor defaults to 0
  const Film film = test::renderJson(R"({
    "camera": {"type": "perspective", "position": [0, 0, 3], "look_at": [0, 0, 0],
               "up": [0, 1, 0], "fov_y": 30, "resolution": [8, 8]},
    "render": {"spp": 2, "max_depth": 1, "seed": 1},
    "shapes": [{"type": "mesh", "file": ")" +
                                     q.write(dir.path(), "dark", ImageSource::BufferView) +
                                     R"("}]
  })");
  for (const glm::vec3& c : film.beauty) EXPECT_EQ(c, glm::vec3(0.0f));
}

}  // namespace
}  // namespace tessera
