// Render regions (labels: determinism, scene-errors): a region render's pixels equal the same
// pixels of the whole frame bit for bit (beauty and every AOV, ragged and one-pixel rectangles,
// one and several passes, 1 and 2 threads); `tessera render --region` writes an EXR whose display
// window is the frame and whose data window is the region in every layer, and a PNG cropped to
// it; stats count the region's pixels; bad regions exit 2 naming the JSON path or the flag.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "tessera/renderer/scene/decal.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera::test {
namespace {

// scenes/layered.json small: textures (MIP level, anisotropy), layer masks, AO and cavity, and
// a decal over the ground around the block, so every AOV has content. 70 x 45 is not a
// multiple of the 16-pixel tiles.
constexpr int kWidth = 70, kHeight = 45;

Film renderLayered(int threads, int spp, std::optional<PixelRect> region, RenderStats& stats) {
  SceneDesc desc = parseSceneFile("scenes/layered.json");
  desc.camera.width = kWidth;
  desc.camera.height = kHeight;
  desc.render.spp = spp;
  desc.render.threads = threads;
  desc.render.region = region;
  desc.decals.push_back(parseDecal(nlohmann::json::parse(R"({"base_color": [0.6, 0.2, 0.1],
      "transform": {"rotation_deg": [-90, 0, 0], "scale": [3, 3, 1]}})"),
                                   "decals[0]", {}, {}, "layered.json"));
  Scene scene = buildScene(desc, tex::FilterOptions{});
  return renderScene(scene, stats);
}

