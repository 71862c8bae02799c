// scatterLambert (the integrator's shortcut for vertices on constant Lambert materials) must give
// exactly what the general scatter gives: the same random numbers drawn in the same order and
// the same floating-point operations, so every path's result is bit-identical; and so must the
// same vertices shaded side by side across a packet (render/lambert_lanes.h), with either
// sampler (the lanes draw a vertex's numbers before its arithmetic). The scene mixes
// everything the shortcut meets: Lambert surfaces with vertex colours, a diffuse material that
// also emits (an area light hit through the shortcut, MIS-weighted), a black Lambert surface,
// a point light (delta), an area light and an environment (MIS), and a glossy material whose
// vertices take the general path in between.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "tessera/renderer/render/camera.h"
#include "tessera/renderer/render/embree_scene.h"
#include "tessera/renderer/render/light_sampler.h"
#include "tessera/renderer/render/path_integrator.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera {
namespace {

// A floor quad whose vertices carry colours (OBJ `v x y z r g b`).
constexpr const char* kColouredFloorObj =
    "v -2 0 -2 1 0.2 0.2\nv 2 0 -2 0.2 1 0.2\nv 2 0 2 0.2 0.2 1\nv -2 0 2 1 1 1\n"
    "f 1 4 3\nf 1 3 2\n";

constexpr const char* kSceneJson = R"({
  "camera": {"position": [0, 1.2, 3.5], "look_at": [0, 0.6, 0], "fov_y": 50,
             "resolution": [24, 16]},
  "render": {"spp": 32, "max_depth": 6, "seed": 3},
  "materials": {
    "wall": {"type": "diffuse", "base_color": [0.8, 0.7, 0.6]},
    "black": {"type": "diffuse", "base_color": 0},
    "glowing": {"type": "diffuse", "base_color": 0.5, "emission": [2, 1.5, 1]},
    "gloss": {"type": "principled", "base_color": [0.3, 0.5, 0.8], "roughness": 0.4,
              "specular": 0.5}
  },
  "shapes": [
    {"type": "mesh", "file": "floor.obj", "material": "wall"},
    {"type": "sphere", "material": "gloss", "transform": {"position": [-0.6, 0.5, 0], "scale": 0.5}},
    {"type": "box", "material": "wall", "transform": {"position": [0.7, 0.4, -0.3], "scale": 0.8}},
    {"type": "quad", "material": "black", "transform": {"position": [0, 1, -1.5],
                                                         "rotation_deg": [90, 0, 0], "scale": 3}},
    {"type": "quad", "material": "glowing", "transform": {"position": [0, 2.2, 0],
                                                           "rotation_deg": [180, 0, 0]}}
  ],
  "lights": [
    {"type": "point", "position": [1, 2, 1.5], "intensity": [4, 4, 4]},
    {"type": "environment", "radiance": [0.2, 0.25, 0.3]}
  ]
})";

bool sameBits(const PathResult& a, const PathResult& b) {
  return std::memcmp(&a.radiance, &b.radiance, sizeof(a.radiance)) == 0 &&
         std::memcmp(&a.aovs, &b.aovs, sizeof(a.aovs)) == 0 && a.rays == b.rays;
}

// Traces every sample of the scene through the general path, scatterLambert one by one and the
// Lambert lanes, and compares the paths' bits.
void expectShortcutMatchesGeneralPath(const std::string& json, SamplerKind sampler) {
  test::TempDir dir;
  dir.write("floor.obj", kColouredFloorObj);
  const SceneDesc desc = parseScene(parseJsonText(json, "lambert"), "lambert", dir.path());
  Scene scene = buildScene(desc, tex::FilterOptions{});
  const LightSampler lights(scene);
  const EmbreeScene embree(scene, 1);
  const Camera camera(scene.camera);
  IntegratorSettings general;
  general.maxDepth = scene.render.maxDepth;
  IntegratorSettings lanes = general, oneByOne = general;
  general.lambertVertices = false;
  oneByOne.lambertLanes = false;
  ASSERT_TRUE(lanes.lambertVertices && lanes.lambertLanes);
  const PathIntegrator a(scene, embree, lights, camera, general);
  const PathIntegrator b(scene, embree, lights, camera, lanes);
  const PathIntegrator c(scene, embree, lights, camera, oneByOne);

  constexpr int kPacket = PathIntegrator::kPacketSize;
  int compared = 0, differing = 0, differingOneByOne = 0, lit = 0;
  for (int y = 0; y < scene.camera.height; ++y) {
    for (int x = 0; x < scene.camera.width; ++x) {
      for (int first = 0; first < scene.render.spp; first += kPacket) {
        std::array<Ray, kPacket> rays;
        std::array<RayDifferential, kPacket> rds{};
        std::array<PathSampler, kPacket> sa, sb, sc;
        for (int k = 0; k < kPacket; ++k) {
          sa[k] = PathSampler(sampler, scene.render.seed, uint64_t(y) * scene.camera.width + x,
                              first + k, scene.render.spp);
          const glm::vec2 jitter = sa[k].uniform2();
          rays[k] = camera.generateRay(glm::vec2(x, y) + jitter, sa[k].uniform2());
          sb[k] = sa[k];
          sc[k] = sa[k];
        }
        std::array<PathResult, kPacket> ra, rb, rc;
        a.tracePacket(rays.data(), rds.data(), sa.data(), kPacket, ra.data());
        b.tracePacket(rays.data(), rds.data(), sb.data(), kPacket, rb.data());
        c.tracePacket(rays.data(), rds.data(), sc.data(), kPacket, rc.data());
        for (int k = 0; k < kPacket; ++k) {
          ++compared;
          if (!sameBits(ra[k], rb[k])) ++differing;
          if (!sameBits(ra[k], rc[k])) ++differingOneByOne;
          if (test::luminance(ra[k].radiance) > 0.0) ++lit;
        }
      }
    }
  }
  EXPECT_EQ(differing, 0) << "of " << compared << " paths (lanes)";
  EXPECT_EQ(differingOneByOne, 0) << "of " << compared << " paths (one by one)";
  EXPECT_GT(lit, compared / 2);  // the comparison is about light actually transported
}

TEST(LambertVertices, ShortcutGivesTheGeneralPathsResultBitForBit) {
  expectShortcutMatchesGeneralPath(kSceneJson, SamplerKind::Independent);
  expectShortcutMatchesGeneralPath(kSceneJson, SamplerKind::PaddedSobol);
}

// A diffuse tessellated sphere: its interpolated normals, seen near the silhouette, reflect the
// view below the facets, so both paths bend them and shadow the bent lobe.
TEST(LambertVertices, BentNormalsGiveTheGeneralPathsResultBitForBit) {
  std::string json = kSceneJson;
  const std::string glossySphere = R"("type": "sphere", "material": "gloss")";
  const std::size_t at = json.find(glossySphere);
  ASSERT_NE(at, std::string::npos);
  json.replace(at, glossySphere.size(), R"("type": "sphere", "material": "wall")");
  expectShortcutMatchesGeneralPath(json, SamplerKind::Independent);
  expectShortcutMatchesGeneralPath(json, SamplerKind::PaddedSobol);
}

}  // namespace
}  // namespace tessera
