// Interrupting a render (labels: scene-errors, hardening): SIGINT and SIGTERM write the
// samples so far as a valid EXR and exit 130/143, a second signal exits at once without a
// file, a signal while loading writes nothing, no temporary file is left behind, and a
// cancelled render keeps whole passes, bit for bit, whatever the thread count; a render region
// interrupted writes the region so far. Output paths and
// atomic writes are in hardening_output_test.cpp.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tessera/cli/default_scene.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "tessera_child.h"
#include "test_support.h"

namespace tessera::test {
namespace {

namespace fs = std::filesystem;

// The default scene small and with many samples: about 20 s at full spp on two loaded cores,
// in passes of 16 samples that take a fraction of a second each.
std::vector<std::string> longRender(const std::string& out) {
  return {"render", "-o", out, "--spp", "4096", "--resolution", "64x64", "--threads", "2"};
}

struct ExrContents {
  int sppReached = -1, sppRequested = -1, interrupted = -1;
  std::vector<std::string> channels;
  std::vector<float> pixels;
  int x = -1, y = -1, width = -1, height = -1, frameWidth = -1, frameHeight = -1;
};

ExrContents readExr(const std::string& path) {
  ExrContents c;
  auto in = OIIO::ImageInput::open(path);
  if (!in) return c;
  const OIIO::ImageSpec& spec = in->spec();
  c.sppReached = spec.get_int_attribute("tessera:spp_reached", -1);
  c.sppRequested = spec.get_int_attribute("tessera:spp_requested", -1);
  c.interrupted = spec.get_int_attribute("tessera:interrupted", -1);
  c.channels = spec.channelnames;
  c.x = spec.x;
  c.y = spec.y;
  c.width = spec.width;
  c.height = spec.height;
  c.frameWidth = spec.full_width;
  c.frameHeight = spec.full_height;
  c.pixels.resize(spec.image_pixels() * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, c.pixels.data()))
    c.pixels.clear();
  return c;
}

// Runs a long render, interrupts it with `sig` once it renders and checks what it wrote.
void interruptAndCheck(int sig, int expectedStatus) {
  TempDir dir;
  const std::string out = dir.file("out.exr");
  std::vector<std::string> args = longRender(out);
  args.insert(args.end(), {"--stats-json", dir.file("stats.json")});
  Child child(args);
  ASSERT_TRUE(child.waitForOutput("rendering 64x64", 30)) << child.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(child.pid(), sig), 0);
  const auto signalled = Clock::now();
  const std::optional<int> status = child.waitForExit(10);
  const double stopSeconds = secondsSince(signalled);
  ASSERT_TRUE(status.has_value()) << child.output();
  EXPECT_EQ(*status, expectedStatus) << child.output();
  EXPECT_LT(stopSeconds, 2.0) << "the render took too long to stop";
  EXPECT_NE(child.output().find("interrupted: wrote "), std::string::npos) << child.output();
  EXPECT_NE(child.output().find(" of 4096 samples per pixel to " + out), std::string::npos)
      << child.output();

