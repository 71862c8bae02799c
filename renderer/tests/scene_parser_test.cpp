// Scene parsing (label: unit): defaults, transforms, path resolution and suggestions.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <stdexcept>

#include "tessera/core/error.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene_parser.h"

namespace tessera {
namespace {

SceneDesc parse(const std::string& text, const std::string& dir = "/scenes") {
  return parseScene(parseJsonText(text, "s.json"), "s.json", dir);
}

TEST(SceneParser, EmptySceneHasDocumentedDefaults) {
  const SceneDesc d = parse("{}");
  EXPECT_EQ(d.camera.width, 640);
  EXPECT_EQ(d.camera.height, 480);
  EXPECT_FLOAT_EQ(d.camera.fovYDegrees, 40.0f);
  EXPECT_EQ(d.render.spp, 16);
  EXPECT_EQ(d.render.maxDepth, 8);
  EXPECT_EQ(d.render.threads, 0);
  EXPECT_EQ(d.output.aovs, std::vector<std::string>{"beauty"});
  EXPECT_FALSE(d.output.half);
}

TEST(SceneParser, RelativePathsResolveAgainstTheSceneDirectory) {
  const SceneDesc d = parse(R"({"shapes": [{"type": "mesh", "file": "meshes/a.obj"}],
                                "textures": {"t": {"file": "/abs/t.png"}}})");
  EXPECT_EQ(std::get<MeshFile>(d.shapes[0].source).file, "/scenes/meshes/a.obj");
  EXPECT_EQ(std::get<ImageTexture>(d.textures[0].source).file, "/abs/t.png");
  EXPECT_EQ(std::get<ImageTexture>(d.textures[0].source).colorSpace, tex::ColorSpace::Srgb);
}

TEST(SceneParser, ExrTexturesDefaultToLinear) {
  const SceneDesc d = parse(R"({"textures": {"t": {"file": "a.exr", "wrap": "mirror"}}})");
  EXPECT_EQ(std::get<ImageTexture>(d.textures[0].source).colorSpace, tex::ColorSpace::Linear);
  EXPECT_EQ(d.textures[0].desc.wrapU, tex::WrapMode::Mirror);
}

TEST(SceneParser, TransformComposesTranslateRotateScale) {
  const SceneDesc d = parse(R"({"shapes": [{"type": "quad",
      "transform": {"position": [1, 2, 3], "rotation_deg": [0, 90, 0], "scale": 2}}]})");
  const glm::vec4 p = d.shapes[0].transform * glm::vec4(1, 0, 0, 1);
  // scale -> (2,0,0); rotate 90 deg about Y -> (0,0,-2); translate -> (1,2,1).
  EXPECT_NEAR(p.x, 1.0f, 1e-5f);
  EXPECT_NEAR(p.y, 2.0f, 1e-5f);
  EXPECT_NEAR(p.z, 1.0f, 1e-5f);
}

TEST(SceneParser, MatrixIsRowMajor) {
  const SceneDesc d = parse(R"({"shapes": [{"type": "quad",
      "transform": {"matrix": [1,0,0,5, 0,1,0,6, 0,0,1,7, 0,0,0,1]}}]})");
  const glm::vec4 p = d.shapes[0].transform * glm::vec4(0, 0, 0, 1);
  EXPECT_EQ(p, glm::vec4(5, 6, 7, 1));
}

TEST(SceneParser, LookAtAimsTheLocalYAxis) {
  const SceneDesc d = parse(R"({"shapes": [{"type": "quad",
      "transform": {"position": [0, 0, 0], "look_at": [0, 0, -5]}}]})");
  const glm::vec4 n = d.shapes[0].transform * glm::vec4(0, 1, 0, 0);
  EXPECT_NEAR(n.z, -1.0f, 1e-5f);
}

TEST(SceneParser, ClosestMatchSuggestsNearbyNamesOnly) {
  EXPECT_EQ(closestMatch("shapse", {"camera", "shapes", "lights"}), "shapes");
  EXPECT_EQ(closestMatch("zzzzzz", {"camera", "shapes"}), "");
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
}

TEST(SceneParser, ErrorsNameTheJsonPath) {
  try {
    parse(R"({"lights": [{"type": "point", "position": [0, 1, 0], "intensity": "bright"}]})");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json: lights[0].intensity: expected 3 numbers"),
              std::string::npos)
        << e.what();
  }
}

TEST(SceneParser, ClearcoatSpecularTintAndThinWalledKeys) {
  const SceneDesc d = parse(R"({"materials": {
      "car paint": {"type": "principled", "base_color": [0.6, 0, 0], "clearcoat": 0.8,
                    "clearcoat_roughness": 0.1, "specular_tint": [1, 0.5, 0.25]},
      "pane": {"type": "dielectric", "thin_walled": true},
      "plain": {"type": "principled"}}})");
  ASSERT_EQ(d.materials.size(), 3u);
  const auto find = [&](const std::string& name) -> const SurfaceInputs& {
    for (const Material& m : d.materials)
      if (m.name == name) return m.layers.at(0);
    throw std::runtime_error("no material " + name);
  };
  const SurfaceInputs& paint = find("car paint");
  EXPECT_FLOAT_EQ(paint.clearcoat.value, 0.8f);
  EXPECT_FLOAT_EQ(paint.clearcoatRoughness.value, 0.1f);
  EXPECT_EQ(paint.specularTint.value, glm::vec3(1.0f, 0.5f, 0.25f));
  EXPECT_FALSE(paint.thinWalled);
  EXPECT_TRUE(find("pane").thinWalled);
  const SurfaceInputs& plain = find("plain");
  EXPECT_EQ(plain.clearcoat.value, 0.0f);
  EXPECT_EQ(plain.specularTint.value, glm::vec3(1.0f));
  try {
    parse(R"({"materials": {"m": {"type": "principled", "clearcoat": 2}}})");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("materials.m.clearcoat"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tessera
