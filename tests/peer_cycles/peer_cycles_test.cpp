// Peer test against Blender Cycles (label: peer-cycles). Each test model (a glTF built here)
// stands on a floor, lit by a sun and a uniform sky (and sometimes a point light or its own
// emission), and is rendered by Tessera (`tessera render`) and by Cycles (Debian's blender
// running tests/peer_cycles/render_cycles.py, which imports the same files with Blender's own
// glTF importer and reads the camera and lights from the same scene JSON). docs/peer-cycles.md
// says what is compared and why:
// - regions where both renderers evaluate the same model must agree within noise: the mean of
//   the per-pixel differences is within 4 standard errors of zero, per channel (pixels are
//   independent estimates in both renderers, so the spread of the differences gives the
//   standard error). These are the sky seen directly, the Lambertian floor (a Tessera
//   `diffuse` material, a Cycles Diffuse BSDF of roughness 0) away from the glTF objects,
//   whose light it would otherwise receive, and every pixel of the control model whose sphere
//   is Lambertian in both;
// - the glTF materials (Tessera's principled model, the glTF specification's BRDF, vs Cycles'
//   Principled BSDF, whose diffuse lobe is Disney's retro-reflective one and whose specular
//   lobe is added without taking energy from the diffuse) are compared through the image's
//   mean colour, which must agree within a few percent per channel; the object region's
//   difference is printed.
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

#include <glm/gtc/quaternion.hpp>

#include "peer_models.h"
#include "test_support.h"

namespace tessera::test {
namespace {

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

ExrImage readExr(const std::string& path) {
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
std::vector<unsigned char> pngBytes(const TempDir& dir, int w, int h,
                                    const std::vector<unsigned char>& rgb, int channels = 3) {
  const std::string path = dir.file("encode.png");
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, OIIO::ImageSpec(w, h, channels, OIIO::TypeDesc::UINT8)));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb.data()));
  out->close();
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The Blender binary: $TESSERA_BLENDER, else `blender` from the PATH.
std::string blender() {
  const char* path = std::getenv("TESSERA_BLENDER");
  return path && *path ? path : "blender";
}

bool haveBlender() {
  return std::system(("command -v '" + blender() + "' >/dev/null 2>&1").c_str()) == 0;
}

// Both renderers' seed: $TESSERA_PEER_CYCLES_SEED, else 1 (another seed checks that a
// difference near the tolerance is noise).
std::string seed() {
  const char* value = std::getenv("TESSERA_PEER_CYCLES_SEED");
  return value && *value ? value : "1";
}

// Where the test's files go: a temporary folder, or $TESSERA_PEER_CYCLES_KEEP/<model> when set
// (to look at the images afterwards).
std::string outputDir(const TempDir& dir, const std::string& model) {
  const char* keep = std::getenv("TESSERA_PEER_CYCLES_KEEP");
  if (!keep) return dir.path();
  const std::string path = std::string(keep) + "/" + model;
  std::filesystem::create_directories(path);
  return path;
}

// The view both renderers use.
const glm::vec3 kEye(0.0f, 1.6f, 4.5f), kTarget(0.0f, 0.55f, 0.0f);
constexpr float kFovY = 35.0f;

