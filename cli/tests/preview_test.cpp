// `tessera preview` against the path tracer (label raster): the rasterized first-hit albedo AOV
// against `render`'s albedo AOV at low spp on example scenes, and the two traversals' images
// against each other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "tessera/cli/preview_command.h"
#include "tessera/renderer/render/render_job.h"
#include "tessera/renderer/scene/scene_parser.h"

namespace tessera {
namespace {

Scene loadScene(const std::string& name, int spp) {
  SceneDesc desc = parseSceneFile(std::string(TESSERA_SOURCE_DIR) + "/scenes/" + name);
  desc.render.spp = spp;
  desc.render.threads = 2;
  desc.output.aovs = {"beauty", "albedo", "depth"};
  return buildScene(desc, tex::FilterOptions{});
}

struct AlbedoDifference {
  double meanAbs = 0;      // over pixels both images hit, per channel
  double covered = 0;      // fraction of the frame both hit
  double hitMismatch = 0;  // fraction hit by one only (silhouettes, sub-pixel geometry)
};

AlbedoDifference compareAlbedo(const Film& a, const Film& b) {
  AlbedoDifference d;
  const std::size_t n = a.beauty.size();
  std::size_t both = 0, one = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool ha = a.plane(Aov::Depth)[i] > 0, hb = b.plane(Aov::Depth)[i] > 0;
    if (ha != hb) ++one;
    if (!ha || !hb) continue;
    ++both;
    for (int c = 0; c < 3; ++c)
      d.meanAbs += std::abs(a.plane(Aov::Albedo, c)[i] - b.plane(Aov::Albedo, c)[i]);
  }
  d.meanAbs /= 3.0 * static_cast<double>(std::max<std::size_t>(both, 1));
  d.covered = static_cast<double>(both) / static_cast<double>(n);
  d.hitMismatch = static_cast<double>(one) / static_cast<double>(n);
  return d;
}

// The path tracer's albedo at 16 spp is the mean over 16 jittered positions in the pixel with
// ray-differential footprints scaled by 1/sqrt(16); the preview's is one lookup at the pixel
// centre with the full analytic footprint. They differ at silhouettes and edges of colour
// (a pixel mixing two surfaces) and by the filter widths on textures. Tolerance: mean absolute
// difference 0.02 (of albedo in [0, 1]) over pixels both hit; fewer than 2 % of the frame hit
// by one of them only.
void expectAlbedoMatchesRender(const std::string& name) {
  const Scene scene = loadScene(name, 16);
  RenderStats stats;
  const Film traced = renderScene(scene, stats);
  const Film preview = renderPreview(scene, PreviewTraversal::ConstantDepth);
  ASSERT_EQ(traced.width, preview.width);
  ASSERT_EQ(traced.height, preview.height);
  const AlbedoDifference d = compareAlbedo(traced, preview);
  std::printf(
      "%s: albedo mean |difference| %.4f over %.1f %% of the frame, hit by one only "
      "%.2f %%\n",
      name.c_str(), d.meanAbs, 100 * d.covered, 100 * d.hitMismatch);
  EXPECT_GT(d.covered, 0.2);
  EXPECT_LT(d.meanAbs, 0.02) << name;
  EXPECT_LT(d.hitMismatch, 0.02) << name;
}

TEST(Preview, AlbedoMatchesTheRenderCornellBox) {
  expectAlbedoMatchesRender("cornell-box.json");
}
TEST(Preview, AlbedoMatchesTheRenderLayered) {
  expectAlbedoMatchesRender("layered.json");
}
TEST(Preview, AlbedoMatchesTheRenderOutdoor) {
  expectAlbedoMatchesRender("outdoor.json");
}

TEST(Preview, BothTraversalsGiveTheSameImage) {
  // The same pixels, and attributes equal to rounding: the images agree to float precision.
  const Scene scene = loadScene("layered.json", 1);
  raster::OpCounters cs, cd;
  const Film a = renderPreview(scene, PreviewTraversal::Scanline, 0.05f, &cs);
  const Film b = renderPreview(scene, PreviewTraversal::ConstantDepth, 0.05f, &cd);
  EXPECT_EQ(cs.pixelsWritten, cd.pixelsWritten);
  EXPECT_EQ(cs.divisions, cs.pixelsWritten);
  EXPECT_EQ(cd.divisions, cd.linesWalked - cd.steepLines + cd.steepPixels);
  EXPECT_LT(cd.divisions, cs.divisions / 5);
  double worst = 0;
  for (std::size_t i = 0; i < a.beauty.size(); ++i) {
    EXPECT_EQ(a.plane(Aov::Depth)[i] > 0, b.plane(Aov::Depth)[i] > 0);
    for (int c = 0; c < 3; ++c)
      worst = std::max<double>(worst, std::abs(a.beauty[i][c] - b.beauty[i][c]));
  }
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace tessera
