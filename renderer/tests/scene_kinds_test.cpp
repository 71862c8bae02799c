// The closed kinds of lights, shape sources and texture sources (scene/*_types.h) as parsed,
// and the emitter map buildScene() assigns for LightSampler and makeSurfaceHit.
#include <gtest/gtest.h>

#include <type_traits>

#include "tessera/renderer/render/light_sampler.h"
#include "tessera/renderer/scene/scene_parser.h"

namespace tessera {
namespace {

SceneDesc parse(const std::string& text) {
  return parseScene(nlohmann::json::parse(text), "s.json", "/scenes");
}

TEST(SceneKinds, EachLightTypeParsesIntoItsAlternative) {
  const SceneDesc d = parse(R"({"lights": [
    {"type": "point", "position": [1, 2, 3], "intensity": [4, 5, 6]},
    {"type": "directional", "direction": [0, 0, -2], "irradiance": 1, "angular_radius_deg": 2},
    {"type": "environment", "file": "sky.exr", "rotation_deg": 30},
    {"type": "spot", "position": [0, 3, 0], "direction": [0, -3, 0], "intensity": 2,
     "outer_cone_angle_deg": 40, "inner_cone_angle_deg": 25},
    {"type": "spot", "position": [0, 3, 0], "direction": [1, 0, 0], "intensity": 1}]})");
  ASSERT_EQ(d.lights.size(), 5u);
  EXPECT_EQ(std::get<PointLight>(d.lights[0].kind).intensity, glm::vec3(4, 5, 6));
  const auto& dir = std::get<DirectionalLight>(d.lights[1].kind);
  EXPECT_EQ(dir.direction, glm::vec3(0, 0, -1));
  EXPECT_FLOAT_EQ(dir.angularRadiusDegrees, 2.0f);
  const auto& env = std::get<EnvironmentLightDesc>(d.lights[2].kind);
  EXPECT_EQ(env.file, "/scenes/sky.exr");
  EXPECT_EQ(env.radiance, glm::vec3(1.0f));
  const auto& spot = std::get<SpotLight>(d.lights[3].kind);
  EXPECT_EQ(spot.direction, glm::vec3(0, -1, 0));
  EXPECT_FLOAT_EQ(spot.outerConeDegrees, 40.0f);
  EXPECT_FLOAT_EQ(spot.innerConeDegrees, 25.0f);
  const auto& defaults = std::get<SpotLight>(d.lights[4].kind);  // glTF's defaults
  EXPECT_FLOAT_EQ(defaults.outerConeDegrees, 45.0f);
  EXPECT_FLOAT_EQ(defaults.innerConeDegrees, 0.0f);
  EXPECT_EQ(d.lights[3].jsonPath, "lights[3]");
  EXPECT_EQ(typeName(d.lights[3].kind), "spot");
}

TEST(SceneKinds, ShapeSourcesCarryOnlyTheirOwnParameters) {
  const SceneDesc d = parse(R"({"shapes": [
    {"type": "sphere", "segments": 12, "rings": 6},
    {"type": "disk", "segments": 9},
    {"type": "subdiv-plane", "resolution": 3},
    {"type": "subdiv-cube"},
    {"type": "mesh", "file": "a.obj", "subdivision": {"level": 1}},
    {"type": "box", "flip_normals": true}]})");
  ASSERT_EQ(d.shapes.size(), 6u);
  EXPECT_EQ(std::get<SphereShape>(d.shapes[0].source).segments, 12);
  EXPECT_EQ(std::get<SphereShape>(d.shapes[0].source).rings, 6);
  EXPECT_EQ(std::get<DiskShape>(d.shapes[1].source).segments, 9);
  EXPECT_EQ(std::get<SubdivPlane>(d.shapes[2].source).controlResolution, 3);
  EXPECT_TRUE(d.shapes[2].subdivided);
  EXPECT_EQ(d.shapes[2].subdivision.level, 3);  // built-ins default to level 3
  EXPECT_TRUE(d.shapes[3].subdivided);
  EXPECT_TRUE(d.shapes[4].subdivided);
  EXPECT_EQ(d.shapes[4].subdivision.level, 1);
  EXPECT_FALSE(d.shapes[5].subdivided);
  EXPECT_TRUE(d.shapes[5].flipNormals);
  EXPECT_TRUE(std::holds_alternative<BoxShape>(d.shapes[5].source));
}