std::string vec(const glm::vec3& v) {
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
std::string sceneJson(const PeerCase& c) {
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

const char* kSun =
    R"({"type": "directional", "direction": [-0.35, -0.8, -0.5], "irradiance": [2.4, 2.3, 2.1]})";
const char* kSky = R"({"type": "environment", "radiance": [0.25, 0.3, 0.4]})";

// Where the centre of pixel (x, y)'s view ray meets the floor (y = 0); false above the horizon.
bool floorPoint(int x, int y, glm::vec3& p) {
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

RegionStats compareRegion(const std::string& name, const ExrImage& ours, const ExrImage& theirs,
                          const std::vector<int>& pixels) {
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
double zScore(const RegionStats& s, int c) {
  const double rounding = 1e-5 * std::abs(s.cycles[c]);
  return std::abs(s.meanDiff[c]) <= rounding ? 0.0
                                             : s.meanDiff[c] / std::max(s.stdErr[c], rounding);
}

void print(const std::string& model, const RegionStats& s) {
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
void expectWithinNoise(const std::string& model, const RegionStats& s) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_LT(std::abs(s.meanDiff[c]), 4.0 * s.stdErr[c] + 1e-5 * s.cycles[c])
        << model << " " << s.name << " channel " << c << ": Tessera " << s.tessera[c] << ", Cycles "
        << s.cycles[c] << ", standard error " << s.stdErr[c];
  }
}

void renderBoth(const PeerCase& c, const std::string& dir) {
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
void runPeer(const PeerCase& c) {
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

const char* kOrange = R"({"name": "orange", "pbrMetallicRoughness": {
    "baseColorFactor": [0.8, 0.35, 0.2, 1], "metallicFactor": 0, "roughnessFactor": 1}})";

// Control: the sphere is Lambertian in both renderers, so every pixel must agree within
// noise — camera, glTF geometry, sun, sky and bounces, without the BSDF models' differences.
TEST(PeerCycles, LambertControl) {
  PeerCase c;
  c.name = "lambert";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  c.model.materials = {kOrange};
  c.lights = std::string(kSun) + "," + kSky;
  c.lambertOverride = "[0.8, 0.35, 0.2]";
  c.floorClearance = 0.0f;
  runPeer(c);
}

// (a) The glTF's own material: a rough dielectric (metallic 0, roughness 1), orange.
TEST(PeerCycles, DiffuseSphere) {
  PeerCase c;
  c.name = "diffuse";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  c.model.materials = {kOrange};
  c.lights = std::string(kSun) + "," + kSky;
  runPeer(c);
}

// (b) A rough gold metal (metallic 1, roughness 0.3) and a blue dielectric (roughness 0.5),
// with a point light as well.
TEST(PeerCycles, MetalAndRoughDielectric) {
  PeerCase c;
  c.name = "metal";
  c.addSphere({-0.6f, 0.5f, 0}, 0.5f, 0);
  c.addSphere({0.6f, 0.5f, 0}, 0.5f, 1);
  c.model.materials = {
      R"({"name": "gold", "pbrMetallicRoughness": {"baseColorFactor": [0.95, 0.7, 0.35, 1],
          "metallicFactor": 1, "roughnessFactor": 0.3}})",
      R"({"name": "blue", "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.35, 0.8, 1],
          "metallicFactor": 0, "roughnessFactor": 0.5}})"};
  c.lights = std::string(kSun) + "," + kSky +
             R"(, {"type": "point", "position": [1.5, 2.0, 2.0], "intensity": [3, 3, 3]})";
  runPeer(c);
}

// (c) A base colour texture (an embedded PNG, sRGB) times the factor, metallic 0 roughness 0.6.
// Nearest-texel lookups in both renderers (the glTF sampler's NEAREST filters, which Blender's
// importer turns into 'Closest' interpolation, and Tessera's `--filter point`): Cycles
// interpolates 8-bit sRGB images before decoding them to linear, Tessera after, so their
// bilinear blends between texels of different colours differ (by 30 % in red on this checker).
TEST(PeerCycles, TexturedBaseColour) {
  TempDir tmp;
  PeerCase c;
  c.name = "textured";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  std::vector<unsigned char> rgb;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool odd = (x + y) % 2 != 0;
      rgb.insert(rgb.end(), {static_cast<unsigned char>(odd ? 230 : 40),
                             static_cast<unsigned char>(odd ? 200 : 120),
                             static_cast<unsigned char>(odd ? 60 : 180)});
    }
  }
  c.model.images = {pngBytes(tmp, 8, 8, rgb)};
  c.model.samplers = {R"({"magFilter": 9728, "minFilter": 9728})"};
  c.model.textures = {R"({"source": 0, "sampler": 0})"};
  c.model.materials = {R"({"name": "checker", "pbrMetallicRoughness": {
      "baseColorFactor": [1, 0.9, 0.9, 1], "baseColorTexture": {"index": 0},
      "metallicFactor": 0, "roughnessFactor": 0.6}})"};
  c.lights = std::string(kSun) + "," + kSky;
  c.tesseraOptions = {"--filter", "point"};
  runPeer(c);
}

