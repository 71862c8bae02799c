// Scene-file and command-line hardening (labels: scene-errors, hardening): numbers out of the
// range of the type they are stored in, camera and transform values the ray tracer cannot
// represent, thread counts, duplicate keys, deep nesting, huge values and paths. Each bad input
// is generated here and given to the CLI under a time and address-space bound; it must exit
// with code 2 and a short message naming the file and the JSON path (or line:column), never
// crash. Valid-but-large inputs must render.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "gltf_scene_files.h"
#include "tessera/renderer/render/aov.h"
#include "test_support.h"

namespace tessera::test {
namespace {

const RunLimits kLimits{20, 4096};

// What every scene below adds so that, were its one bad value accepted, it would render.
const std::string kRest =
    R"("shapes": [{"type": "sphere"}],
       "lights": [{"type": "point", "position": [0, 3, 3], "intensity": 10}])";

struct SceneRun {
  LimitedResult result;
  std::string file;
};

// Writes `json` to a scene file and renders it (tiny image, one sample).
SceneRun renderScene(const TempDir& dir, const std::string& json,
                     const std::string& name = "s.json") {
  const std::string file = dir.write(name, json);
  return {runTesseraLimited({"render", file, "-o", dir.file("out.exr"), "--spp", "1",
                             "--resolution", "16x16", "-q"},
                            kLimits),
          file};
}

// Exit 2, within the bounds, every expected piece in the message, and a short message.
void expectInputError(const SceneRun& run, const std::vector<std::string>& expected) {
  EXPECT_FALSE(run.result.timedOut);
  EXPECT_EQ(run.result.exitCode, 2) << run.result.output.substr(0, 2000);
  EXPECT_NE(run.result.output.find(run.file), std::string::npos) << run.result.output;
  for (const auto& e : expected)
    EXPECT_NE(run.result.output.find(e), std::string::npos)
        << "missing '" << e << "' in: " << run.result.output.substr(0, 2000);
}

std::string camera(const std::string& keys) {
  return R"({"camera": {)" + keys + "}, " + kRest + "}";
}

// One bad scene: its text and the pieces its message must contain.
struct BadScene {
  const char* name;
  std::string json;
  std::vector<std::string> expected;
};

void PrintTo(const BadScene& bad, std::ostream* os) {
  *os << bad.name;
}

std::string shapeTransform(const std::string& transform) {
  return R"({"shapes": [{"type": "sphere", "transform": {)" + transform + "}}]}";
}

std::string render(const std::string& keys) {
  return R"({"render": {)" + keys + "}, " + kRest + "}";
}

const std::vector<BadScene> kBadScenes = {
    // Numbers checked in the type they are stored in, before the conversion.
    {"LookAtFiniteAsDoubleInfiniteAsFloat",
     camera(R"("look_at": [-1e308, 0, 0])"),
     {"camera.look_at[0]", "out of range for a 32-bit float"}},
    {"FovOutOfFloatRange",
     camera(R"("fov_y": 1e300)"),
     {"camera.fov_y", "out of range for a 32-bit float"}},
    {"IorOutOfFloatRange",
     R"({"materials": {"m": {"type": "dielectric", "ior": 1e39}},
         "shapes": [{"type": "sphere", "material": "m"}]})",
     {"materials.m.ior", "out of range for a 32-bit float"}},
    {"ResolutionBeyondInt",
     camera(R"("resolution": [1e30, 16])"),
     {"camera.resolution", "1..32768"}},
    {"SppBeyondInt", render(R"("spp": 1e30)"), {"render.spp", "out of range for a 32-bit integer"}},
    {"FractionalMaxDepth",
     render(R"("max_depth": 2.5)"),
     {"render.max_depth", "expected an integer"}},
    {"SeedTwoToTheSixtyFour",
     render(R"("seed": 18446744073709551616)"),
     {"render.seed", "0..18446744073709551615"}},
    {"SeedHuge", render(R"("seed": 1e30)"), {"render.seed", "0..18446744073709551615"}},
    {"SeedFractional", render(R"("seed": 0.5)"), {"render.seed", "0..18446744073709551615"}},
    {"SeedNegative", render(R"("seed": -1)"), {"render.seed", "0..18446744073709551615"}},
    // Camera values the ray tracer cannot represent: these aborted inside Embree's ray-validity
    // assertion before they were bounded.
    {"CameraPositionBeyondEmbree",
     camera(R"("position": [2e18, 0, 5])"),
     {"camera.position", "within +-1e7"}},
    {"CameraLookAtFar", camera(R"("look_at": [-1e30, 0, 0])"), {"camera.look_at", "within +-1e7"}},
    {"ApertureBeyondEmbree", camera(R"("aperture": 1e19)"), {"camera.aperture", "0..1e7"}},
    {"FocusDistanceFar", camera(R"("focus_distance": 1e20)"), {"camera.focus_distance", "0..1e7"}},
    {"CameraUpHuge", camera(R"("up": [0, 1e30, 0])"), {"camera.up", "within +-1e7"}},
    {"FovStraightAngle", camera(R"("fov_y": 180)"), {"camera.fov_y", "(0, 180)"}},
    {"UpAlongTheView",
     camera(R"("position": [0, 0, 5], "up": [0, 0, 1])"),
     {"camera.up", "parallel"}},
    // Transforms and lights.
    {"TranslationFar",
     shapeTransform(R"("position": [1e8, 0, 0])"),
     {"shapes[0].transform.position", "within +-1e7"}},
    {"ScaleHuge",
     shapeTransform(R"("scale": [1e30, 1, 1])"),
     {"shapes[0].transform.scale", "within +-1e7"}},
    {"MatrixEntryHuge",
     shapeTransform(R"("matrix": [1,0,0,1e20, 0,1,0,0, 0,0,1,0, 0,0,0,1])"),
     {"shapes[0].transform.matrix", "within +-1e7"}},
    {"PointLightFar",
     R"({"lights": [{"type": "point", "position": [0, 1e19, 0], "intensity": 1}]})",
     {"lights[0].position", "within +-1e7"}},
    {"DirectionWhoseLengthOverflows",
     R"({"lights": [{"type": "directional", "direction": [1e38, 1e38, 0], "irradiance": 1}]})",
     {"lights[0].direction", "within +-1e7"}},
    {"EmissionProductOverflows",
     R"({"materials": {"m": {"type": "emissive", "emission": 1e30, "emission_strength": 1e30}}})",
     {"materials.m.emission_strength", "float range"}},
    // render.threads bounded like --threads (these segfaulted in TBB's observer teardown).
    {"ThreadsHundredMillion", render(R"("threads": 100000000)"), {"render.threads", "0..4096"}},
    {"ThreadsIntMax", render(R"("threads": 2147483647)"), {"render.threads", "0..4096"}},
    {"ThreadsJustAbove", render(R"("threads": 4097)"), {"render.threads", "0..4096"}},
};