TEST(SceneKinds, TextureSourcesDefaultToImage) {
  const SceneDesc d = parse(R"({"textures": {
    "a": {"file": "a.hdr", "wrap": "clamp"},
    "b": {"type": "checker", "color0": 0, "color1": [1, 0, 0], "checks": 4, "resolution": 64}}})");
  ASSERT_EQ(d.textures.size(), 2u);
  const auto& image = std::get<ImageTexture>(d.textures[0].source);
  EXPECT_EQ(image.colorSpace, tex::ColorSpace::Linear);
  EXPECT_EQ(d.textures[0].desc.wrapU, tex::WrapMode::Clamp);
  const auto& checker = std::get<CheckerTexture>(d.textures[1].source);
  EXPECT_EQ(checker.color1, glm::vec3(1, 0, 0));
  EXPECT_EQ(checker.checks, 4);
  EXPECT_EQ(checker.resolution, 64);
}

// Rendering reads the scene only: the light sampler is built from a const Scene.
static_assert(std::is_constructible_v<LightSampler, const Scene&>);

TEST(SceneKinds, BuildSceneAssignsEmittersShapeByShapeInTriangleOrder) {
  const SceneDesc d = parse(R"({
    "materials": {"grey": {"type": "diffuse"},
                  "glow": {"type": "diffuse", "emission": [2, 1, 0.5]}},
    "shapes": [{"type": "quad", "material": "grey"},
               {"type": "quad", "material": "glow", "transform": {"scale": 2}},
               {"type": "box", "material": "grey"},
               {"type": "quad", "material": "glow", "transform": {"position": [0, 3, 0]}}]})");
  const Scene scene = buildScene(d, tex::FilterOptions{});
  ASSERT_EQ(scene.emitters.size(), 4u);  // two triangles per emissive quad
  EXPECT_TRUE(scene.shapes[0].triangleEmitter.empty());
  EXPECT_EQ(scene.shapes[0].emitterOffset, -1);
  EXPECT_EQ(scene.shapes[1].emitterOffset, 0);
  EXPECT_EQ(scene.shapes[1].triangleEmitter, (std::vector<int>{0, 1}));
  EXPECT_TRUE(scene.shapes[2].triangleEmitter.empty());
  EXPECT_EQ(scene.shapes[3].emitterOffset, 2);
  EXPECT_EQ(scene.shapes[3].triangleEmitter, (std::vector<int>{2, 3}));
  for (std::size_t i = 0; i < scene.emitters.size(); ++i) {
    const AreaEmitter& e = scene.emitters[i];
    EXPECT_EQ(e.shape, i < 2 ? 1 : 3);
    EXPECT_EQ(e.triangle, static_cast<int>(i % 2));
    EXPECT_FLOAT_EQ(e.area, i < 2 ? 2.0f : 0.5f);
    EXPECT_EQ(e.emission, glm::vec3(2, 1, 0.5));
  }
  // The sampler's area-light queries use the same indices.
  const LightSampler lights(scene);
  const glm::vec3 up(0, 1, 0);
  EXPECT_EQ(lights.areaRadiance(3, up, up), glm::vec3(2, 1, 0.5));
  EXPECT_EQ(lights.areaRadiance(3, up, -up), glm::vec3(0.0f));
  EXPECT_GT(lights.pdfArea(0, glm::vec3(0, 1, 0), glm::vec3(0, 0, 0), up), 0.0f);
}

}  // namespace
}  // namespace tessera
