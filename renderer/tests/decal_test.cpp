// Projected decals (scene/decal.h; label: decals): the decal AOV is 1 inside the projector's
// footprint less its edge band and 0 outside it, the band follows the stated smoothstep
// profile, faces turned away fade by the angle fade, a decal textures a curved mesh without
// UVs, and a decal leaves the shapes outside its `targets` alone.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

#include "tessera/core/error.h"
#include "tessera/renderer/scene/decal.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera {
namespace {

// The pieces one after another (appending avoids GCC 12's false -Wrestrict on literal + string).
std::string join(std::initializer_list<std::string> pieces) {
  std::string out;
  for (const std::string& p : pieces) out += p;
  return out;
}

float smoothstep01(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// "{" and a camera 10 units above the origin looking down (image up = -z) whose view spans
// [-4, 4] x [-4, 4] of the ground plane, `n` x `n` pixels.
std::string topCamera(int n) {
  const double fov = 2.0 * std::atan(0.4) * 180.0 / glm::pi<double>();
  return join({R"({"camera": {"position": [0, 10, 0], "look_at": [0, 0, 0], "up": [0, 0, -1],
             "fov_y": )",
               std::to_string(fov), R"(, "resolution": [)", std::to_string(n), ", ",
               std::to_string(n), R"(]},
    "render": {"spp": 16, "max_depth": 1},
    "output": {"aovs": ["beauty", "albedo", "decal"]}, )"});
}

// A decal projecting straight down (its +Z turned to world +Y), 2 x 2 units wide, `depth`
// deep.
std::string downDecal(const std::string& more, const std::string& depth = "1") {
  return join({R"({"transform": {"rotation_deg": [-90, 0, 0], "scale": [2, 2, )", depth,
               R"(]}, "base_color": [0.9, 0.1, 0.1])", more, "}"});
}

Film render(int n, const std::string& rest) {
  return test::renderJson(join({topCamera(n), rest, "}"}));
}

TEST(Decals, CoverExactlyTheProjectorsFootprintWithTheStatedEdgeProfile) {
  const int n = 128;
  const float softness = 0.25f;  // box units: a band 0.5 world units wide
  const Film f = render(n, join({R"("materials": {"grey": {"base_color": 0.5}},
      "shapes": [{"type": "quad", "material": "grey", "transform": {"scale": 8}}],
      "decals": [)",
                                 downDecal(R"(, "edge_softness": 0.25)"), "]"}));
  const float pixel = 8.0f / static_cast<float>(n);
  int inside = 0, outside = 0, band = 0;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      // The pixel's ground square: centre (wx, wz), half a pixel either side.
      const float wx = -4.0f + pixel * (static_cast<float>(x) + 0.5f);
      const float wz = -4.0f + pixel * (static_cast<float>(y) + 0.5f);
      const float edge = std::max(std::abs(wx), std::abs(wz));  // of the box's side faces at 1
      const float value = f.plane(Aov::Decal)[f.index(x, y)];
      if (edge + pixel < 1.0f - 2.0f * softness) {
        ASSERT_EQ(value, 1.0f) << x << ", " << y;
        ++inside;
      } else if (edge - pixel > 1.0f) {
        ASSERT_EQ(value, 0.0f) << x << ", " << y;
        ++outside;
      } else if (std::abs(wz) < 0.5f && edge - pixel > 1.0f - 2.0f * softness &&
                 edge + pixel < 1.0f) {
        // In the band along x: the smoothstep of the box-space distance (world / 2) to the
        // side, averaged over the pixel (its curvature changes the mean by < 0.02 here).
        const float expected = smoothstep01((1.0f - std::abs(wx)) / 2.0f / softness);
        EXPECT_NEAR(value, expected, 0.03f) << x << ", " << y;
        ++band;
      }
    }
  }
  EXPECT_GT(inside, 150);
  EXPECT_GT(outside, 10000);
  EXPECT_GT(band, 20);
}

