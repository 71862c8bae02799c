// loadGltfSceneParts: cameras and KHR_lights_punctual lights placed by the node hierarchy, with
// their parameters as the file gives them, and clear errors for invalid ones.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "gltf_scene_files.h"
#include "tessera/core/error.h"
#include "tessera/geometry/gltf_scene.h"

namespace tessera {
namespace {

using test::GltfSceneFile;

class GltfSceneParts : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() /
        ("tessera_gltf_scene_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-6f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST_F(GltfSceneParts, CameraIsPlacedByItsNodeAndItsParents) {
  GltfSceneFile f;
  // Node 1 lifts node 2 by 2; node 2 looks down -X (its local -Z) from (4, 1, 0).
  f.nodes = R"({"name": "Rig", "translation": [0, 2, 0], "children": [2]},
               {"name": "SideNode", "camera": 0,
                "matrix": [0, 0, -1, 0,  0, 1, 0, 0,  1, 0, 0, 0,  4, 1, 0, 1]})";
  f.roots = {1};
  f.cameras = R"({"name": "Side", "type": "perspective",
                  "perspective": {"yfov": 0.5, "aspectRatio": 1.5, "znear": 0.1}})";
  const auto parts = loadGltfSceneParts(f.write(file("camera.gltf")));
  ASSERT_EQ(parts.cameras.size(), 1u);
  const GltfCamera& c = parts.cameras[0];
  EXPECT_EQ(c.name, "Side");
  EXPECT_EQ(c.nodeName, "SideNode");
  EXPECT_EQ(c.index, 0);
  EXPECT_TRUE(c.perspective);
  EXPECT_FLOAT_EQ(c.yfov, 0.5f);
  EXPECT_FLOAT_EQ(c.aspectRatio, 1.5f);
  EXPECT_FLOAT_EQ(c.znear, 0.1f);
  expectNear(c.position, glm::vec3(4, 3, 0));
  expectNear(c.forward, glm::vec3(-1, 0, 0));
  expectNear(c.up, glm::vec3(0, 1, 0));
  EXPECT_TRUE(parts.lights.empty());
}

TEST_F(GltfSceneParts, PunctualLightsKeepTheirParametersAndShineDownTheirNodesMinusZ) {
  GltfSceneFile f;
  // A quarter turn about X (x, y, z, w): the node's -Z points down -Y.
  f.nodes = R"({"translation": [1, 3, 2], "rotation": [-0.70710678, 0, 0, 0.70710678],
                "extensions": {"KHR_lights_punctual": {"light": 1}}},
               {"translation": [0, 2, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}},
               {"rotation": [-0.70710678, 0, 0, 0.70710678], "scale": [3, 3, 3],
                "extensions": {"KHR_lights_punctual": {"light": 2}}})";
  f.roots = {1, 2, 3};
  f.lights = R"({"name": "Bulb", "type": "point", "color": [1, 0.5, 0.25], "intensity": 50,
                 "range": 10},
                {"name": "Cone", "type": "spot", "intensity": 20,
                 "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
                {"type": "directional", "intensity": 3})";
  const auto parts = loadGltfSceneParts(f.write(file("lights.gltf")));
  EXPECT_TRUE(parts.cameras.empty());
  ASSERT_EQ(parts.lights.size(), 3u);
  const GltfLight& spot = parts.lights[0];
  EXPECT_EQ(spot.type, GltfLight::Type::Spot);
  EXPECT_EQ(spot.name, "Cone");
  EXPECT_EQ(spot.index, 1);
  EXPECT_FLOAT_EQ(spot.intensity, 20.0f);
  EXPECT_FLOAT_EQ(spot.innerConeAngle, 0.2f);
  EXPECT_FLOAT_EQ(spot.outerConeAngle, 0.6f);
  expectNear(spot.position, glm::vec3(1, 3, 2));
  expectNear(spot.direction, glm::vec3(0, -1, 0), 1e-5f);
  const GltfLight& point = parts.lights[1];
  EXPECT_EQ(point.type, GltfLight::Type::Point);
  expectNear(point.color, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_FLOAT_EQ(point.intensity, 50.0f);
  EXPECT_FLOAT_EQ(point.range, 10.0f);
  expectNear(point.position, glm::vec3(0, 2, 0));
  const GltfLight& sun = parts.lights[2];
  EXPECT_EQ(sun.type, GltfLight::Type::Directional);
  EXPECT_FLOAT_EQ(sun.intensity, 3.0f);
  EXPECT_FLOAT_EQ(sun.range, 0.0f);
  expectNear(sun.color, glm::vec3(1.0f));
  expectNear(sun.direction, glm::vec3(0, -1, 0), 1e-5f);  // unit despite the node's scale
  // The specification's defaults: spot cone 0 .. pi/4.
  GltfSceneFile d;
  d.nodes = R"({"extensions": {"KHR_lights_punctual": {"light": 0}}})";
  d.roots = {1};
  d.lights = R"({"type": "spot", "spot": {}})";
  const auto defaults = loadGltfSceneParts(d.write(file("defaults.gltf")));
  ASSERT_EQ(defaults.lights.size(), 1u);
  EXPECT_FLOAT_EQ(defaults.lights[0].innerConeAngle, 0.0f);
  EXPECT_NEAR(defaults.lights[0].outerConeAngle, 0.78539816f, 1e-6f);
  EXPECT_FLOAT_EQ(defaults.lights[0].intensity, 1.0f);
}