class HardeningBadScene : public ::testing::TestWithParam<BadScene> {};

TEST_P(HardeningBadScene, ExitsWithCodeTwoNamingThePath) {
  TempDir dir;
  expectInputError(renderScene(dir, GetParam().json), GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(Scenes, HardeningBadScene, ::testing::ValuesIn(kBadScenes),
                         [](const auto& info) { return std::string(info.param.name); });

// The largest values inside the bounds render.
TEST(HardeningParser, ValuesAtTheBoundsRender) {
  TempDir dir;
  const SceneRun run = renderScene(dir, R"({"render": {"seed": 18446744073709551615, "threads": 2},
               "camera": {"position": [0, 0, 1e7], "aperture": 1e7, "resolution": [8, 8]},)" +
                                            kRest + "}");
  EXPECT_EQ(run.result.exitCode, 0) << run.result.output;
}

TEST(HardeningParser, DuplicateKeyNamesBothPositions) {
  TempDir dir;
  const std::string json =
      "{\n  \"render\": {\n    \"spp\": 4,\n    \"max_depth\": 2,\n"
      "    \"spp\": 8\n  },\n" +
      kRest + "\n}\n";
  expectInputError(renderScene(dir, json), {":5:5: duplicate key 'spp' (first at 3:5)"});
}

TEST(HardeningParser, DuplicateKeySpelledWithAnEscape) {
  TempDir dir;
  expectInputError(renderScene(dir, R"({"render": {"spp": 1, "sp\u0070": 2}})"),
                   {":1:23: duplicate key 'spp' (first at 1:13)"});
}

TEST(HardeningParser, SameKeyInDifferentObjectsIsFine) {
  TempDir dir;
  const SceneRun run = renderScene(dir, R"({"camera": {"type": "perspective", "resolution": [8, 8]},
               "materials": {"a": {"type": "diffuse"}, "b": {"type": "diffuse"}}, )" +
                                            kRest + "}");
  EXPECT_EQ(run.result.exitCode, 0) << run.result.output;
}

constexpr std::size_t kDeep = 100000;

TEST(HardeningParser, DeeplyNestedArraysDoNotOverflowTheStack) {
  TempDir dir;
  expectInputError(renderScene(dir, std::string(kDeep, '[') + std::string(kDeep, ']')),
                   {"expected an object"});
}

TEST(HardeningParser, DeeplyNestedObjectsDoNotOverflowTheStack) {
  TempDir dir;
  std::string objects;
  for (std::size_t i = 0; i < kDeep; ++i) objects += R"({"a":)";
  objects += "1" + std::string(kDeep, '}');
  expectInputError(renderScene(dir, objects), {"unknown key 'a'"});
}

