// glTF cameras, KHR_lights_punctual lights, material overrides by name and the scene around a
// glTF file rendered on its own, through the whole renderer: a file's camera gives the image of
// the same camera written in the scene JSON; point, spot and directional lights give the
// irradiance their photometric units say; the framing camera sees the whole model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gltf_files.h"
#include "gltf_scene_files.h"
#include "tessera/cli/scene_inputs.h"
#include "tessera/core/error.h"
#include "tessera/renderer/render/render_job.h"
#include "tessera/renderer/scene/gltf_scene_import.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera {
namespace {

using test::GltfSceneFile;
using test::TempDir;

constexpr float kPi = 3.14159265358979f;

SceneDesc parse(const std::string& json, const TempDir& dir) {
  return parseScene(parseJsonText(json, "test.json"), "test.json", dir.path());
}

Film render(const SceneDesc& desc) {
  Scene scene = buildScene(desc, tex::FilterOptions{});
  RenderStats stats;
  return renderScene(scene, stats);
}

// The error message of building `desc`, or "" if it builds.
std::string buildError(const SceneDesc& desc) {
  try {
    buildScene(desc, tex::FilterOptions{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The floor under a rig node that lifts a camera looking down -X from (4, 3, 0) (node matrix,
// exact in floats), plus a second camera.
GltfSceneFile cameraFile() {
  GltfSceneFile f;
  f.nodes = R"({"name": "Rig", "translation": [0, 2, 0], "children": [2]},
               {"name": "SideNode", "camera": 0,
                "matrix": [0, 0, -1, 0,  0, 1, 0, 0,  1, 0, 0, 0,  4, 1, 0, 1]},
               {"name": "TopNode", "camera": 1, "translation": [0, 8, 0],
                "rotation": [-0.70710678, 0, 0, 0.70710678]})";
  f.roots = {1, 3};
  f.cameras = R"({"name": "Side", "type": "perspective",
                  "perspective": {"yfov": 0.5, "aspectRatio": 1.5, "znear": 0.1}},
                 {"name": "Top", "type": "perspective",
                  "perspective": {"yfov": 0.9, "znear": 0.1}})";
  return f;
}

// A scene with the floor file, a box and a sphere on it and a point light; `camera` is the
// JSON of its camera block.
std::string objectsScene(const std::string& camera) {
  return R"({"camera": )" + camera + R"(,
    "render": {"spp": 4, "max_depth": 3, "seed": 7},
    "materials": {"red": {"type": "diffuse", "base_color": [0.7, 0.1, 0.1]},
                  "grey": {"type": "diffuse", "base_color": [0.5, 0.5, 0.5]}},
    "shapes": [{"type": "mesh", "file": "floor.gltf"},
               {"type": "box", "material": "red", "transform": {"position": [0, 0.5, 0.8]}},
               {"type": "sphere", "material": "grey",
                "transform": {"position": [-1, 0.7, -1], "scale": 0.7}}],
    "lights": [{"type": "point", "position": [2, 4, 1], "intensity": [20, 20, 20]},
               {"type": "environment", "radiance": [0.1, 0.1, 0.12]}]})";
}

TEST(GltfSceneRender, FileCameraRendersLikeTheSameCameraInTheSceneJson) {
  TempDir dir;
  cameraFile().write(dir.file("floor.gltf"));
  // fov_y as the float Tessera derives from yfov 0.5 rad, printed exactly.
  char fov[32];
  std::snprintf(fov, sizeof fov, "%.9g", static_cast<double>(glm::degrees(0.5f)));
  const Film expected = render(parse(objectsScene(R"({"position": [4, 3, 0], "look_at": [3, 3, 0],
      "up": [0, 1, 0], "resolution": [48, 32], "fov_y": )" +
                                                  std::string(fov) + "}"),
                                     dir));
  const Film byName = render(parse(objectsScene(R"({"gltf": "floor.gltf", "camera": "Side",
                                    "resolution": [48, 32]})"),
                                   dir));
  const Film byIndex = render(
      parse(objectsScene(R"({"gltf": "floor.gltf", "camera": 0, "resolution": [48, 32]})"), dir));
  // The first camera of the file by default, and --camera's selection by node name.
  const Film first =
      render(parse(objectsScene(R"({"gltf": "floor.gltf", "resolution": [48, 32]})"), dir));
  SceneDesc selected = parse(objectsScene(R"({"resolution": [48, 32]})"), dir);
  selectGltfCamera(selected, "SideNode");
  const Film bySelector = render(selected);
  double sum = 0.0;
  for (std::size_t i = 0; i < expected.beauty.size(); ++i) {
    sum += test::luminance(expected.beauty[i]);
    ASSERT_EQ(byName.beauty[i], expected.beauty[i]) << "pixel " << i;
    ASSERT_EQ(byIndex.beauty[i], expected.beauty[i]) << "pixel " << i;
    ASSERT_EQ(first.beauty[i], expected.beauty[i]) << "pixel " << i;
    ASSERT_EQ(bySelector.beauty[i], expected.beauty[i]) << "pixel " << i;
  }
  EXPECT_GT(sum, 0.0);  // the view is not empty
  // The other camera gives another image.
  SceneDesc top = parse(objectsScene(R"({"gltf": "floor.gltf", "camera": "Top",
                                         "resolution": [48, 32]})"),
                        dir);
  const Film topFilm = render(top);
  int differing = 0;
  for (std::size_t i = 0; i < expected.beauty.size(); ++i)
    differing += topFilm.beauty[i] != expected.beauty[i];
  EXPECT_GT(differing, static_cast<int>(expected.beauty.size()) / 2);
}