// (e) A metallic-roughness texture (linear: B metallic, G roughness) in vertical stripes of
// gold metal at roughness 0.3 and dielectric at roughness 0.7, nearest-texel as in (c).
TEST(PeerCycles, MetallicRoughnessTexture) {
  TempDir tmp;
  PeerCase c;
  c.name = "mr-tex";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  std::vector<unsigned char> rgb;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool metal = x % 2 == 0;
      rgb.insert(rgb.end(), {0, static_cast<unsigned char>(metal ? 77 : 179),
                             static_cast<unsigned char>(metal ? 255 : 0)});
    }
  }
  c.model.images = {pngBytes(tmp, 8, 8, rgb)};
  c.model.samplers = {R"({"magFilter": 9728, "minFilter": 9728})"};
  c.model.textures = {R"({"source": 0, "sampler": 0})"};
  c.model.materials = {R"({"name": "striped", "pbrMetallicRoughness": {
      "baseColorFactor": [0.9, 0.6, 0.3, 1], "metallicRoughnessTexture": {"index": 0}}})"};
  c.lights = std::string(kSun) + "," + kSky;
  c.tesseraOptions = {"--filter", "point"};
  runPeer(c);
}

// (d) Emission (emissiveFactor x KHR_materials_emissive_strength) lighting the floor under a
// dim sky; the emitter's base colour is black, so its BSDFs barely matter and the whole floor
// is compared: next-event estimation towards emissive triangles against Cycles' light sampling.
TEST(PeerCycles, Emissive) {
  PeerCase c;
  c.name = "emissive";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  c.model.materials = {R"({"name": "lamp", "pbrMetallicRoughness": {
      "baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0, "roughnessFactor": 1},
      "emissiveFactor": [1, 0.5, 0.2],
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 3}}})"};
  c.model.extensionsUsed = {"KHR_materials_emissive_strength"};
  c.lights = R"({"type": "environment", "radiance": [0.05, 0.06, 0.08]})";
  c.floorClearance = 0.0f;
  runPeer(c);
}