// A layered material whose top layer's mask is `depth` masks deep.
std::string nestedMaskScene(int depth) {
  std::string mask = R"({"type": "constant", "value": 0.5})";
  for (int i = 1; i < depth; ++i) mask = R"({"type": "constant", "multiply": )" + mask + "}";
  return R"({"camera": {"resolution": [8, 8]},
             "materials": {"m": {"type": "layered", "layers": [{"type": "diffuse"},
             {"type": "diffuse", "base_color": 0.2, "mask": )" +
         mask + R"(}]}}, "shapes": [{"type": "sphere", "material": "m"}],
         "lights": [{"type": "point", "position": [0, 3, 3], "intensity": 10}]})";
}

// 20 000 nested masks overflowed the stack in the parser's recursion.
TEST(HardeningParser, MaskNestingBounded) {
  TempDir dir;
  const SceneRun deep = renderScene(dir, nestedMaskScene(20000));
  expectInputError(deep, {"materials.m.layers[1].mask.multiply", "more than 64 deep"});
  EXPECT_LT(deep.result.output.size(), 1000u) << "the 20 000-segment path is shortened";
}

TEST(HardeningParser, MaskNestingAtTheBoundRendersOneMoreFails) {
  TempDir dir;
  const SceneRun atBound = renderScene(dir, nestedMaskScene(64));
  EXPECT_EQ(atBound.result.exitCode, 0) << atBound.result.output.substr(0, 2000);
  expectInputError(renderScene(dir, nestedMaskScene(65)), {"more than 64 deep"});
}

// A message quotes at most an excerpt of a bad value: the whole of a 50 MB value was echoed.
void expectShortInputError(const std::string& json, const std::vector<std::string>& expected) {
  TempDir dir;
  const SceneRun run = renderScene(dir, json);
  expectInputError(run, expected);
  EXPECT_LT(run.result.output.size(), 1000u) << run.result.output.substr(0, 1000);
}

const std::string kFiveMegabytes(5'000'000, 'k');

TEST(HardeningParser, HugeChoiceValueIsExcerpted) {
  expectShortInputError(R"({"camera": {"type": ")" + std::string(50'000'000, 'x') + R"("}})",
                        {"camera.type: unknown value 'xxxx", "(50000000 bytes)"});
}

TEST(HardeningParser, HugeUnknownKeyIsExcerpted) {
  expectShortInputError(R"({"render": {")" + kFiveMegabytes + R"(": 1}})",
                        {"render: unknown key 'kkkk", "(5000000 bytes)"});
}

TEST(HardeningParser, HugeFileNameIsExcerpted) {
  expectShortInputError(R"({"shapes": [{"type": "mesh", "file": ")" + kFiveMegabytes + R"("}]})",
                        {"shapes[0].file", "longer than 4096 bytes"});
}

TEST(HardeningParser, HugeNameInAJsonPathIsShortened) {
  expectShortInputError(R"({"materials": {")" + kFiveMegabytes + R"(": {"base_color": 2}}})",
                        {"materials.kkkk", "(5000021 bytes)", ".base_color"});
}

TEST(HardeningParser, HugeUnterminatedStringIsExcerpted) {
  expectShortInputError(R"({"camera": {"type": ")" + kFiveMegabytes,
                        {"s.json:1:", "missing closing quote"});
}

TEST(HardeningParser, HugeNumberLiteralIsExcerpted) {
  expectShortInputError(R"({"render": {"spp": 1)" + std::string(1'000'000, '0') + "}}",
                        {"number overflow"});
}

TEST(HardeningParser, DirectoryAsSceneFile) {
  TempDir dir;
  const std::string folder = dir.file("scene.json");
  std::filesystem::create_directory(folder);
  const LimitedResult r = runTesseraLimited({"render", folder, "-q"}, kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find(folder + ": is a directory, expected a scene file"), std::string::npos)
      << r.output;
}