TEST(GltfSceneRender, UnknownCameraNamesAndIndicesAreErrorsNamingThem) {
  TempDir dir;
  cameraFile().write(dir.file("floor.gltf"));
  const std::string named =
      buildError(parse(objectsScene(R"({"gltf": "floor.gltf", "camera": "Sied"})"), dir));
  EXPECT_NE(named.find("test.json: camera.gltf: no camera named 'Sied'"), std::string::npos)
      << named;
  EXPECT_NE(named.find("did you mean 'Side'?"), std::string::npos) << named;
  const std::string indexed =
      buildError(parse(objectsScene(R"({"gltf": "floor.gltf", "camera": 5})"), dir));
  EXPECT_NE(indexed.find("no camera with index 5"), std::string::npos) << indexed;
  // position and a file camera together are refused at parse time.
  EXPECT_THROW(parse(objectsScene(R"({"gltf": "floor.gltf", "position": [0, 1, 2]})"), dir),
               InputError);
  // A file without cameras cannot give one.
  GltfSceneFile plain;
  plain.write(dir.file("plain.gltf"));
  const std::string none = buildError(parse(objectsScene(R"({"gltf": "plain.gltf"})"), dir));
  EXPECT_NE(none.find("has no camera"), std::string::npos) << none;
}

// Mean and standard error of the beauty's channel `c` over the pixels.
std::pair<double, double> meanAndError(const Film& film, int c) {
  double sum = 0.0, sum2 = 0.0;
  const auto n = static_cast<double>(film.beauty.size());
  for (const glm::vec3& p : film.beauty) {
    sum += p[c];
    sum2 += static_cast<double>(p[c]) * p[c];
  }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1.0))};
}

// Renders the floor (replaced by a Lambertian of albedo 0.5) lit only by the file's lights,
// direct light only, seen straight down from 1 above `target` through a 1-degree field of view.
Film renderLitFloor(const TempDir& dir, const GltfSceneFile& file, const glm::vec3& target) {
  file.write(dir.file("lit.gltf"));
  const auto v = [](const glm::vec3& p) {
    return "[" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) +
           "]";
  };
  return render(parse(R"({"camera": {"position": )" + v(target + glm::vec3(0, 1, 0)) +
                          R"(, "look_at": )" + v(target) + R"(, "up": [0, 0, -1], "fov_y": 1,
                  "resolution": [8, 8]},
      "render": {"spp": 16, "max_depth": 1, "seed": 3},
      "materials": {"white": {"type": "diffuse", "base_color": [0.5, 0.5, 0.5]}},
      "shapes": [{"type": "mesh", "file": "lit.gltf", "materials": {"Floor": "white"},
                  "import_lights": true}]})",
                      dir));
}