TEST(Decals, CoverageFunctionProfile) {
  Decal d;
  d.sideSoftness = 0.1f;
  d.depthSoftness = 0.2f;
  d.fadeStart = 30.0f;
  d.fadeEnd = 60.0f;
  const glm::vec3 up(0, 0, 1);
  EXPECT_EQ(decalCoverage(d, {0, 0, 0}, up), 1.0f);
  EXPECT_EQ(decalCoverage(d, {0.5001f, 0, 0}, up), 0.0f);
  EXPECT_EQ(decalCoverage(d, {0, 0, -0.6f}, up), 0.0f);
  for (float t : {0.25f, 0.5f, 0.75f}) {
    EXPECT_NEAR(decalCoverage(d, {0.5f - 0.1f * t, 0, 0}, up), smoothstep01(t), 1e-5f);
    EXPECT_NEAR(decalCoverage(d, {0, 0, 0.5f - 0.2f * t}, up), smoothstep01(t), 1e-5f);
    const float angle = glm::radians(60.0f - 30.0f * t);
    EXPECT_NEAR(decalCoverage(d, {0, 0, 0}, {std::sin(angle), 0, std::cos(angle)}), smoothstep01(t),
                1e-4f);
  }
  EXPECT_EQ(decalCoverage(d, {0, 0, 0}, -up), 0.0f);  // a back face
}

// Quads turned by `degrees` about x under a decal 4 units deep: the coverage at the centre
// pixel (15 x 15: centred on the origin, 0.53 units wide) is the fade.
TEST(Decals, FacesTurnedAwayFadeByTheAngleFade) {
  for (float degrees : {0.0f, 20.0f, 40.0f, 50.0f, 70.0f}) {
    const Film f = render(15, join({R"("materials": {"grey": {"base_color": 0.5}},
        "shapes": [{"type": "quad", "material": "grey",
                    "transform": {"rotation_deg": [)",
                                    std::to_string(degrees), R"(, 0, 0], "scale": 3}}],
        "decals": [)",
                                    downDecal(R"(, "angle_fade": [30, 60])", "4"), "]"}));
    const float expected = smoothstep01((60.0f - degrees) / 30.0f);
    EXPECT_NEAR(f.plane(Aov::Decal)[f.index(7, 7)], expected, 2e-5f) << degrees;
  }
}

// A unit sphere without texture coordinates (positions and normals only).
std::string sphereObj() {
  std::string obj;
  obj.reserve(1 << 17);
  const int rings = 24, segments = 48;
  for (int r = 0; r <= rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const float theta = glm::pi<float>() * static_cast<float>(r) / rings;
      const float phi = glm::two_pi<float>() * static_cast<float>(s) / segments;
      const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                        std::sin(theta) * std::sin(phi));
      const std::string xyz =
          join({std::to_string(p.x), " ", std::to_string(p.y), " ", std::to_string(p.z), "\n"});
      obj += join({"v ", xyz, "vn ", xyz});
    }
  }
  const auto id = [&](int r, int s) { return std::to_string(r * segments + s % segments + 1); };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::string a = id(r, s), b = id(r, s + 1), c = id(r + 1, s + 1), d = id(r + 1, s);
      obj += join({"f ", a, "//", a, " ", b, "//", b, " ", c, "//", c, "\n"});
      obj += join({"f ", a, "//", a, " ", c, "//", c, " ", d, "//", d, "\n"});
    }
  }
  return obj;
}

