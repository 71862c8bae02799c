// Peer comparison (label: convergence): scenes/cornell-box.json rendered by Tessera and the
// Cornell box rendered by Embree's tutorial path tracer (Debian's embree-tools) estimate the
// same image. The tutorial writes clamped linear 8-bit values (255.01 * x, truncated), so our
// image is quantised the same way; then the per-pixel differences d_i must average to zero
// within 4 standard errors (pixels are independent estimates in both renderers), per channel.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera::test {
namespace {

constexpr const char* kEcs = "/usr/share/doc/embree3/models/cornell_box.ecs";
constexpr int kSize = 96, kSpp = 64;

TEST(PeerCornellBox, MatchesEmbreeTutorialPathTracer) {
  if (!std::filesystem::exists(kEcs) || std::system("command -v pathtracer >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "embree-tools not installed";
  }
  TempDir dir;
  const std::string peer = dir.file("peer.ppm");
  const std::string command =
      "cd /usr/share/doc/embree3/models && pathtracer -c cornell_box.ecs --size " +
      std::to_string(kSize) + " " + std::to_string(kSize) + " --spp " + std::to_string(kSpp) +
      " --max-path-length 8 -o '" + peer + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  OIIO::ImageBuf theirs(peer);
  ASSERT_TRUE(theirs.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << theirs.geterror();
  ASSERT_EQ(theirs.spec().width, kSize);

  SceneDesc desc = parseSceneFile(std::string(TESSERA_SOURCE_DIR) + "/scenes/cornell-box.json");
  desc.camera.width = desc.camera.height = kSize;
  desc.render.spp = kSpp;
  Scene scene = buildScene(desc, tex::FilterOptions{});
  RenderStats stats;
  const Film ours = renderScene(scene, stats);

  for (int c = 0; c < 3; ++c) {
    double sum = 0.0, sum2 = 0.0;
    const int n = kSize * kSize;
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) {
        const float v = ours.beauty[ours.index(x, y)][c];
        const double quantised = std::floor(255.01f * std::clamp(v, 0.0f, 1.0f)) / 255.0;
        const double d = quantised - theirs.getchannel(x, y, 0, c);
        sum += d;
        sum2 += d * d;
      }
    }
    const double mean = sum / n;
    const double se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    EXPECT_LT(std::abs(mean), 4.0 * se + 0.5 / 255.0)
        << "channel " << c << " mean difference " << mean << " se " << se;
  }
}

}  // namespace
}  // namespace tessera::test