// Radiance of the albedo-0.5 Lambertian floor under irradiance E: 0.5 E / pi, per channel.
void expectRadiance(const Film& film, const glm::vec3& irradiance) {
  for (int c = 0; c < 3; ++c) {
    const double expected = 0.5 * irradiance[c] / kPi;
    const auto [mean, error] = meanAndError(film, c);
    // 4 standard errors of the pixel means, plus 1e-4 relative for the float arithmetic and
    // the (symmetric, second-order) irradiance change across the 1-degree footprint.
    EXPECT_NEAR(mean, expected, 4.0 * error + 1e-4 * expected) << "channel " << c;
  }
}

TEST(GltfSceneRender, PunctualLightsGiveTheIrradianceTheirPhotometricUnitsSay) {
  TempDir dir;
  // Point: 4 * 683 cd = 4 W/sr, 2 above the floor (through a parent node): E = I / h^2.
  GltfSceneFile point;
  point.nodes = R"({"translation": [0, 1, 0], "children": [2]},
                   {"translation": [0, 1, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}})";
  point.roots = {1};
  point.lights = R"({"type": "point", "color": [1, 0.5, 0.25], "intensity": 2732, "range": 50})";
  expectRadiance(renderLitFloor(dir, point, glm::vec3(0.0f)),
                 glm::vec3(1, 0.5f, 0.25f) * (4.0f / 4.0f));

  // Spot: 2 above, pointing down, cone 0.2 .. 0.6 rad; the floor point 0.4 rad off the axis
  // gets I att cos^3(theta) / h^2, att = ((cos theta - cos outer) / (cos inner - cos outer))^2.
  GltfSceneFile spot;
  spot.nodes = R"({"translation": [0, 2, 0], "rotation": [-0.70710678, 0, 0, 0.70710678],
                   "extensions": {"KHR_lights_punctual": {"light": 0}}})";
  spot.roots = {1};
  spot.lights = R"({"type": "spot", "intensity": 6830,
                    "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}})";
  const float theta = 0.4f;
  const float att =
      std::pow((std::cos(theta) - std::cos(0.6f)) / (std::cos(0.2f) - std::cos(0.6f)), 2.0f);
  const float spotE = 10.0f * att * std::pow(std::cos(theta), 3.0f) / 4.0f;
  expectRadiance(renderLitFloor(dir, spot, glm::vec3(2.0f * std::tan(theta), 0, 0)),
                 glm::vec3(spotE));

  // Directional: 2 * 683 lux, 30 degrees from the floor normal (the node turned -60 degrees
  // about X): E = 2 cos 30.
  GltfSceneFile sun;
  sun.nodes = R"({"rotation": [-0.5, 0, 0, 0.86602540],
                  "extensions": {"KHR_lights_punctual": {"light": 0}}})";
  sun.roots = {1};
  sun.lights = R"({"type": "directional", "color": [0.5, 1, 1], "intensity": 1366})";
  expectRadiance(renderLitFloor(dir, sun, glm::vec3(0.0f)),
                 glm::vec3(0.5f, 1, 1) * (2.0f * std::cos(glm::radians(30.0f))));
}

TEST(GltfSceneRender, MaterialOverrideByNameChangesThePixelsAndUnknownNamesAreErrors) {
  TempDir dir;
  cameraFile().write(dir.file("floor.gltf"));
  const auto scene = [](const std::string& shapeOptions) {
    return R"({"camera": {"gltf": "floor.gltf", "camera": "Top", "resolution": [8, 8]},
      "render": {"spp": 4, "max_depth": 2, "seed": 1},
      "materials": {"red": {"type": "diffuse", "base_color": [0.8, 0.05, 0.05]}},
      "shapes": [{"type": "mesh", "file": "floor.gltf")" +
           shapeOptions + R"(}],
      "lights": [{"type": "environment", "radiance": [1, 1, 1]}]})";
  };
  const Film own = render(parse(scene(""), dir));
  const Film red = render(parse(scene(R"(, "materials": {"Floor": "red"})"), dir));
  const auto [ownRed, e0] = meanAndError(own, 0);
  const auto [ownGreen, e1] = meanAndError(own, 1);
  const auto [redRed, e2] = meanAndError(red, 0);
  const auto [redGreen, e3] = meanAndError(red, 1);
  EXPECT_NEAR(ownRed, ownGreen, 1e-4);  // the file's grey
  EXPECT_GT(redRed, 5.0 * redGreen);    // the scene's red
  EXPECT_NE(ownRed, redRed);
  const std::string unknown = buildError(parse(scene(R"(, "materials": {"Flor": "red"})"), dir));
  EXPECT_NE(unknown.find("test.json: shapes[0].materials.Flor: the mesh file has no material "
                         "'Flor' (did you mean 'Floor'?)"),
            std::string::npos)
      << unknown;
  // The replacement must be a scene material.
  EXPECT_THROW(parse(scene(R"(, "materials": {"Floor": "blue"})"), dir), InputError);
}