// A glTF node rotation (quaternion x, y, z, w) turning the node's -Z towards `forward`, with its
// +Y as near the world's +Y as possible: how a glTF camera or light is aimed.
std::string aimRotation(const glm::vec3& forward) {
  const glm::vec3 back = -glm::normalize(forward);
  const glm::vec3 hint = std::abs(back.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  const glm::vec3 right = glm::normalize(glm::cross(hint, back));
  const glm::quat q = glm::quat_cast(glm::mat3(right, glm::cross(back, right), back));
  return "[" + std::to_string(q.x) + ", " + std::to_string(q.y) + ", " + std::to_string(q.z) +
         ", " + std::to_string(q.w) + "]";
}

// (f) The camera and the lights read from the glTF by both renderers: a perspective camera at
// the test's view, a directional light in lux and a point light in candela
// (KHR_lights_punctual), which Tessera converts with 683 lm/W (docs/gltf.md, "Units") and
// Blender's importer with its PBR_WATTS_TO_LUMENS = 683; the sphere is Lambertian in both, so
// every region is compared. The point light is far (8.6 units from the floor's centre): Blender's
// importer leaves a new light's radius at its 0.25 default, and Cycles' disk of radius r then
// gives d^2 / (d^2 + r^2) of the point's irradiance, 0.1 % there (of the point light's share).
TEST(PeerCycles, GltfCameraAndLights) {
  PeerCase c;
  c.name = "gltf-lights";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  c.model.materials = {kOrange};
  c.model.cameras = {R"({"type": "perspective", "perspective": {"yfov": )" +
                     std::to_string(glm::radians(kFovY)) +
                     R"(, "aspectRatio": 1.3333333, "znear": 0.01}})"};
  c.model.punctualLights = {R"({"type": "directional", "intensity": )" +
                                std::to_string(683.0 * 2.4) +
                                R"(, "color": [1, 0.9583333, 0.875]})",
                            R"({"type": "point", "intensity": )" + std::to_string(683.0 * 60.0) +
                                R"(, "color": [1, 0.9, 0.8]})"};
  c.model.extensionsUsed = {"KHR_lights_punctual"};
  c.model.extraNodes = {
      R"({"camera": 0, "translation": )" + vec(kEye) + R"(, "rotation": )" +
          aimRotation(kTarget - kEye) + "}",
      R"({"extensions": {"KHR_lights_punctual": {"light": 0}}, "rotation": )" +
          aimRotation({-0.35f, -0.8f, -0.5f}) + "}",
      R"({"extensions": {"KHR_lights_punctual": {"light": 1}}, "translation": [3, 7, 4]})"};
  c.gltfCameraAndLights = true;
  c.lights = kSky;
  c.lambertOverride = "[0.8, 0.35, 0.2]";
  c.floorClearance = 0.0f;
  runPeer(c);
}

// (g) alphaMode MASK: a horizontal grey quad above the floor whose base colour texture's alpha
// is a sharp pattern (stripes of 0 and 255, nearest-texel in both), casting a striped shadow.
// Tessera removes the masked-out hits for every ray (docs/gltf.md, "How alpha is applied");
// Blender's importer sets blend_method CLIP (an EEVEE setting) and links the texture's alpha to
// the Principled BSDF's Alpha, which Cycles renders as transparency: binary here, so the same
// cut-out. Direct lighting only (max_depth 1, Cycles 0 bounces; transparent bounces are
// counted apart in Cycles): the floor, seen through and around the quad, lit by the sun and
// the sky both partly blocked by the quad, is then the same model and compared whole.
TEST(PeerCycles, AlphaMask) {
  TempDir tmp;
  PeerCase c;
  c.name = "alpha-mask";
  c.model.primitives = {horizontalQuad(0.9f, 0.6f, 0)};
  std::vector<unsigned char> rgba;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool solid = x % 3 == 0 || y == 2;
      rgba.insert(rgba.end(), {150, 150, 150, static_cast<unsigned char>(solid ? 255 : 0)});
    }
  }
  c.model.images = {pngBytes(tmp, 8, 8, rgba, 4)};
  c.model.samplers = {R"({"magFilter": 9728, "minFilter": 9728})"};
  c.model.textures = {R"({"source": 0, "sampler": 0})"};
  c.model.materials = {R"({"name": "stencil", "alphaMode": "MASK", "doubleSided": true,
      "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
      "metallicFactor": 0, "roughnessFactor": 1}})"};
  c.lights =
      std::string(
          R"({"type": "directional", "direction": [0.2, -0.7, 0.6], "irradiance": [2.4, 2.3, 2.1]})") +
      "," + kSky;
  c.maxDepth = 1;
  c.floorClearance = 0.0f;
  c.tesseraOptions = {"--filter", "point"};
  runPeer(c);
}

