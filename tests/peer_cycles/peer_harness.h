// The peer test's harness (docs/peer-cycles.md): a case (a glTF model, its lights and options),
// the scene JSON both renderers read, running Tessera and Blender's Cycles, and the region-by-
// region comparison of their images (sky, floor, object, whole image) with noise-derived
// tolerances. Included by the test files of the peer-cycles label.
#pragma once

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "peer_models.h"
#include "test_support.h"

namespace tessera::test {

namespace OIIO = OIIO_NAMESPACE;

constexpr int kWidth = 128, kHeight = 96;
constexpr int kTesseraSpp = 256, kCyclesSpp = 256;
constexpr int kMaxDepth = 4;
// The floor's albedo: its pixels are the ones whose first-hit albedo AOV is exactly this.
constexpr float kFloorAlbedo = 0.5f;
// The whole image's mean colour, per channel, relative to Cycles'.
constexpr double kMeanColourTolerance = 0.03;

// The named channels of an EXR file, as planes of floats.
struct ExrImage {
  int width = 0, height = 0;
  std::vector<std::string> names;
  std::vector<float> pixels;  // interleaved, names.size() per pixel

  float at(int pixel, const std::string& channel) const {
    const auto it = std::find(names.begin(), names.end(), channel);
    return pixels[static_cast<size_t>(pixel) * names.size() +
                  static_cast<size_t>(it - names.begin())];
  }
  bool has(const std::string& channel) const {
    return std::find(names.begin(), names.end(), channel) != names.end();
  }
};

inline ExrImage readExr(const std::string& path) {
  ExrImage image;
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  image.width = spec.width;
  image.height = spec.height;
  image.names = spec.channelnames;
  image.pixels.resize(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
    throw std::runtime_error("cannot read " + path + ": " + in->geterror());
  }
  return image;
}

// Encodes 8-bit RGB (or, with channels 4, RGBA) texels (row-major) as PNG bytes.
inline std::vector<unsigned char> pngBytes(const TempDir& dir, int w, int h,
                                           const std::vector<unsigned char>& rgb,
                                           int channels = 3) {
  const std::string path = dir.file("encode.png");
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, OIIO::ImageSpec(w, h, channels, OIIO::TypeDesc::UINT8)));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb.data()));
  out->close();
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The Blender binary: $TESSERA_BLENDER, else `blender` from the PATH.
inline std::string blender() {
  const char* path = std::getenv("TESSERA_BLENDER");
  return path && *path ? path : "blender";
}

inline bool haveBlender() {
  return std::system(("command -v '" + blender() + "' >/dev/null 2>&1").c_str()) == 0;
}

// Both renderers' seed: $TESSERA_PEER_CYCLES_SEED, else 1 (another seed checks that a
// difference near the tolerance is noise).
inline std::string seed() {
  const char* value = std::getenv("TESSERA_PEER_CYCLES_SEED");
  return value && *value ? value : "1";
}

// Where the test's files go: a temporary folder, or $TESSERA_PEER_CYCLES_KEEP/<model> when set
// (to look at the images afterwards).
inline std::string outputDir(const TempDir& dir, const std::string& model) {
  const char* keep = std::getenv("TESSERA_PEER_CYCLES_KEEP");
  if (!keep) return dir.path();
  const std::string path = std::string(keep) + "/" + model;
  std::filesystem::create_directories(path);
  return path;
}

// The view both renderers use.
const glm::vec3 kEye(0.0f, 1.6f, 4.5f), kTarget(0.0f, 0.55f, 0.0f);
constexpr float kFovY = 35.0f;

inline std::string vec(const glm::vec3& v) {
  return "[" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + "]";
}

// One test model: the glTF, the spheres in it (for the floor's clearance), the lights, and
// optionally a Tessera `diffuse` material that replaces the file's materials in both renderers.
struct PeerCase {
  std::string name;
  PeerModel model;
  std::vector<glm::vec4> spheres;  // centre, radius
  std::string lights;
  std::string lambertOverride;  // a colour's JSON, or empty: the glTF's own materials
  // Floor pixels closer than this many radii to a sphere's vertical axis are not compared
  // (0: the whole floor): the light a sphere reflects onto the floor differs as its BSDF
  // does, and falls off as (radius / distance)^3.
  float floorClearance = 4.0f;
  // Only floor points with z at least this are compared (the pixel centre's point on the floor).
  float floorMinZ = -1e30f;
  std::vector<std::string> tesseraOptions;  // extra `tessera render` options
  std::vector<std::string> cyclesOptions;   // extra render_cycles.py options
  // The camera and the KHR_lights_punctual lights come from model.glb in both renderers (the
  // scene's `camera: {gltf}` and the shape's `import_lights`; Blender's importer for Cycles).
  bool gltfCameraAndLights = false;
  int maxDepth = kMaxDepth;
  // The object is the same model in both renderers (Lambert), so its pixels are compared too.
  bool objectIsLambert = false;

  void addSphere(const glm::vec3& centre, float radius, int material) {
    model.primitives.push_back(uvSphere(centre, radius, material));
    spheres.emplace_back(centre, radius);
  }
};