TEST_F(GltfSceneParts, OrthographicCamerasAreReportedAsSuch) {
  GltfSceneFile f;
  f.nodes = R"({"camera": 0, "translation": [0, 1, 5]})";
  f.roots = {1};
  f.cameras = R"({"type": "orthographic",
                  "orthographic": {"xmag": 2, "ymag": 2, "znear": 0.1, "zfar": 100}})";
  const auto parts = loadGltfSceneParts(f.write(file("ortho.gltf")));
  ASSERT_EQ(parts.cameras.size(), 1u);
  EXPECT_FALSE(parts.cameras[0].perspective);
  EXPECT_EQ(parts.cameras[0].name, "");
}

// The error message of loading `f`, or "" if it loads.
std::string loadError(const GltfSceneFile& f, const std::string& path) {
  try {
    loadGltfSceneParts(f.write(path));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(GltfSceneParts, InvalidCamerasAndLightsAreInputErrorsNamingTheJsonPath) {
  GltfSceneFile missingLight;
  missingLight.nodes = R"({"extensions": {"KHR_lights_punctual": {"light": 3}}})";
  missingLight.roots = {1};
  missingLight.lights = R"({"type": "point"})";
  const std::string a = loadError(missingLight, file("a.gltf"));
  EXPECT_NE(a.find("a.gltf: nodes[1]: extensions.KHR_lights_punctual.light: light 3 does not"),
            std::string::npos)
      << a;

  GltfSceneFile cones;
  cones.nodes = R"({"extensions": {"KHR_lights_punctual": {"light": 0}}})";
  cones.roots = {1};
  cones.lights = R"({"type": "spot", "spot": {"innerConeAngle": 0.5, "outerConeAngle": 0.4}})";
  const std::string b = loadError(cones, file("b.gltf"));
  EXPECT_NE(b.find("extensions.KHR_lights_punctual.lights[0].spot.innerConeAngle"),
            std::string::npos)
      << b;

  GltfSceneFile negative = cones;
  negative.lights = R"({"type": "point", "intensity": -1})";
  const std::string c = loadError(negative, file("c.gltf"));
  EXPECT_NE(c.find("lights[0].intensity: must be"), std::string::npos) << c;

  GltfSceneFile missingCamera;
  missingCamera.nodes = R"({"camera": 2})";
  missingCamera.roots = {1};
  missingCamera.cameras = R"({"type": "perspective", "perspective": {"yfov": 1, "znear": 0.1}})";
  const std::string d = loadError(missingCamera, file("d.gltf"));
  EXPECT_NE(d.find("nodes[1].camera: camera 2 does not exist"), std::string::npos) << d;
}

}  // namespace
}  // namespace tessera