// True if `p` projects inside the image of camera `c` (and lies in front of it).
bool projectsInside(const CameraDesc& c, const glm::vec3& p) {
  const glm::vec3 forward = glm::normalize(c.lookAt - c.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
  const glm::vec3 up = glm::cross(right, forward);
  const glm::vec3 v = p - c.position;
  const float z = glm::dot(v, forward);
  const float tanHalfY = std::tan(glm::radians(c.fovYDegrees) * 0.5f);
  const float tanHalfX = tanHalfY * static_cast<float>(c.width) / static_cast<float>(c.height);
  return z > 0.0f && std::abs(glm::dot(v, right) / z) <= tanHalfX &&
         std::abs(glm::dot(v, up) / z) <= tanHalfY;
}

TEST(GltfSceneRender, ViewerSceneFramesAModelWithoutCameraAndLightsItWithSkyAndSun) {
  TempDir dir;
  GltfSceneFile model;
  model.halfSize = 2.0f;
  model.floorNode = R"(, "translation": [10, 5, -3], "rotation": [0.3, 0.2, 0.1, 0.9274],
                        "scale": [1, 1, 3])";
  const std::string path = model.write(dir.file("model.gltf"));
  const SceneDesc desc = gltfViewerScene(path);
  EXPECT_EQ(desc.camera.width, 640);
  EXPECT_EQ(desc.camera.height, 480);
  ASSERT_EQ(desc.lights.size(), 2u);  // the default sky and sun
  EXPECT_TRUE(std::holds_alternative<EnvironmentLightDesc>(desc.lights[0].kind));
  EXPECT_TRUE(std::holds_alternative<DirectionalLight>(desc.lights[1].kind));
  const Scene scene = buildScene(desc, tex::FilterOptions{});
  EXPECT_FALSE(scene.camera.frameScene);
  const glm::vec3 lo = scene.boundsMin, hi = scene.boundsMax;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y,
                      (corner & 4) ? hi.z : lo.z);
    EXPECT_TRUE(projectsInside(scene.camera, p)) << "corner " << corner;
  }
  // Not a tiny speck either: the bounding sphere's radius spans a good part of the image.
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float distance = glm::length(scene.camera.position - centre);
  const float radius = 0.5f * glm::length(hi - lo);
  EXPECT_LT(distance, 1.2f * radius / std::sin(glm::radians(scene.camera.fovYDegrees) * 0.5f));
}

TEST(GltfSceneRender, ViewerSceneUsesTheFilesCameraAndLights) {
  TempDir dir;
  GltfSceneFile f = cameraFile();
  f.nodes += R"(, {"translation": [0, 3, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}})";
  f.roots.push_back(4);
  f.lights = R"({"type": "point", "intensity": 683})";
  const std::string path = f.write(dir.file("lit.gltf"));
  const SceneDesc desc = gltfViewerScene(path);
  EXPECT_EQ(desc.camera.position, glm::vec3(4, 3, 0));
  EXPECT_EQ(desc.camera.width, 720);  // 480 x aspectRatio 1.5
  ASSERT_EQ(desc.lights.size(), 1u);
  const auto* light = std::get_if<PointLight>(&desc.lights[0].kind);
  ASSERT_NE(light, nullptr);
  EXPECT_EQ(light->position, glm::vec3(0, 3, 0));
  EXPECT_FLOAT_EQ(light->intensity.x, 1.0f);  // 683 cd = 1 W/sr
  // --camera on the viewer scene: the Top camera has no aspect ratio: 640 x 480.
  const SceneDesc top = gltfViewerScene(path, "Top");
  EXPECT_NEAR(top.camera.position.y, 8.0f, 1e-5f);
  EXPECT_EQ(top.camera.width, 640);
  EXPECT_EQ(gltfViewerScene(path, "1").camera.position, top.camera.position);
}