TEST(Decals, ATexturedDecalOnACurvedMeshWithoutUvs) {
  test::TempDir dir;
  dir.write("sphere.obj", sphereObj());
  const std::string scene = join({topCamera(64), R"(
      "textures": {"c": {"type": "checker", "checks": 4, "resolution": 64,
                         "color0": [0.9, 0.1, 0.1], "color1": [0.1, 0.9, 0.1]}},
      "materials": {"grey": {"base_color": 0.5}},
      "shapes": [{"type": "mesh", "file": "sphere.obj", "material": "grey"}],
      "decals": [{"transform": {"position": [0, 1, 0], "rotation_deg": [-90, 0, 0],
                                "scale": [1.2, 1.2, 1]},
                  "base_color": "c", "edge_softness": 0, "angle_fade": [60, 80]}]})"});
  const Film f = test::renderJson(scene, nullptr, dir.path());
  // The top of the sphere (its centre pixels, within 0.25 of the axis: normals within 15
  // degrees of +y) is fully covered and shows both checker colours, 0.3 units wide.
  float lo = 1.0f, hi = 0.0f;
  for (int y = 30; y < 34; ++y) {
    for (int x = 30; x < 34; ++x) {
      ASSERT_EQ(f.plane(Aov::Decal)[f.index(x, y)], 1.0f) << x << ", " << y;
      const float g = f.vec3(Aov::Albedo, f.index(x, y)).y;
      lo = std::min(lo, g);
      hi = std::max(hi, g);
    }
  }
  EXPECT_LT(lo, 0.15f);
  EXPECT_GT(hi, 0.85f);
  // Pixel 38 of 64 is 0.75 to 0.875 units from the axis, outside the box's footprint (0.6):
  // the sphere's own grey.
  EXPECT_EQ(f.plane(Aov::Decal)[f.index(38, 32)], 0.0f);
  EXPECT_NEAR(f.vec3(Aov::Albedo, f.index(38, 32)).x, 0.5f, 1e-6f);
}

TEST(Decals, LeaveShapesOutsideTheirTargetsAlone) {
  const Film f = render(32, join({R"("materials": {"grey": {"base_color": 0.5}},
      "shapes": [{"type": "quad", "name": "left", "material": "grey",
                  "transform": {"position": [-1, 0, 0], "scale": 2}},
                 {"type": "quad", "name": "right", "material": "grey",
                  "transform": {"position": [1, 0, 0], "scale": 2}}],
      "decals": [)",
                                  downDecal(R"(, "targets": ["left"])"), "]"}));
  // Pixel column 13 spans x = -0.75 .. -0.5 (left quad), 18 x = 0.5 .. 0.75 (right quad).
  EXPECT_EQ(f.plane(Aov::Decal)[f.index(13, 16)], 1.0f);
  EXPECT_EQ(f.plane(Aov::Decal)[f.index(18, 16)], 0.0f);
  EXPECT_NEAR(f.vec3(Aov::Albedo, f.index(13, 16)).x, 0.9f, 1e-6f);
  EXPECT_NEAR(f.vec3(Aov::Albedo, f.index(18, 16)).x, 0.5f, 1e-6f);
}

TEST(Decals, TheParserNamesBadKeys) {
  const auto error = [](const std::string& decal) {
    const std::string text = join({R"({"textures": {"t": {"type": "checker"}},
                  "shapes": [{"type": "quad", "name": "floor"}], "decals": [)",
                                   decal, "]}"});
    try {
      parseScene(parseJsonText(text, "s.json"), "s.json", ".");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(R"({"transform": {}, "targets": ["flor"]})").find("did you mean 'floor'"),
            std::string::npos);
  EXPECT_NE(error(R"({"transform": {}, "edge_softness": 0.7})").find("decals[0].edge_softness"),
            std::string::npos);
  EXPECT_NE(error(R"({"transform": {}, "angle_fade": [50, 40]})").find("angle_fade"),
            std::string::npos);
  EXPECT_NE(error(R"({"transform": {}, "colour": 1})").find("unknown key"), std::string::npos);
  EXPECT_NE(error(R"({"base_color": 0.5})").find("transform"), std::string::npos);
  EXPECT_NE(error(R"({"transform": {}, "roughness": {"texture": "t", "mapping": "triplanar"}})")
                .find("decals[0].roughness"),
            std::string::npos);
  EXPECT_EQ(error(R"({"transform": {}, "targets": ["floor"], "roughness": 0.2})"), "");
}

}  // namespace
}  // namespace tessera