  const ExrContents exr = readExr(out);
  EXPECT_EQ(exr.interrupted, 1);
  EXPECT_EQ(exr.sppRequested, 4096);
  EXPECT_GT(exr.sppReached, 0);
  EXPECT_LT(exr.sppReached, 4096);
  EXPECT_EQ(exr.sppReached % 16, 0) << "whole passes of 16 samples";
  for (const char* channel : {"R", "G", "B", "albedo.R", "normal.X", "depth.Z"}) {
    EXPECT_NE(std::find(exr.channels.begin(), exr.channels.end(), channel), exr.channels.end())
        << "missing channel " << channel;
  }
  ASSERT_FALSE(exr.pixels.empty());
  EXPECT_TRUE(
      std::all_of(exr.pixels.begin(), exr.pixels.end(), [](float v) { return std::isfinite(v); }));
  EXPECT_TRUE(std::any_of(exr.pixels.begin(), exr.pixels.end(), [](float v) { return v > 0; }));
  std::ifstream stats(dir.file("stats.json"));
  const std::string json((std::istreambuf_iterator<char>(stats)), {});
  EXPECT_NE(json.find("\"interrupted\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"spp\": " + std::to_string(exr.sppReached) + ","), std::string::npos)
      << json;
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

TEST(RenderInterrupt, SigintWritesTheSamplesSoFar) {
  interruptAndCheck(SIGINT, 130);
}

TEST(RenderInterrupt, SigtermWritesTheSamplesSoFar) {
  interruptAndCheck(SIGTERM, 143);
}

TEST(RenderInterrupt, SigintWithARegionWritesTheRegionSoFar) {
  TempDir dir;
  const std::string out = dir.file("out.exr");
  std::vector<std::string> args = longRender(out);
  args.insert(args.end(), {"--region", "5,9,61,41"});
  Child child(args);
  ASSERT_TRUE(child.waitForOutput("rendering region 5,9,61,41 (56x32) of 64x64", 30))
      << child.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(child.pid(), SIGINT), 0);
  const std::optional<int> status = child.waitForExit(10);
  ASSERT_TRUE(status.has_value()) << child.output();
  EXPECT_EQ(*status, 130) << child.output();
  const ExrContents exr = readExr(out);
  EXPECT_EQ(exr.interrupted, 1);
  EXPECT_GT(exr.sppReached, 0);
  EXPECT_EQ(exr.sppReached % 16, 0);
  EXPECT_EQ(exr.x, 5);
  EXPECT_EQ(exr.y, 9);
  EXPECT_EQ(exr.width, 56);
  EXPECT_EQ(exr.height, 32);
  EXPECT_EQ(exr.frameWidth, 64);
  EXPECT_EQ(exr.frameHeight, 64);
  EXPECT_TRUE(std::any_of(exr.pixels.begin(), exr.pixels.end(), [](float v) { return v > 0; }));
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

TEST(RenderInterrupt, SecondSignalExitsAtOnceWithoutAFile) {
  TempDir dir;
  const std::string out = dir.file("out.exr");
  Child child(longRender(out));
  ASSERT_TRUE(child.waitForOutput("rendering 64x64", 30)) << child.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  // Two different signals, as two SIGINTs sent at once would merge into one pending signal.
  ASSERT_EQ(::kill(child.pid(), SIGINT), 0);
  ASSERT_EQ(::kill(child.pid(), SIGTERM), 0);
  const auto signalled = Clock::now();
  const std::optional<int> status = child.waitForExit(10);
  ASSERT_TRUE(status.has_value()) << child.output();
  // The two signals can be handled by two threads at once, so either may be the second: the
  // status is that of the one handled second.
  EXPECT_TRUE(*status == 130 || *status == 143) << *status << ": " << child.output();
  EXPECT_LT(secondsSince(signalled), 1.0);
  EXPECT_NE(child.output().find("interrupted again"), std::string::npos) << child.output();
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

TEST(RenderInterrupt, SignalWhileLoadingExitsWithoutWriting) {
  TempDir dir;
  // Building a sphere of four million triangles (and its BVH) takes seconds before the first
  // sample.
  const std::string scene = dir.write("slow.json", R"({
    "camera": {"type": "perspective", "position": [0, 0, 5], "look_at": [0, 0, 0],
               "fov_y": 40, "resolution": [32, 32]},
    "render": {"spp": 64},
    "materials": {"m": {"type": "diffuse", "base_color": [0.5, 0.5, 0.5]}},
    "shapes": [{"type": "sphere", "material": "m", "segments": 2048, "rings": 1024}],
    "lights": [{"type": "environment", "radiance": [1, 1, 1]}]})");
  Child child({"render", scene, "-o", dir.file("out.exr")});
  ASSERT_TRUE(child.waitForHandler(20));
  ASSERT_EQ(::kill(child.pid(), SIGINT), 0);
  const auto signalled = Clock::now();
  const std::optional<int> status = child.waitForExit(10);
  ASSERT_TRUE(status.has_value()) << child.output();
  EXPECT_EQ(*status, 130) << child.output();
  EXPECT_LT(secondsSince(signalled), 1.0);
  EXPECT_EQ(child.output().find("rendering 32x32"), std::string::npos) << child.output();
  EXPECT_NE(child.output().find("nothing written"), std::string::npos) << child.output();
  EXPECT_FALSE(fs::exists(dir.file("out.exr")));
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

// The default scene at 48x32 with `spp` samples; cancelled once the progress passes `cancelAt`.
Film renderCancelled(int spp, int threads, double cancelAt, RenderStats& stats) {
  SceneDesc desc = parseScene(parseJsonText(kDefaultSceneJson, "default"), "default", "");
  desc.camera.width = 48;
  desc.camera.height = 32;
  desc.render.spp = spp;
  desc.render.threads = threads;
  Scene scene = buildScene(desc, tex::FilterOptions{});
  std::atomic<bool> cancel{false};
  RenderControl control;
  control.cancel = &cancel;
  control.progress = [&](double f) {
    if (f >= cancelAt) cancel = true;
  };
  return renderScene(scene, stats, control);
}

bool sameFilm(const Film& a, const Film& b) {
  return a.beauty.size() == b.beauty.size() && a.aovs.size() == b.aovs.size() &&
         std::memcmp(a.beauty.data(), b.beauty.data(), a.beauty.size() * sizeof(glm::vec3)) == 0 &&
         std::memcmp(a.aovs.data(), b.aovs.data(), a.aovs.size() * sizeof(float)) == 0;
}

TEST(RenderCancel, InterruptedFilmHoldsWholePassesWhereverTheRenderStopped) {
  // 64 spp = 4 passes of 6 tiles. Stopped at the end of the first pass, or in the middle of the
  // second on one or two threads: always the first 16 samples of every pixel, bit for bit.
  RenderStats atBoundary, midPass1, midPass2;
  const Film a = renderCancelled(64, 1, 0.25, atBoundary);
  const Film b = renderCancelled(64, 1, 0.3, midPass1);
  const Film c = renderCancelled(64, 2, 0.3, midPass2);
  for (const RenderStats* s : {&atBoundary, &midPass1, &midPass2}) {
    EXPECT_TRUE(s->interrupted);
    EXPECT_EQ(s->spp, 16);
    EXPECT_EQ(s->sppRequested, 64);
    EXPECT_EQ(s->paths, 48u * 32u * 16u);
  }
  EXPECT_TRUE(sameFilm(a, b));
  EXPECT_TRUE(sameFilm(a, c));
  EXPECT_TRUE(
      std::any_of(a.beauty.begin(), a.beauty.end(), [](const glm::vec3& v) { return v.x > 0.0f; }));
}

TEST(RenderCancel, InterruptedInTheLastPassKeepsTheOnesBefore) {
  RenderStats atBoundary, inLastPass;
  const Film a = renderCancelled(64, 2, 0.75, atBoundary);
  const Film b = renderCancelled(64, 2, 0.8, inLastPass);
  EXPECT_EQ(atBoundary.spp, 48);
  EXPECT_EQ(inLastPass.spp, 48);
  EXPECT_TRUE(sameFilm(a, b));
}

TEST(RenderCancel, CancelledInTheFirstPassGivesABlackFilm) {
  RenderStats stats;
  const Film f = renderCancelled(64, 2, 0.0, stats);
  EXPECT_TRUE(stats.interrupted);
  EXPECT_EQ(stats.spp, 0);
  EXPECT_TRUE(std::all_of(f.beauty.begin(), f.beauty.end(),
                          [](const glm::vec3& v) { return v == glm::vec3(0.0f); }));
}

TEST(RenderCancel, PassesKeepTheImageIndependentOfTheThreadCount) {
  RenderStats one, two;
  const Film a = renderCancelled(40, 1, 2.0, one);  // never cancelled: 16 + 16 + 8 samples
  const Film b = renderCancelled(40, 2, 2.0, two);
  EXPECT_FALSE(one.interrupted);
  EXPECT_EQ(one.spp, 40);
  EXPECT_TRUE(sameFilm(a, b));
}

}  // namespace
}  // namespace tessera::test