// Whether `region` holds, bit for bit, the pixels r of `full` in every plane.
::testing::AssertionResult sameAsCrop(const Film& full, const Film& region, const PixelRect& r) {
  if (region.width != r.width() || region.height != r.height() || region.dataWindow != r ||
      region.frameWidth != full.width || region.frameHeight != full.height)
    return ::testing::AssertionFailure()
           << "film of region " << rectText(r) << " has the wrong size";
  const std::size_t fullPlane = full.beauty.size(), regionPlane = region.beauty.size();
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      const std::size_t i = full.index(x, y), j = region.index(x - r.x0, y - r.y0);
      if (std::memcmp(&full.beauty[i], &region.beauty[j], sizeof(glm::vec3)) != 0)
        return ::testing::AssertionFailure() << "beauty differs at " << x << "," << y;
      for (int k = 0; k < kAovFloats; ++k) {
        const float a = full.aovs[k * fullPlane + i], b = region.aovs[k * regionPlane + j];
        if (std::memcmp(&a, &b, sizeof(float)) != 0)
          return ::testing::AssertionFailure() << "AOV float " << k << " differs at " << x << ","
                                               << y << ": " << a << " vs " << b;
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// Rectangles: ragged (no edge on a tile boundary), straddling tiles, one pixel wide, one row,
// the bottom-right pixel, the whole frame.
const std::vector<PixelRect> kRegions = {{3, 5, 37, 22},       {15, 15, 17, 33},
                                         {20, 0, 21, kHeight}, {0, 44, kWidth, 45},
                                         {69, 44, 70, 45},     {0, 0, kWidth, kHeight}};

TEST(RenderRegion, PixelsEqualTheWholeFrameBitForBit) {
  for (const int spp : {4, 20}) {  // one pass; two passes of 16 + 4 samples
    RenderStats fullStats;
    const Film full = renderLayered(2, spp, std::nullopt, fullStats);
    for (const int threads : {1, 2}) {
      for (const PixelRect& r : kRegions) {
        RenderStats stats;
        const Film region = renderLayered(threads, spp, r, stats);
        EXPECT_TRUE(sameAsCrop(full, region, r))
            << rectText(r) << ", " << threads << " threads, " << spp << " spp";
        EXPECT_EQ(stats.paths, r.pixelCount() * spp) << "only the region's pixels are counted";
      }
    }
  }
}

TEST(RenderRegion, AovsHaveContentInTheComparedPixels) {
  // The comparison above is only meaningful if the AOVs are not all zero there.
  RenderStats stats;
  const Film full = renderLayered(2, 4, std::nullopt, stats);
  for (const AovInfo& a : kAovs) {
    const std::span<const float> p = full.plane(a.id, 0);
    EXPECT_TRUE(std::any_of(p.begin(), p.end(), [](float v) { return v != 0.0f; })) << a.name;
  }
}

struct ExrImage {
  OIIO::ImageSpec spec;
  std::vector<float> pixels;
};

ExrImage readImage(const std::string& path) {
  ExrImage image;
  auto in = OIIO::ImageInput::open(path);
  if (!in) return image;
  image.spec = in->spec();
  image.pixels.resize(image.spec.image_pixels() * image.spec.nchannels);
  in->read_image(0, 0, 0, image.spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
  return image;
}

const char* kSceneArgs = "scenes/layered.json";

TEST(RenderRegionCli, ExrDataWindowIsTheRegionAndDisplayWindowTheFrame) {
  TempDir dir;
  const std::vector<std::string> common = {"render", kSceneArgs, "--resolution", "70x45",
                                           "--spp",  "2",        "--quiet"};
  auto run = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandResult r = runTessera(args);
    EXPECT_EQ(r.exitCode, 0) << r.output;
  };
  run({"-o", dir.file("full.exr")});
  run({"-o", dir.file("region.exr"), "--region", "3,5,37,22", "--stats-json",
       dir.file("stats.json")});
  run({"-o", dir.file("region.png"), "--region", "3,5,37,22"});
  const ExrImage full = readImage(dir.file("full.exr"));
  const ExrImage region = readImage(dir.file("region.exr"));
  ASSERT_FALSE(region.pixels.empty());
  EXPECT_EQ(region.spec.full_x, 0);
  EXPECT_EQ(region.spec.full_y, 0);
  EXPECT_EQ(region.spec.full_width, 70);
  EXPECT_EQ(region.spec.full_height, 45);
  EXPECT_EQ(region.spec.x, 3);
  EXPECT_EQ(region.spec.y, 5);
  EXPECT_EQ(region.spec.width, 34);
  EXPECT_EQ(region.spec.height, 17);
  // Every layer of the scene's output.aovs (beauty, albedo, normal, mask, ao, cavity) is there,
  // in the same channels as the whole frame's, and equals its pixels.
  ASSERT_EQ(region.spec.channelnames, full.spec.channelnames);
  EXPECT_GT(region.spec.nchannels, 12);
  const int n = region.spec.nchannels;
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 34; ++x)
      for (int c = 0; c < n; ++c)
        ASSERT_EQ(region.pixels[(y * 34 + x) * n + c], full.pixels[((y + 5) * 70 + x + 3) * n + c])
            << region.spec.channelnames[c] << " at " << x << "," << y;
  const ExrImage png = readImage(dir.file("region.png"));
  EXPECT_EQ(png.spec.width, 34);
  EXPECT_EQ(png.spec.height, 17);
  EXPECT_EQ(png.spec.x, 0);
  EXPECT_EQ(png.spec.full_width, 34);
  std::ifstream stats(dir.file("stats.json"));
  const std::string json((std::istreambuf_iterator<char>(stats)), {});
  EXPECT_NE(json.find("\"paths\": " + std::to_string(34 * 17 * 2) + ","), std::string::npos)
      << json;
  EXPECT_NE(json.find("\"region\": [\n    3,\n    5,\n    37,\n    22\n  ]"), std::string::npos)
      << json;
}

TEST(RenderRegionCli, FlagOverridesTheScenesRegion) {
  TempDir dir;
  const std::string scene = dir.write("s.json", R"({
    "camera": {"position": [0, 1, 4], "look_at": [0, 0, 0], "resolution": [24, 16]},
    "render": {"spp": 1, "region": [0, 0, 4, 4]},
    "shapes": [{"type": "sphere"}],
    "lights": [{"type": "environment", "radiance": [1, 1, 1]}]})");
  EXPECT_EQ(runTessera({"render", scene, "-o", dir.file("a.exr"), "-q"}).exitCode, 0);
  EXPECT_EQ(
      runTessera({"render", scene, "-o", dir.file("b.exr"), "-q", "--region", "2,3,9,5"}).exitCode,
      0);
  const ExrImage a = readImage(dir.file("a.exr")), b = readImage(dir.file("b.exr"));
  EXPECT_EQ(a.spec.width, 4);
  EXPECT_EQ(a.spec.full_width, 24);
  EXPECT_EQ(b.spec.x, 2);
  EXPECT_EQ(b.spec.y, 3);
  EXPECT_EQ(b.spec.width, 7);
  EXPECT_EQ(b.spec.height, 2);
}