// Over-long paths failed with an internal error (a std::filesystem exception, exit 1). An
// argument may be at most 128 KiB long, so 100 000 bytes stand for the 50 MB of the scene cases.
TEST(HardeningParser, OverLongSceneArgument) {
  const LimitedResult r =
      runTesseraLimited({"render", std::string(100'000, 'p') + ".json", "-q"}, kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output.substr(0, 1000);
  EXPECT_NE(r.output.find("(100005 bytes): the path is longer than 4096 bytes"), std::string::npos)
      << r.output.substr(0, 1000);
  EXPECT_LT(r.output.size(), 1000u);
}

// A path component longer than a file name may be (ENAMETOOLONG).
const std::string kLongName(300, 'n');

TEST(HardeningParser, SceneNameTooLongForTheFileSystem) {
  TempDir dir;
  const LimitedResult r =
      runTesseraLimited({"render", dir.file(kLongName + ".json"), "-q"}, kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("scene file not found"), std::string::npos) << r.output;
}

TEST(HardeningParser, MeshNameTooLongForTheFileSystem) {
  TempDir dir;
  expectInputError(
      renderScene(dir, R"({"shapes": [{"type": "mesh", "file": ")" + kLongName + R"(.obj"}]})"),
      {"shapes[0].file", "file not found"});
}

TEST(HardeningParser, EnvironmentAndTextureNamesTooLongForTheFileSystem) {
  TempDir dir;
  expectInputError(renderScene(dir, R"({"lights": [{"type": "environment", "file": ")" + kLongName +
                                        R"(.exr"}]})"),
                   {"lights[0].file"});
  expectInputError(renderScene(dir, R"({"textures": {"t": {"file": ")" + kLongName +
                                        R"(.png"}}, "materials": {"m": {"base_color": "t"}}})"),
                   {"textures.t.file"});
}

// The camera as finally placed is checked too: a glTF camera whose node sits at 1e30 (finite
// as a float) passes every scene-file bound but would abort inside Embree.
TEST(HardeningParser, GltfCameraBeyondWhatTheRayTracerRepresents) {
  TempDir dir;
  GltfSceneFile gltf;
  gltf.nodes = R"({"camera": 0, "translation": [0, 1e30, 0]})";
  gltf.roots = {1};
  gltf.cameras = R"({"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}})";
  gltf.write(dir.file("far.gltf"));
  expectInputError(
      renderScene(dir, R"({"camera": {"gltf": "far.gltf"}, "shapes": [{"type": "sphere"}]})"),
      {"camera: the camera cannot be rendered", "position is not within +-1e15"});
}

// A float PFM (OpenImageIO reads it; bottom row first) of w x h grey texels.
void writePfm(const std::string& path, int w, int h, const std::vector<float>& grey) {
  std::ofstream out(path, std::ios::binary);
  out << "PF\n" << w << " " << h << "\n-1.0\n";
  for (const float g : grey)
    for (int c = 0; c < 3; ++c) out.write(reinterpret_cast<const char*>(&g), sizeof g);
}

TEST(HardeningParser, NegativeEnvironmentTexelsAreClampedWithAWarning) {
  TempDir dir;
  std::vector<float> grey(8 * 4, 1.0f);
  for (std::size_t i = 0; i < grey.size(); i += 3) grey[i] = -50.0f;  // 11 of 32
  writePfm(dir.file("sky.pfm"), 8, 4, grey);
  const std::string json =
      R"({"camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "resolution": [16, 16]},
          "render": {"spp": 4}, "shapes": [{"type": "sphere"}],
          "lights": [{"type": "environment", "file": "sky.pfm"}]})";
  const SceneRun run = renderScene(dir, json);
  EXPECT_EQ(run.result.exitCode, 0) << run.result.output;
  EXPECT_NE(run.result.output.find("sky.pfm: 11 environment texels with negative values clamped "
                                   "to 0"),
            std::string::npos)
      << run.result.output;
  // No pixel sees negative radiance (the background is the map itself).
  const Film film = renderJson(json, nullptr, dir.path());
  for (const glm::vec3& p : film.beauty) {
    EXPECT_GE(p.x, 0.0f);
    EXPECT_GE(p.y, 0.0f);
    EXPECT_GE(p.z, 0.0f);
  }
}

class HardeningCommandLine : public ::testing::TestWithParam<std::vector<std::string>> {};

// A 100 000-byte option, option value or extra argument is quoted as an excerpt.
TEST_P(HardeningCommandLine, HugeArgumentIsExcerpted) {
  std::vector<std::string> args = {"render"};
  const std::string big(100'000, 'z');
  for (const std::string& a : GetParam())
    args.push_back(a == "BIG" ? big : a == "--BIG" ? "--" + big : a);
  const LimitedResult r = runTesseraLimited(args, kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output.substr(0, 1000);
  EXPECT_NE(r.output.find(" bytes)"), std::string::npos) << r.output.substr(0, 1000);
  EXPECT_LT(r.output.size(), 1000u) << r.output.substr(0, 1000);
}

INSTANTIATE_TEST_SUITE_P(Arguments, HardeningCommandLine,
                         ::testing::Values(std::vector<std::string>{"--BIG"},
                                           std::vector<std::string>{"--spp", "BIG"},
                                           std::vector<std::string>{"--filter", "BIG"},
                                           std::vector<std::string>{"a.json", "BIG"}));

}  // namespace
}  // namespace tessera::test