// The Tessera scene both renderers read: camera, the model and the floor, and the lights.
inline std::string sceneJson(const PeerCase& c) {
  std::string materials =
      R"("floor": {"type": "diffuse", "base_color": )" + std::to_string(kFloorAlbedo) + "}";
  const std::string lights = c.gltfCameraAndLights ? R"(, "import_lights": true)" : "";
  std::string model = R"({"type": "mesh", "file": "model.glb")" + lights + "}";
  if (!c.lambertOverride.empty()) {
    materials += R"(, "object": {"type": "diffuse", "base_color": )" + c.lambertOverride + "}";
    model = R"({"type": "mesh", "file": "model.glb", "material": "object")" + lights + "}";
  }
  const std::string view = c.gltfCameraAndLights
                               ? R"("gltf": "model.glb")"
                               : R"("position": )" + vec(kEye) + R"(, "look_at": )" + vec(kTarget) +
                                     R"(, "up": [0, 1, 0], "fov_y": )" + std::to_string(kFovY);
  return R"({
  "camera": {)" +
         view + R"(, "resolution": [)" + std::to_string(kWidth) + ", " + std::to_string(kHeight) +
         R"(]},
  "render": {"max_depth": )" +
         std::to_string(c.maxDepth) + R"(},
  "output": {"aovs": ["beauty", "albedo", "depth"]},
  "materials": {)" +
         materials + R"(},
  "shapes": [)" +
         model + R"(, {"type": "mesh", "file": "floor.glb", "material": "floor"}],
  "lights": [)" +
         c.lights + "]\n}\n";
}

inline constexpr const char* kSun =
    R"({"type": "directional", "direction": [-0.35, -0.8, -0.5], "irradiance": [2.4, 2.3, 2.1]})";
inline constexpr const char* kSky = R"({"type": "environment", "radiance": [0.25, 0.3, 0.4]})";

// Where the centre of pixel (x, y)'s view ray meets the floor (y = 0); false above the horizon.
inline bool floorPoint(int x, int y, glm::vec3& p) {
  const glm::vec3 forward = glm::normalize(kTarget - kEye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, forward);
  const float tanY = std::tan(glm::radians(kFovY) * 0.5f), tanX = tanY * kWidth / kHeight;
  const float sx = 2.0f * (static_cast<float>(x) + 0.5f) / kWidth - 1.0f;
  const float sy = 1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / kHeight;
  const glm::vec3 d = forward + sx * tanX * right + sy * tanY * up;
  if (d.y >= 0.0f) return false;
  p = kEye - (kEye.y / d.y) * d;
  return true;
}

// Per-channel statistics of the differences Tessera - Cycles over a set of pixels.
struct RegionStats {
  std::string name;
  int pixels = 0;
  double tessera[3] = {0, 0, 0}, cycles[3] = {0, 0, 0}, meanDiff[3] = {0, 0, 0},
         stdErr[3] = {0, 0, 0};
};

inline RegionStats compareRegion(const std::string& name, const ExrImage& ours,
                                 const ExrImage& theirs, const std::vector<int>& pixels) {
  RegionStats s;
  s.name = name;
  s.pixels = static_cast<int>(pixels.size());
  const char* channels[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) {
    double sumT = 0, sumC = 0, sumD = 0, sumD2 = 0;
    for (int p : pixels) {
      const double t = ours.at(p, channels[c]), y = theirs.at(p, channels[c]);
      sumT += t;
      sumC += y;
      sumD += t - y;
      sumD2 += (t - y) * (t - y);
    }
    const double n = std::max<double>(1.0, static_cast<double>(pixels.size()));
    s.tessera[c] = sumT / n;
    s.cycles[c] = sumC / n;
    s.meanDiff[c] = sumD / n;
    s.stdErr[c] = std::sqrt(std::max(0.0, sumD2 / n - s.meanDiff[c] * s.meanDiff[c]) / n);
  }
  return s;
}

// The mean difference in standard errors (0 when both are at the float rounding level).
inline double zScore(const RegionStats& s, int c) {
  const double rounding = 1e-5 * std::abs(s.cycles[c]);
  return std::abs(s.meanDiff[c]) <= rounding ? 0.0
                                             : s.meanDiff[c] / std::max(s.stdErr[c], rounding);
}

inline void print(const std::string& model, const RegionStats& s) {
  std::printf(
      "peer-cycles %-8s %-6s %5d px  Tessera %.4f %.4f %.4f  Cycles %.4f %.4f %.4f  "
      "diff %+.2f%% %+.2f%% %+.2f%%  z %+.1f %+.1f %+.1f\n",
      model.c_str(), s.name.c_str(), s.pixels, s.tessera[0], s.tessera[1], s.tessera[2],
      s.cycles[0], s.cycles[1], s.cycles[2], 100 * s.meanDiff[0] / s.cycles[0],
      100 * s.meanDiff[1] / s.cycles[1], 100 * s.meanDiff[2] / s.cycles[2], zScore(s, 0),
      zScore(s, 1), zScore(s, 2));
}

