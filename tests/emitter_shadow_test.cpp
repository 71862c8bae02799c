// Next-event estimation towards emissive surfaces: an emitter never shadows itself. A single
// emissive quad facing a diffuse floor, nothing else in the scene: no shadow ray can be blocked,
// so the image with shadow rays traced equals the one with shadows off ("shadows": false changes
// only whether shadow rays are traced), bit for bit, for every origin offset and distance.
#include <gtest/gtest.h>

#include <string>

#include "test_support.h"

namespace tessera::test {
namespace {

std::string emitterOverFloor(float height, bool shadows) {
  return R"({
    "camera": {"position": [0, 0.6, 4], "look_at": [0, 0, 0], "fov_y": 50,
               "resolution": [32, 24]},
    "render": {"spp": 8, "max_depth": 1, "seed": 3, "shadows": )" +
         std::string(shadows ? "true" : "false") + R"(},
    "materials": {"floor": {"type": "diffuse", "base_color": 0.5},
                  "lamp": {"type": "emissive", "emission": 4}},
    "shapes": [
      {"type": "quad", "material": "floor", "transform": {"scale": 12}},
      {"type": "quad", "material": "lamp", "flip_normals": true,
       "transform": {"position": [0.5, )" +
         std::to_string(height) + R"(, 0], "scale": 0.6}}]
  })";
}

TEST(EmitterShadows, AnEmitterNeverShadowsItself) {
  for (float height : {0.2f, 1.0f, 3.0f}) {
    const Film on = renderJson(emitterOverFloor(height, true));
    const Film off = renderJson(emitterOverFloor(height, false));
    double sum = 0.0;
    for (const glm::vec3& c : off.beauty) sum += luminance(c);
    EXPECT_GT(sum, 0.0) << "height " << height;
    EXPECT_EQ(on.beauty, off.beauty) << "height " << height;
  }
}

}  // namespace
}  // namespace tessera::test