struct BadRegion {
  const char* name;
  std::string region;      // JSON value of render.region, or empty
  std::string flag;        // --region's value, or empty
  std::string resolution;  // --resolution, or empty
  std::vector<std::string> expected;
};

void PrintTo(const BadRegion& bad, std::ostream* os) {
  *os << bad.name;
}

class RegionErrors : public ::testing::TestWithParam<BadRegion> {};

TEST_P(RegionErrors, ExitTwoNamingTheSource) {
  const BadRegion& bad = GetParam();
  TempDir dir;
  const std::string render =
      bad.region.empty() ? "" : R"(, "render": {"spp": 1, "region": )" + bad.region + "}";
  const std::string scene =
      dir.write("scene.json", R"({"camera": {"position": [0, 1, 4], "look_at": [0, 0, 0],
                                   "resolution": [32, 16]})" +
                                  render + "}");
  std::vector<std::string> args = {"render", scene, "-o", dir.file("out.exr"), "--quiet"};
  if (!bad.flag.empty()) args.insert(args.end(), {"--region", bad.flag});
  if (!bad.resolution.empty()) args.insert(args.end(), {"--resolution", bad.resolution});
  const CommandResult r = runTessera(args);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  for (const std::string& part : bad.expected)
    EXPECT_NE(r.output.find(part), std::string::npos) << "missing '" << part << "' in " << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Bad, RegionErrors,
    ::testing::Values(
        BadRegion{"json_empty", "[4, 4, 4, 8]", "", "", {"render.region", "empty"}},
        BadRegion{"json_inverted", "[8, 4, 2, 8]", "", "", {"render.region", "empty"}},
        BadRegion{
            "json_outside", "[0, 0, 33, 8]", "", "", {"render.region", "not inside", "32 x 16"}},
        BadRegion{"json_negative", "[-1, 0, 3, 8]", "", "", {"render.region", "integer"}},
        BadRegion{"json_fraction", "[0.5, 0, 3, 8]", "", "", {"render.region", "integer"}},
        BadRegion{"json_arity", "[0, 0, 3]", "", "", {"render.region", "expected 4 numbers"}},
        BadRegion{"json_not_array", "\"0,0,3,3\"", "", "", {"render.region", "expected 4 numbers"}},
        BadRegion{"json_outside_after_resolution",
                  "[0, 0, 30, 8]",
                  "",
                  "16x8",
                  {"render.region", "not inside", "16 x 8", "--resolution"}},
        BadRegion{"flag_empty", "", "3,3,3,4", "", {"--region", "x0 < x1"}},
        BadRegion{"flag_inverted", "", "5,3,2,4", "", {"--region", "x0 < x1"}},
        BadRegion{"flag_outside", "", "0,0,8,17", "", {"--region", "not inside", "32 x 16"}},
        BadRegion{"flag_not_integer", "", "0,0,1.5,4", "", {"--region", "integer"}},
        BadRegion{"flag_three_numbers", "", "1,2,3", "", {"--region", "x0,y0,x1,y1"}},
        BadRegion{"flag_five_numbers", "", "1,2,3,4,5", "", {"--region", "x0,y0,x1,y1"}},
        BadRegion{"flag_negative", "", "-1,0,3,4", "", {"--region", "at least 0"}}),
    [](const ::testing::TestParamInfo<BadRegion>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace tessera::test
