// Partial renders, `tessera merge`, checkpoints and --resume (label: merge). Region splits
// (2, 3 and 7 parts with ragged edges) and sample splits (1 + 63, 32 + 32, 10 parts, a region
// x sample grid) merge into the EXR `tessera render` writes, byte for byte, and their exact sums
// into the sums of the whole render (so every AOV, not only the scene's output layers, agrees);
// merge refuses parts of other scenes or settings, overlaps and gaps with exit 2 naming the
// parts; a render cancelled anywhere and resumed equals the uninterrupted one (in the library
// and through SIGINT + `--resume`); SIGKILL never leaves a broken output file.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "tessera/cli/default_scene.h"
#include "tessera/renderer/io/partial_exr.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "tessera_child.h"
#include "test_support.h"

namespace tessera::test {
namespace {

namespace fs = std::filesystem;

// scenes/layered.json: textures, layer masks, AO and cavity, so every AOV has content. 70 x 45
// is not a multiple of the 16-pixel tiles; 40 spp is two and a half passes.
const std::vector<std::string> kScene = {
    "scenes/layered.json", "--resolution", "70x45", "--spp", "40", "--threads", "2", "-q"};

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

CommandResult render(const std::vector<std::string>& extra,
                     const std::vector<std::string>& scene = kScene) {
  std::vector<std::string> args{"render"};
  args.insert(args.end(), scene.begin(), scene.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return runTessera(args);
}

CommandResult merge(const std::vector<std::string>& parts, const std::string& out) {
  std::vector<std::string> args{"merge"};
  args.insert(args.end(), parts.begin(), parts.end());
  args.insert(args.end(), {"-o", out, "-q"});
  return runTessera(args);
}

// The whole frame's sums of some parts, added.
FilmSums addedSums(const std::vector<std::string>& parts) {
  FilmSums total;
  for (const std::string& p : parts) {
    FilmSums part;
    const PartialInfo info = readPartialExr(p, part);
    if (total.pixels.empty()) total.pixels.resize(static_cast<std::size_t>(70) * 45);
    for (int y = info.region.y0; y < info.region.y1; ++y)
      for (int x = info.region.x0; x < info.region.x1; ++x)
        total.pixels[static_cast<std::size_t>(y) * 70 + x].add(
            part.pixels[static_cast<std::size_t>(y - info.region.y0) * info.region.width() + x -
                        info.region.x0]);
  }
  return total;
}

bool sameSums(const FilmSums& a, const FilmSums& b) {
  return a.pixels.size() == b.pixels.size() &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(PixelSums)) == 0;
}

struct Part {
  std::string region;   // "" = the frame
  std::string samples;  // "" = all
};

// Renders the parts, merges them, and checks the merged EXR against the single render's and the
// parts' sums against the single render's.
void checkSplit(const std::vector<Part>& split, const std::string& what) {
  static const TempDir whole;  // the single render and its sums, rendered once
  if (!fs::exists(whole.file("full-sums.exr"))) {
    ASSERT_EQ(render({"-o", whole.file("full.exr")}).exitCode, 0);
    ASSERT_EQ(render({"-o", whole.file("full-sums.exr"), "--partial"}).exitCode, 0);
  }
  TempDir dir;
  std::vector<std::string> parts;
  for (const Part& p : split) {
    const std::string name = dir.file("part" + std::to_string(parts.size()) + ".exr");
    std::vector<std::string> args{"-o", name, "--partial"};
    if (!p.region.empty()) args.insert(args.end(), {"--region", p.region});
    if (!p.samples.empty()) args.insert(args.end(), {"--sample-range", p.samples});
    const CommandResult r = render(args);
    ASSERT_EQ(r.exitCode, 0) << what << ": " << r.output;
    parts.push_back(name);
  }
  const CommandResult m = merge(parts, dir.file("merged.exr"));
  ASSERT_EQ(m.exitCode, 0) << what << ": " << m.output;
  EXPECT_TRUE(bytesOf(dir.file("merged.exr")) == bytesOf(whole.file("full.exr")))
      << what << ": the merged EXR differs from the single render's";
  FilmSums full;
  readPartialExr(whole.file("full-sums.exr"), full);
  EXPECT_TRUE(sameSums(addedSums(parts), full)) << what << ": sums (every AOV) differ";
}

TEST(Merge, RegionSplitsAreBitIdentical) {
  checkSplit({{"0,0,33,45", ""}, {"33,0,70,45", ""}}, "2 regions");
  checkSplit({{"0,0,70,13", ""}, {"0,13,70,29", ""}, {"0,29,70,45", ""}}, "3 bands");
  checkSplit({{"0,0,17,20", ""},
              {"17,0,51,20", ""},
              {"51,0,70,20", ""},
              {"0,20,5,45", ""},
              {"5,20,40,44", ""},
              {"40,20,70,44", ""},
              {"5,44,70,45", ""}},
             "7 ragged regions");
}

TEST(Merge, SampleSplitsAreBitIdentical) {
  checkSplit({{"", "0:1"}, {"", "1:40"}}, "1 + 39");
  checkSplit({{"", "0:20"}, {"", "20:40"}}, "20 + 20");
  std::vector<Part> ten;
  for (int k = 0; k < 10; ++k)
    ten.push_back({"", std::to_string(4 * k) + ":" + std::to_string(4 * k + 4)});
  checkSplit(ten, "10 x 4");
  checkSplit({{"0,0,33,45", "0:17"}, {"0,0,33,45", "17:40"}, {"33,0,70,45", "0:40"}},
             "regions x samples");
}

TEST(Merge, SixtyFourSamplesInOneAndSixtyThreeOrTwoHalves) {
  std::vector<std::string> scene = kScene;
  scene[4] = "64";
  TempDir dir;
  ASSERT_EQ(render({"-o", dir.file("full.exr")}, scene).exitCode, 0);
  for (const std::vector<std::string>& ranges :
       {std::vector<std::string>{"0:1", "1:64"}, std::vector<std::string>{"0:32", "32:64"}}) {
    std::vector<std::string> parts;
    for (const std::string& r : ranges) {
      parts.push_back(dir.file("p" + r.substr(0, r.find(':')) + ".exr"));
      ASSERT_EQ(render({"-o", parts.back(), "--sample-range", r}, scene).exitCode, 0);
    }
    ASSERT_EQ(merge(parts, dir.file("merged.exr")).exitCode, 0);
    EXPECT_TRUE(bytesOf(dir.file("merged.exr")) == bytesOf(dir.file("full.exr"))) << ranges[0];
  }
}

TEST(Merge, RefusesMismatchedScenesOverlapsAndGaps) {
  TempDir dir;
  auto part = [&](const std::string& name, std::vector<std::string> args,
                  const std::vector<std::string>& scene = kScene) {
    args.insert(args.end(), {"-o", dir.file(name)});
    EXPECT_EQ(render(args, scene).exitCode, 0) << name;
    return dir.file(name);
  };
  const std::string a = part("a.exr", {"--sample-range", "0:20"});
  const std::string b = part("b.exr", {"--sample-range", "20:40"});
  const std::string c = part("c.exr", {"--sample-range", "10:40"});
  const std::string seed = part("seed.exr", {"--sample-range", "20:40", "--seed", "9"});
  const std::string other = part("other.exr", {"--sample-range", "20:40"},
                                 {"--resolution", "70x45", "--spp", "40", "-q"});  // default scene
  const std::string left = part("left.exr", {"--partial", "--region", "0,0,30,45"});
  const std::string out = dir.file("out.exr");
  auto refused = [&](const std::vector<std::string>& parts, const std::vector<std::string>& words) {
    const CommandResult r = merge(parts, out);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    for (const std::string& w : words) EXPECT_NE(r.output.find(w), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  };
  refused({a, seed}, {"a.exr", "seed.exr", "render settings"});
  refused({a, other}, {"a.exr", "other.exr", "scene"});
  refused({a, c}, {"a.exr", "c.exr", "overlap"});
  refused({a, b, a}, {"a.exr", "overlap"});
  refused({a}, {"gap", "samples 20:40", "a.exr"});
  refused({left}, {"gap", "no part covers"});
  refused({a, dir.file("full-missing.exr")}, {"full-missing.exr"});
  EXPECT_EQ(merge({a, b}, out).exitCode, 0);
}

// The default scene at 48x32, 80 spp (five passes), cancelled once the progress passes
// `cancelAt` (0: not cancelled), its sums kept in `sums` (resumed from them if they hold any).
Film renderDefault(double cancelAt, FilmSums& sums, RenderStats& stats, int threads = 2) {
  SceneDesc desc = parseScene(parseJsonText(kDefaultSceneJson, "default"), "default", "");
  desc.camera.width = 48;
  desc.camera.height = 32;
  desc.render.spp = 80;
  desc.render.threads = threads;
  Scene scene = buildScene(desc, tex::FilterOptions{});
  std::atomic<bool> cancel{false};
  RenderControl control;
  control.cancel = &cancel;
  control.progress = [&](double f) {
    if (cancelAt > 0 && f >= cancelAt) cancel = true;
  };
  control.sums = &sums;
  control.samples = {sums.pixels.empty() ? 0 : sums.held.end, 80};
  return renderScene(scene, stats, control);
}

TEST(Resume, CancelledAnywhereAndResumedIsBitIdentical) {
  FilmSums whole;
  RenderStats stats;
  const Film reference = renderDefault(0, whole, stats);
  for (const double at : {0.05, 0.3, 0.51, 0.9}) {
    for (const int threads : {1, 2}) {
      FilmSums sums;
      renderDefault(at, sums, stats, threads);
      ASSERT_TRUE(stats.interrupted) << at;
      EXPECT_EQ(stats.spp % 16, 0);
      // Cancelled twice: the second resumed render stops again, with the sums uneven.
      renderDefault(at + 0.3, sums, stats, threads);
      const Film resumed = renderDefault(0, sums, stats, threads);
      EXPECT_FALSE(stats.interrupted);
      EXPECT_TRUE(sums.ends.empty());
      EXPECT_EQ(std::memcmp(resumed.beauty.data(), reference.beauty.data(),
                            reference.beauty.size() * sizeof(glm::vec3)),
                0)
          << "cancelled at " << at << ", " << threads << " threads";
      EXPECT_EQ(std::memcmp(resumed.aovs.data(), reference.aovs.data(),
                            reference.aovs.size() * sizeof(float)),
                0)
          << "AOVs, cancelled at " << at;
    }
  }
}

// The default scene small with many samples: seconds, in passes of a fraction of a second.
std::vector<std::string> longRender(const std::string& out, const std::string& spp) {
  return {"render", "-o", out, "--spp", spp, "--resolution", "64x64", "--threads", "2"};
}

TEST(Resume, SigintThenResumeIsBitIdentical) {
  TempDir dir;
  const std::string reference = dir.file("reference.exr"), out = dir.file("out.exr");
  std::vector<std::string> args = longRender(reference, "320");
  args.push_back("-q");
  ASSERT_EQ(runTessera(args).exitCode, 0);
  Child child(longRender(out, "320"));
  ASSERT_TRUE(child.waitForOutput("rendering 64x64", 30)) << child.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  ASSERT_EQ(::kill(child.pid(), SIGINT), 0);
  const std::optional<int> status = child.waitForExit(10);
  ASSERT_TRUE(status.has_value()) << child.output();
  ASSERT_EQ(*status, 130) << child.output();
  const std::string state = dir.file("out.resume.exr");
  ASSERT_TRUE(fs::exists(state)) << child.output();
  EXPECT_TRUE(bytesOf(out) != bytesOf(reference)) << "interrupted before the end";
  const CommandResult resumed = runTessera({"render", "--resume", state, "-q"});
  ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
  EXPECT_TRUE(bytesOf(out) == bytesOf(reference)) << "the resumed image differs";
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

// The part takes about three times the time limit on the CI machine (2 cores): long enough that
// the limit stops it well before the end on a faster one.
TEST(Resume, TimeLimitStopsAndResumesAPartialRender) {
  TempDir dir;
  const std::string whole = dir.file("whole.exr"), part = dir.file("part.exr");
  constexpr int kSpp = 800;
  const std::vector<std::string> args = {
      "render", "--spp",          std::to_string(kSpp),         "--resolution",
      "96x96",  "--sample-range", "16:" + std::to_string(kSpp), "-q"};
  std::vector<std::string> first = args, second = args;
  first.insert(first.end(), {"-o", whole});
  second.insert(second.end(), {"-o", part, "--time-limit", "1"});
  ASSERT_EQ(runTessera(first).exitCode, 0);
  const CommandResult stopped = runTessera(second);
  ASSERT_EQ(stopped.exitCode, 75) << stopped.output;
  const PartialInfo info = readPartialInfo(part);
  EXPECT_LT(info.held.end, kSpp);
  EXPECT_EQ(info.requested.end, kSpp);
  const CommandResult resumed = runTessera({"render", "--resume", part, "-q"});
  ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
  FilmSums a, b;
  const PartialInfo done = readPartialExr(part, a);
  readPartialExr(whole, b);
  EXPECT_EQ(done.held, (SampleRange{16, kSpp}));
  EXPECT_TRUE(sameSums(a, b)) << "the resumed part's sums differ from the uninterrupted part's";
}

TEST(Resume, SigkillNeverLeavesABrokenOutput) {
  TempDir dir;
  const std::string out = dir.file("out.exr");
  // A large image, so that killing after the last pass often lands in the EXR write.
  const std::vector<std::string> big = {"render",       "-o",      out,         "--spp", "1",
                                        "--resolution", "800x600", "--threads", "2"};
  ASSERT_EQ(runTessera({big.begin(), big.end()}).exitCode, 0);
  const std::string good = bytesOf(out);
  for (const int delayMs : {0, 60, 200}) {
    Child child(big);
    ASSERT_TRUE(child.waitForOutput("render: 100%", 60)) << child.output();
    std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
    ::kill(child.pid(), SIGKILL);
    child.waitForExit(10);
    // The output is the complete earlier file or the complete new one, never a part of one.
    EXPECT_EQ(bytesOf(out), good) << "killed " << delayMs << " ms after the last pass";
  }
  ASSERT_EQ(runTessera({big.begin(), big.end()}).exitCode, 0);
  EXPECT_TRUE(tempFilesIn(dir.path()).empty()) << "a later write removes the killed ones' files";
}

}  // namespace
}  // namespace tessera::test