// (h) A tangent-space normal map (linear PNG, OpenGL +Y green, nearest-texel) on a sphere
// without TANGENT: Tessera generates MikkTSpace-style per-vertex tangents, Blender's importer
// links a Normal Map node in tangent space, whose tangents Cycles takes from MikkTSpace. The
// texels tilt the normal by 24 degrees in four directions (+-tangent x +-bitangent), so a
// wrong handedness or green convention shows. The material is Lambert in both: Tessera's
// principled material with metallic 0 and KHR_materials_specular factor 0 is exactly Lambert,
// and render_cycles.py's --lambert-principled swaps each imported Principled BSDF for a Diffuse
// BSDF of roughness 0 with the same base colour and Normal input; every region is compared.
TEST(PeerCycles, NormalMap) {
  TempDir tmp;
  PeerCase c;
  c.name = "normal-map";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  std::vector<unsigned char> rgb;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const glm::vec3 n =
          glm::normalize(glm::vec3(x % 2 ? 0.32f : -0.32f, y % 2 ? 0.32f : -0.32f, 1.0f));
      for (int i = 0; i < 3; ++i) {
        rgb.push_back(static_cast<unsigned char>(std::lround((n[i] * 0.5f + 0.5f) * 255.0f)));
      }
    }
  }
  c.model.images = {pngBytes(tmp, 8, 8, rgb)};
  c.model.samplers = {R"({"magFilter": 9728, "minFilter": 9728})"};
  c.model.textures = {R"({"source": 0, "sampler": 0})"};
  c.model.materials = {R"({"name": "bumpy", "normalTexture": {"index": 0},
      "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.35, 0.2, 1],
      "metallicFactor": 0, "roughnessFactor": 1},
      "extensions": {"KHR_materials_specular": {"specularFactor": 0}}})"};
  c.model.extensionsUsed = {"KHR_materials_specular"};
  c.lights = std::string(kSun) + "," + kSky;
  c.floorClearance = 0.0f;
  c.objectIsLambert = true;
  c.tesseraOptions = {"--filter", "point"};
  c.cyclesOptions = {"--lambert-principled"};
  runPeer(c);
}

// (i) An emissive texture (sRGB, nearest-texel) times emissiveFactor x
// KHR_materials_emissive_strength on a black upright panel facing the camera, standing on the
// floor it lights, under a dim sky. Tessera's area lights are one-sided (the front emits) and
// Cycles' mesh emission two-sided: the floor behind the panel (z < 0) sees its back, so only
// floor points at least 0.25 in front of it are compared (a pixel's footprint on the floor is
// ~0.15 deep there), and the back stays out of view.
// Tessera evaluates the texture where next-event estimation samples the panel (docs/gltf.md),
// Cycles through the importer's Emission input. Direct lighting only, so the floor is the same
// model and compared whole. The factor is grey: Blender 3.4's importer puts a grey factor into
// the Emission Strength, but links a coloured one's Multiply node by its disabled float output
// (`outputs[0]`, io_scene_gltf2 gltf2_blender_pbrMetallicRoughness.py `emission`), so a
// textured emitter with a coloured factor emits nothing in Blender (docs/peer-cycles.md).
// The panel's triangulation matters to Cycles 3.4, not to Tessera: split along the other
// diagonal, Cycles' floor is 3.6 % too red and 3.0 % too little blue against the closed form
// (docs/peer-cycles.md, "The emissive texture case"), Tessera's within 0.3 % in both splits.
TEST(PeerCycles, EmissiveTexture) {
  TempDir tmp;
  PeerCase c;
  c.name = "emissive-tex";
  c.model.primitives = {verticalQuad({0, 0.55f, 0}, 0.5f, 0)};
  c.floorMinZ = 0.25f;
  std::vector<unsigned char> rgb;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const bool warm = x < 2;
      const bool bright = (x + y) % 2 == 0;
      rgb.insert(rgb.end(), {static_cast<unsigned char>(warm ? 255 : 60),
                             static_cast<unsigned char>(bright ? 200 : 90),
                             static_cast<unsigned char>(warm ? 40 : 255)});
    }
  }
  c.model.images = {pngBytes(tmp, 4, 4, rgb)};
  c.model.samplers = {R"({"magFilter": 9728, "minFilter": 9728})"};
  c.model.textures = {R"({"source": 0, "sampler": 0})"};
  c.model.materials = {R"({"name": "panel", "pbrMetallicRoughness": {
      "baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0, "roughnessFactor": 1},
      "emissiveTexture": {"index": 0}, "emissiveFactor": [0.9, 0.9, 0.9],
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}})"};
  c.model.extensionsUsed = {"KHR_materials_emissive_strength"};
  c.lights = R"({"type": "environment", "radiance": [0.05, 0.06, 0.08]})";
  c.maxDepth = 1;
  c.floorClearance = 0.0f;
  c.tesseraOptions = {"--filter", "point"};
  runPeer(c);
}

}  // namespace
}  // namespace tessera::test