TEST(GltfSceneRender, DirectGlbRenderListsTheFileAsAnInputOfTheCacheKey) {
  TempDir dir;
  test::TexturedQuad quad;
  const std::string glb = quad.write(dir.path(), "quad", test::ImageSource::BufferView);
  const std::vector<std::string> inputs = sceneInputFiles(gltfViewerScene(glb));
  ASSERT_EQ(inputs.size(), 1u);
  EXPECT_EQ(inputs[0], glb);
  // A camera taken from a file no shape loads is an input too.
  cameraFile().write(dir.file("floor.gltf"));
  const SceneDesc desc = parse(R"({"camera": {"gltf": "floor.gltf"}})", dir);
  EXPECT_EQ(sceneInputFiles(desc), std::vector<std::string>{dir.file("floor.gltf")});
}

TEST(GltfSceneRender, CommandLineRendersGltfFilesDirectly) {
  TempDir dir;
  GltfSceneFile withParts = cameraFile();
  withParts.nodes +=
      R"(, {"translation": [0, 3, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}})";
  withParts.roots.push_back(4);
  withParts.lights = R"({"type": "point", "intensity": 2000})";
  const std::string gltf = withParts.write(dir.file("parts.gltf"));
  test::TexturedQuad quad;
  const std::string glb = quad.write(dir.path(), "quad", test::ImageSource::BufferView);
  for (const std::string& model : {gltf, glb}) {
    const std::string out = dir.file("out.exr");
    std::remove(out.c_str());
    const auto r = test::runTessera(
        {"render", model, "-o", out, "--resolution", "32x24", "--spp", "2", "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << model << ": " << r.output;
    EXPECT_TRUE(std::filesystem::exists(out)) << model;
  }
  const auto named = test::runTessera({"render", gltf, "-o", dir.file("top.exr"), "--camera", "Top",
                                       "--resolution", "16x12", "--spp", "1", "--quiet"});
  EXPECT_EQ(named.exitCode, 0) << named.output;
  const auto bad =
      test::runTessera({"render", gltf, "-o", dir.file("bad.exr"), "--camera", "Frnt", "--quiet"});
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_NE(bad.output.find("no camera named 'Frnt'"), std::string::npos) << bad.output;
  // --camera with a scene file: its glTF mesh shape's cameras; none without a glTF file.
  const std::string scene = dir.write("scene.json", R"({"shapes": [{"type": "mesh",
      "file": "parts.gltf"}], "render": {"spp": 1}, "camera": {"resolution": [16, 12]}})");
  const auto sceneCamera =
      test::runTessera({"render", scene, "-o", dir.file("scene.exr"), "--camera", "1", "--quiet"});
  EXPECT_EQ(sceneCamera.exitCode, 0) << sceneCamera.output;
  const auto sceneBad = test::runTessera(
      {"render", scene, "-o", dir.file("scene.exr"), "--camera", "Sid", "--quiet"});
  EXPECT_EQ(sceneBad.exitCode, 2) << sceneBad.output;
  EXPECT_NE(sceneBad.output.find("camera.gltf: no camera named 'Sid'"), std::string::npos)
      << sceneBad.output;
  EXPECT_NE(sceneBad.output.find("did you mean 'Side'?"), std::string::npos) << sceneBad.output;
  const std::string boxes = dir.write("boxes.json", R"({"shapes": [{"type": "box"}]})");
  const auto noGltf = test::runTessera(
      {"render", boxes, "-o", dir.file("boxes.exr"), "--camera", "Side", "--quiet"});
  EXPECT_EQ(noGltf.exitCode, 2) << noGltf.output;
  EXPECT_NE(noGltf.output.find("--camera Side: "), std::string::npos) << noGltf.output;
  const auto noCamera =
      test::runTessera({"render", glb, "-o", dir.file("none.exr"), "--camera", "Side", "--quiet"});
  EXPECT_EQ(noCamera.exitCode, 2) << noCamera.output;
  EXPECT_NE(noCamera.output.find("'Side'"), std::string::npos) << noCamera.output;
}

}  // namespace
}  // namespace tessera