// Within 4 standard errors; plus float rounding (the sky's pixels are exact up to the last
// bits of each renderer's float sums, so their standard error is ~0).
inline void expectWithinNoise(const std::string& model, const RegionStats& s) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_LT(std::abs(s.meanDiff[c]), 4.0 * s.stdErr[c] + 1e-5 * s.cycles[c])
        << model << " " << s.name << " channel " << c << ": Tessera " << s.tessera[c] << ", Cycles "
        << s.cycles[c] << ", standard error " << s.stdErr[c];
  }
}

inline void renderBoth(const PeerCase& c, const std::string& dir) {
  c.model.writeGlb(dir + "/model.glb");
  PeerModel floor;
  floor.primitives = {floorQuad(6.0f, 0)};
  floor.materials = {R"({"name": "floor"})"};
  floor.writeGlb(dir + "/floor.glb");
  const std::string scene = dir + "/scene.json";
  std::ofstream(scene) << sceneJson(c);
  std::vector<std::string> args = {
      "render", scene,  "-o",     dir + "/tessera.exr", "--spp", std::to_string(kTesseraSpp),
      "--seed", seed(), "--quiet"};
  args.insert(args.end(), c.tesseraOptions.begin(), c.tesseraOptions.end());
  const CommandResult t = runTessera(args);
  ASSERT_EQ(t.exitCode, 0) << t.output;
  std::string cycles = "'" + blender() + "' -b --factory-startup --python-exit-code 1 --python '" +
                       std::string(TESSERA_SOURCE_DIR) +
                       "/tests/peer_cycles/render_cycles.py' -- '" + scene + "' '" + dir +
                       "/cycles.exr' --spp " + std::to_string(kCyclesSpp) + " --seed " + seed();
  for (const std::string& option : c.cyclesOptions) cycles += " " + option;
  cycles += " > '" + dir + "/blender.log' 2>&1";
  ASSERT_EQ(std::system(cycles.c_str()), 0) << "blender failed, see " << dir << "/blender.log";
}

// Renders the case with both renderers and compares them.
inline void runPeer(const PeerCase& c) {
  if (!haveBlender()) {
    GTEST_SKIP() << "no " << blender()
                 << " (Debian package `blender`, or $TESSERA_BLENDER): peer test skipped";
  }
  TempDir tmp;
  const std::string dir = outputDir(tmp, c.name);
  ASSERT_NO_FATAL_FAILURE(renderBoth(c, dir));
  const ExrImage ours = readExr(dir + "/tessera.exr");
  const ExrImage theirs = readExr(dir + "/cycles.exr");
  ASSERT_EQ(theirs.width, kWidth);
  ASSERT_EQ(theirs.height, kHeight);
  ASSERT_TRUE(ours.has("albedo.R") && ours.has("depth.Z"));
  std::vector<int> sky, floor, object, all;
  for (int p = 0; p < kWidth * kHeight; ++p) {
    all.push_back(p);
    glm::vec3 onFloor(0.0f);
    if (ours.at(p, "depth.Z") == 0.0f) {
      sky.push_back(p);  // every sample missed
    } else if (ours.at(p, "albedo.R") == kFloorAlbedo && ours.at(p, "albedo.G") == kFloorAlbedo &&
               ours.at(p, "albedo.B") == kFloorAlbedo) {
      // Every sample hit the floor (the objects have other albedos).
      const bool below = floorPoint(p % kWidth, p / kWidth, onFloor);
      bool clear = below && onFloor.z >= c.floorMinZ;
      for (const glm::vec4& s : c.spheres) {
        if (!below) break;
        const float d = glm::length(glm::vec2(onFloor.x - s.x, onFloor.z - s.z));
        clear = clear && d >= c.floorClearance * s.w;
      }
      if (clear) floor.push_back(p);
    } else {
      object.push_back(p);
    }
  }
  const RegionStats skyStats = compareRegion("sky", ours, theirs, sky);
  const RegionStats floorStats = compareRegion("floor", ours, theirs, floor);
  const RegionStats objectStats = compareRegion("object", ours, theirs, object);
  const RegionStats image = compareRegion("image", ours, theirs, all);
  for (const RegionStats* s : {&skyStats, &floorStats, &objectStats, &image}) print(c.name, *s);
  ASSERT_GT(sky.size(), 1000u);
  ASSERT_GT(floor.size(), 1000u);
  expectWithinNoise(c.name, skyStats);
  expectWithinNoise(c.name, floorStats);
  if (!c.lambertOverride.empty() || c.objectIsLambert) expectWithinNoise(c.name, objectStats);
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_LT(std::abs(image.meanDiff[ch]), kMeanColourTolerance * image.cycles[ch])
        << c.name << " mean colour, channel " << ch << ": Tessera " << image.tessera[ch]
        << ", Cycles " << image.cycles[ch];
  }
}

inline constexpr const char* kOrange = R"({"name": "orange", "pbrMetallicRoughness": {
    "baseColorFactor": [0.8, 0.35, 0.2, 1], "metallicFactor": 0, "roughnessFactor": 1}})";

}  // namespace tessera::test
